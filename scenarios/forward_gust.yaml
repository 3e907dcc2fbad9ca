# scenarios/forward.yaml (the practical forward transition, refined) with a vertical 1 - cosine gust of
# 5 m/s while the wing rotates. It blows down, towards the ground, the case that matters at transition
# height. Measured on the refined plan: tvlqr 5.17 m from the planned altitude at worst (5.85 m on the
# plan before refinement), open loop 8.23 m (17.2 m before). The planning sections are forward.yaml's,
# copied: wind does not change the plan, only the simulation. Keep them in step with forward.yaml.
name: forward_gust
description: >
  The practical forward transition (0.5 -> 40 m/s, level 500 m path, refined), simulated through a
  vertical "1 - cosine" downdraft of 5 m/s whose edge is at x = 40 m (mid rotation).

aircraft: ../models/vahana.xml

path:
  type: level
  length_m: 500            # Table I's "time step" 0.5 read as a path step: N = 1000 steps of 0.5 m

mesh:
  steps: 1000              # N of the uniform mesh
  graded: true             # refine where m E / |f'| is small: the low-speed stiffness of docs/paper-notes.md
  grade_factor: 0.5        # delta_k <= 0.5 m E_k / |f'_k| (docs/paper-notes.md)
  grade_energy_factor: 0.05  # and delta_k <= 0.05 E_k / a_max: |Delta E/E| <= 10% per step (docs/paper-notes.md: 0.5)

boundary:                  # Table II, forward
  V0_mps: 0.5
  Vf_mps: 40
  iw0_deg: 75
  omega0_dps: 0
  gamma0_deg: 0

p1:
  V_min_mps: 0.5           # E_k >= V_min^2; without it the LP optimum stops the aircraft (docs/paper-notes.md)
  time_weight: 0.05        # w_t: smallest round value that removes the 230 m creep at V_min (docs/paper-notes.md)
  drag_device: 0           # d: no high-drag device in the forward transition
  fix_initial_trim: true   # tau_0, tau_1 trim alpha_0 = 75 deg (docs/paper-notes.md, "Initial trim")
  start_jerk_mps3: 0       # tilt-aware start of Algorithm 1's P1 (beyond the paper; 0 = off): the refinement
                           # does not need it
  solver: structured       # the structured interior point; ipopt gives the same optimum (docs/planner.md)

dc:
  degree: 12               # 2n (the paper's 26 inflates curvature; docs/paper-notes.md)
  alpha_fit_deg: [-30, 80] # inside the poles of T(tau, alpha) at -87.7 and 91.9 deg
  grid: [32, 32]           # lookup table nodes in V and tau
  weights: speed           # bilinear weights linear in V = sqrt(E) (docs/paper-notes.md)
  mode: per_step           # split at each (E_k, tau_k) (beyond the paper; the table is the paper's)

tube:
  solver: structured       # block-tridiagonal interior point (docs/planner.md); IPOPT gives the same optimum
  alpha_e_max_deg: 15      # the paper's bound; the refinement keeps alpha_e_margin_deg below it
  thrust_limit: true       # T(tau, alpha) <= T_bar at the tube vertices (docs/paper-notes.md)
  tilt_step: exact         # integrate the tilt dynamics (16) exactly over a step, not (31)'s expansion
  refit_half_width_deg: 5  # window of the per-step quadratic refits of g_k, h_k

planner:
  outer_max_iter: 1        # the paper's runs: 1 outer iteration (P1 once)
  inner_max_iter: 3        # and at most 3 P2 iterations
  eps_deg: 1               # epsilon of the outer test max |gamma* - gamma|
  tube_eps_deg: 1.0e-4     # the inner loop stops once the tube is this narrow

refine:                    # the full-dynamics refinement of Algorithm 1's plan (beyond the paper)
  enabled: true
  path_band_m: 5           # |alt - alt_path(x)| <= 5 m at every node
  path_weight: 0           # + w * integral (alt - alt_path)^2 dt in the cost [1/(m^2 s)]; 0: the band alone
                           # holds the altitude: gusts fail fewer flights than at 1e-3 (docs/evaluation.md)
  input_margin: 0.1        # T <= 0.9 T_bar and |M| <= 0.9 M_bar: authority left for the feedback
  alpha_e_margin_deg: 4    # |alpha_e| <= 15 - 4 deg: an updraft raises alpha_e by ~2 deg per m/s in the pinch;
                           # this margin decides how often gusts stall the wing (docs/evaluation.md)
  gamma_max_deg: 10        # |gamma| <= 10 deg: no steep climb to hold hover speed while the wing rotates
  torque_rate_weight: 1.0e-3  # + w * sum (Delta M / M_bar)^2 (regularisation, reported apart)
  thrust_rate_weight: 1.0e-3  # + w * sum (Delta T / T_bar)^2
  final_trim: true         # end on the path's slope with the wing at rest
  solver: structured       # the block-tridiagonal interior point (docs/planner.md); ipopt finds the same optimum
  max_iter: 1000           # iteration limit
  tol: 1.0e-8              # tolerance (IPOPT's meaning, on the same scaling)

