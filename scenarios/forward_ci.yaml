# scenarios/forward.yaml as a CI gate: the same plan (the planning sections are forward.yaml's,
# copied; keep them in step), tracked by the TVLQR in calm air, a short small video, and checks that
# hold with margin on this machine (measured: max alt dev 1.71 m, RMS path dev 0.57 m, max speed
# error 1.51 m/s, final speed error +0.05 m/s, max alpha_e 13.1 deg flown and 16.97 deg planned,
# T <= 5304 N, tube excursion 0.016 deg). `tiltwing run scenarios/forward_ci.yaml --out DIR
# --junit DIR/junit.xml` exits 0 when every check passes and 1 when one fails (docs/run.md).
#
# tube_exit_fraction is not gated here: the planned tube is 2e-5 deg wide (the paper's P2 shrinks it
# to the plan itself), so any real flight is outside it almost all the time (0.9995 measured).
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
  - max_alt_dev_m <= 2.5              # flown altitude within 2.5 m of the plan at the same time
  - rms_path_dev_m <= 1               # RMS distance to the planned trajectory
  - max_speed_err_mps <= 2.5
  - abs(final_speed_err_mps) <= 0.25  # arrives at 40 m/s
  - max_alpha_e_deg <= 15             # tracking's: the flown effective angle of attack
  - planner.max_alpha_e_deg <= 17.01  # the plan keeps its own bound (tube.alpha_e_max_deg: 17)
  - planner.max_thrust_N <= 8855      # T_bar of models/vahana.xml
  - planner.tube_excursion_deg <= 0.05
