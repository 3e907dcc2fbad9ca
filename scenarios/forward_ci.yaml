# scenarios/forward.yaml as a CI gate: the same plan (the planning sections are forward.yaml's,
# copied; keep them in step), tracked by the TVLQR in calm air, a short small video, and checks on the
# refined plan's tracking and on the plan itself. `tiltwing run scenarios/forward_ci.yaml --out DIR
# --junit DIR/junit.xml` exits 0 when every check passes and 1 when one fails (docs/run.md).
#
# tube_exit_fraction is not gated here: a refined plan's tube columns have zero width (its gamma), so any
# real flight is outside them.
name: forward_ci
description: >
  forward.yaml's transition (0.5 -> 40 m/s, level 500 m path) under TVLQR tracking in calm air,
  with pass/fail checks and a short 960x540 video at 4x playback.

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

# ---- simulation ----
controller:
  type: tvlqr

# ---- rendering: small and short, so a CI job spends seconds on it ----
render:
  width: 960              # the smallest size whose overlay and chart labels stay legible
  height: 540
  fps: 15
  speed: 4                 # 21.3 s of flight in 5.3 s of video (shown on screen)
  figure_size: [1200, 750]

# ---- pass/fail gates: METRIC OP NUMBER; unqualified names are looked up in tracking, then planner ----
checks:
  - max_alt_dev_m <= 0.5              # flown altitude within 0.5 m of the plan at the same time
  - rms_path_dev_m <= 0.5             # RMS distance to the planned trajectory
  - max_speed_err_mps <= 0.3
  - abs(final_speed_err_mps) <= 0.25  # arrives at 40 m/s
  - torque_saturation_fraction <= 0.05  # the feedback keeps authority: the plan holds |M| <= 0.9 M_bar
  - max_alpha_e_deg <= 15             # tracking's: the flown effective angle of attack
  - planner.max_alpha_e_deg <= 11.01  # the plan keeps its own bound (15 deg less refine.alpha_e_margin_deg)
  - planner.max_thrust_N <= 7970      # 0.9 T_bar of models/vahana.xml (refine.input_margin)
  - planner.residuals.accel_rms_g <= 0.005   # the plan obeys (1): a controller can fly it
  - planner.residuals.normal_rms_g <= 0.005  # and (2)