# ---- simulation (tiltwing sim; every key optional, defaults shown) ----
sim:
  log_hz: 100              # sim.csv rate; its period must be a multiple of the physics step
  timestep_s: 0            # physics step [s]; 0: the model's <option timestep> (2 ms, RK4)
  extra_time_s: 0          # keep simulating after the plan ends (last thrust, wing held)
  blend_speed_mps: 0.05    # below this airspeed the lift direction blends to the propeller axis
  max_airspeed_mps: 200    # divergence guards: beyond either the run fails (exit code 4)
  max_deviation_m: 5000

controller:
  type: tvlqr              # open_loop (planned T, M only) | tvlqr (plus time-varying LQR feedback) | mpc
  rate_hz: 100             # commands held between ticks (zero-order hold)
  linearise_every: 5       # mjd_transitionFD every 5 ticks (20 Hz), A and B linear in between
  weights:                 # Bryson's rule: the largest acceptable size of each term
    along_m: 20            #   along-path position error
    cross_m: 1             #   cross-track position error (altitude on this level path)
    speed_mps: 0.25        #   speed error
    normal_speed_mps: 0.5  #   flight-path angle error as V (gamma - gamma_ref)
    iw_deg: 2              #   tiltwing angle error
    iw_rate_dps: 2         #   tilt-rate error
    theta_deg: 5           #   pitch (held by the model's pitch-hold loop)
    theta_rate_dps: 20
    thrust_N: 500          #   thrust correction
    torque_Nm: 25          #   tilt-torque correction
  mpc:                     # the receding-horizon controller (--controller mpc; docs/architecture.md)
    horizon_s: 1.5         #   prediction horizon; tvlqr's cost-to-go prices what lies beyond
    update_hz: 20          #   re-solve rate (a divisor of rate_hz); the correction is held in between
    thrust_rate_Nps: 20000 #   Bryson maxima of the correction's rate of change
    torque_rate_Nmps: 1000
    alpha_e_max_deg: 15    #   soft |alpha_e| limit, linearised about the plan
    speed_margin_mps: 2    #   soft V <= V_bar + this
    soft_weight: 1000      #   cost of a soft-limit violation: quadratic per (deg or m/s)^2
    soft_linear: 100       #   and linear per deg or m/s
    solver: structured     #   the planner's structured IPM, or riccati (the horizon's own Riccati IPM)
    max_iter: 30           #   interior-point iterations per solve
    time_budget_ms: 25     #   a solve that fails or takes longer flies tvlqr until the next update
    warm_start: true       #   from the previous solution shifted by one update
    prestabilised: true    #   a held correction on top of tvlqr's feedback at every tick: tvlqr itself
                           #   wherever no limit binds
    ancillary_feedback: false  # (without prestabilised) tvlqr's gain on the error from the prediction

wind:                      # a list of components that add up: constant, one_minus_cosine, dryden
  - model: one_minus_cosine
    amplitude_mps: 5       # peak gust speed
    gradient_length_m: 30  # H: from the gust edge to its peak (FAR 25.341 shape, 2H long)
    start_m: 40            # x of the gust edge, fixed to the ground: met at t = 6.3 s, V = 13 m/s,
                           # i_w = 30 deg, mid rotation; the peak is at x = 70 m
    direction_deg: -90     # from +x, positive up: -90 is a vertical downdraft
  # - model: constant
  #   velocity_mps: [-3, 0]  # a 3 m/s headwind
  # - model: dryden          # MIL-F-8785C low altitude
  #   intensity: light       # light | moderate | severe (W20 = 15, 30, 45 kt), or w20_mps
  #   seed: 1
  #   height_agl_m: 30       # height of altitude 0 above the ground (the model's ground is 30 m below)
