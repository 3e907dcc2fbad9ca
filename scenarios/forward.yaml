# The practical forward transition a user starts from: the paper's manoeuvre (Table II) with three
# measured changes from the faithful paper_forward.yaml (see docs/planner.md):
#  - p1.start_jerk_mps3 (beyond the paper): the acceleration may grow from the initial trim value
#    (1.69 m/s^2 at i_w = 75 deg) by at most 0.1 m/s^3. The paper's P1 commands 0.3 g at once, which
#    the tilt torque limit (|M| <= 50 N m on J_w = 1100 kg m^2, 2.6 deg/s^2) cannot follow: the
#    faithful plan climbs 33.8 m with T up to 8544 N.
#  - tube.alpha_e_max_deg: 17 instead of 15. With 15 deg, level flight at 10-12 m/s exists only at
#    0.29-0.3 g with alpha 29-35 deg, a corridor the torque-limited wing cannot enter from 75 deg
#    without climbing; 16 deg is still infeasible, 17 deg opens it. The peak alpha_e is 16.95 deg.
#    Result: a climb of 3.95 m (the paper: "about 4 m"), T <= 5305 N, t_f 21.3 s, +2.6% cost.
#  - dc.mode: per_step splits f_k at each (E_k, tau_k) instead of the 32x32 table: the exact-f
#    trajectory then leaves the tube by 0.016 deg instead of 0.029 deg, at no measurable cost.
name: forward
description: >
  Forward transition 0.5 -> 40 m/s from i_w = 75 deg on a level 500 m path, with a jerk-limited
  start so that the wing's tilt can follow the speed profile, and |alpha_e| <= 17 deg.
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
  start_jerk_mps3: 0.1     # tilt-aware start: a(t) <= a_0 + 0.1 t (beyond the paper)
  solver: auto             # IPOPT for w_t > 0, CLP for w_t = 0

dc:
  degree: 12               # 2n (the paper's 26 inflates curvature; docs/paper-notes.md)
  alpha_fit_deg: [-30, 80] # inside the poles of T(tau, alpha) at -87.7 and 91.9 deg
  grid: [32, 32]           # lookup table nodes in V and tau
  weights: speed           # bilinear weights linear in V = sqrt(E) (docs/paper-notes.md)
  mode: per_step           # split at each (E_k, tau_k) (beyond the paper; the table is the paper's)

tube:
  alpha_e_max_deg: 17      # 15 makes a level transition infeasible (see above); the wing is in the wake
  thrust_limit: true       # T(tau, alpha) <= T_bar at the tube vertices (docs/paper-notes.md)
  tilt_step: exact         # integrate the tilt dynamics (16) exactly over a step, not (31)'s expansion
  refit_half_width_deg: 5  # window of the per-step quadratic refits of g_k, h_k

planner:
  outer_max_iter: 1        # the paper's runs: 1 outer iteration (P1 once)
  inner_max_iter: 3        # and at most 3 P2 iterations
  eps_deg: 1               # epsilon of the outer test max |gamma* - gamma|
  tube_eps_deg: 1.0e-4     # the inner loop stops once the tube is this narrow
