# scenarios/forward.yaml (the practical forward transition) as a Monte Carlo robustness study
# (tiltwing batch, docs/evaluation.md): each sample flies the same nominal plan, through its own
# vertical 1 - cosine gust and light-to-moderate Dryden turbulence, on an aircraft whose mass, wing
# inertia, lift and drag coefficients and thrust limit are off by up to 10%. The plan and the
# controller's design stay nominal: that is what a robustness test asks. The planning sections are
# forward.yaml's, copied: keep them in step with forward.yaml.
#
#   tiltwing batch scenarios/forward_gusts.yaml --samples 200 --out out/forward_gusts
#   tiltwing tune scenarios/forward_gusts.yaml --out out/forward_gusts/tuned.yaml
name: forward_gusts
description: >
  forward.yaml's transition (0.5 -> 40 m/s, level 500 m path) through random vertical gusts and
  turbulence, with +-10% model error, under open_loop and tvlqr.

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

# ---- simulation: the nominal controller (designed once, on the nominal model, in still air) ----
controller:
  type: tvlqr

# the scenario's own wind (tiltwing run / sim): one sample's worth, a 5 m/s downdraft at mid rotation;
# the batch replaces its gust and turbulence with each sample's draws
wind:
  - model: one_minus_cosine
    amplitude_mps: 5
    gradient_length_m: 30
    start_m: 40
    direction_deg: -90
  - model: dryden
    intensity: light
    seed: 1
    height_agl_m: 30       # altitude 0 is 30 m above the ground

# ---- Monte Carlo (tiltwing batch) ----
batch:
  samples: 200             # default of --samples
  seed: 1                  # default of --seed; sample i's seed is splitmix64-derived from (seed, i)
  controllers: [open_loop, tvlqr]
  tube_band_deg: 5         # containment: gamma within the planned tube +- 5 deg (the tube itself is ~1e-5 deg wide)
  tube_min_speed_mps: 5    # ... judged where the plan flies at 5 m/s or more (near hover gamma is not defined)
  trace_hz: 10             # altitude traces kept for the overlay figure
  gust:                    # a vertical 1 - cosine gust in every sample
    amplitude_mps: {uniform: [1, 5]}
    gradient_length_m: {uniform: [15, 60]}
    start_m: {uniform: [0, 150]}           # the edge anywhere from the start to past the rotation (V 13-27 m/s)
    direction_deg: {choice: [-90, 90]}     # downdraft or updraft
  turbulence:
    w20_mps: {uniform: [0, 7.7]}           # calm to light (W20 = 15 kt)
    seed: per_sample
  perturb:                 # factors on the nominal aircraft (models/vahana.xml)
    mass: {uniform_pct: 10}
    wing_inertia: {uniform_pct: 10}
    lift: {uniform_pct: 10}                # C_L: b0 and b1
    drag: {uniform_pct: 10}                # C_D: a0, a1, a2
    thrust_limit: {uniform_pct: 10}        # T_bar, the thrust actuator's ctrlrange

# ---- tuning the tvlqr weights (tiltwing tune) ----
tune:
  samples: 16              # the objective's samples: batch samples 0..15 (common random numbers)
  seed: 1
  validation_samples: 32   # batch samples 16..47, to check the tuned weights beyond the tuning set
  algorithm: bobyqa
  max_evaluations: 60
  range_factor: 4          # each weight within [w/4, 4 w], searched in log space
  cost:                    # mean over samples of sum (metric / scale)^2
    max_alt_dev_m: 2
    rms_path_dev_m: 1
    max_speed_err_mps: 1
    final_speed_err_mps: 0.5
  failure_cost: 100        # a flight that does not finish

# ---- failure criteria: each sample is judged by these (and must finish) ----
# They judge the tracking, not the weather (docs/evaluation.md): speeds over the ground, since the
# air-relative speed follows every gust; alpha_e only where the wing carries load (a thrust cut at
# hover reads 80-90 deg at 0.2 Pa); the final speed averaged over the last second, not one sample.
sim:
  alpha_e_min_dynamic_pressure_pa: 20  # judge alpha_e where rho V_e^2 / 2 >= 20 Pa (the wing at 15 deg lifts 5% of m g)
  final_speed_window_s: 1              # final speed: mean ground speed over the last 1 s

checks:
  - max_alt_dev_m <= 5                    # flown altitude within 5 m of the plan at the same time
  - max_ground_speed_err_mps <= 3         # ground speed within 3 m/s of the plan's at the same time
  - max_loaded_alpha_e_deg <= 18          # 3 deg past the paper's 15 deg bound, wherever q_e >= 20 Pa
  - abs(final_ground_speed_err_mps) <= 1  # arrives within 1 m/s of 40 m/s (mean over the last second)
