# The practical forward transition a user starts from: the paper's manoeuvre (Table II) at the paper's
# limits (|alpha_e| <= 15 deg, |M| <= 50 N m, T <= T_bar), planned by Algorithm 1 and then refined with the
# full dynamics (beyond the paper; docs/planner.md, "The refinement stage"). Algorithm 1 alone fixes the
# speed profile on the path and ignores the tilt torque limit, so its plan cannot be flown level; the
# refined plan obeys the equations of motion and keeps margins for the tracking controller.
# Also beyond the paper: dc.mode per_step and tube.tilt_step exact (Algorithm 1's stages, measured in
# docs/planner.md).
name: forward
description: >
  Forward transition 0.5 -> 40 m/s from i_w = 75 deg on a level 500 m path at the paper's limits,
  refined with the full dynamics so that the plan can be flown.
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
