# A CI-style scenario whose checks are violated, on purpose: forward.yaml's plan flown open loop
# (planned T and M only, no feedback). The refined plan obeys the equations of motion, so the open-loop
# replay stays near it, but not within a tracking controller's bounds (measured: max alt dev 1.20 m,
# max speed error 0.36 m/s, tube exit fraction ~1), so three of the five checks fail and
# `tiltwing run` exits 1 with a FAIL table and, with --junit, a JUnit report that lists them
# (tests/app/cli_run_test.cpp). The planning sections are forward.yaml's, copied.
name: ci_failing
description: >
  forward.yaml's transition replayed open loop: checks on altitude, speed and the tube fail.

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
  path_weight: 1.0e-3      # + w * integral (alt - alt_path)^2 dt in the cost [1/(m^2 s)]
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

# ---- simulation: no feedback ----
controller:
  type: open_loop

# ---- no video or figures: the gate needs only the plan and the flight ----
render:
  video: false
  figures: false

checks:
  - max_alt_dev_m <= 0.5              # fails: open loop drifts 1.2 m from the planned altitude (tvlqr: 0.01 m)
  - max_speed_err_mps <= 0.3          # fails: 0.36 m/s
  - tube_exit_fraction <= 0.01        # fails: a refined plan's tube has zero width
  - abs(final_speed_err_mps) <= 1     # passes: 0.36 m/s
  - planner.duration_s <= 30          # passes: t_f 21.7 s
