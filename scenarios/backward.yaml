# The practical backward transition a user starts from: the paper's manoeuvre (Table II, scenario 2) on a
# climbing path, planned by Algorithm 1 and refined with the full dynamics (beyond the paper;
# docs/planner.md, "The refinement stage"). Four choices differ from paper_backward.yaml:
#  - the start is the trimmed cruise at 40 m/s (i_w = 3.57 deg, T = 316 N): with the paper's i_w = 0 the
#    wing lifts only 3.8 kN of the 7.4 kN weight, and with the pitch held and the tilt torque limited the
#    aircraft must first sink some 20 m below the path;
#  - the path climbs H = 180 m, the climb paper_backward's Algorithm 1 plan flies (180.7 m);
#  - the climb is eased in over X = 600 m: the fuselage pitch is held, so climbing at gamma needs the wing
#    at about gamma + alpha, and at full torque the wing needs some 6 s to rotate the 26 deg of the climb.
#    The paper's cosine climb curves hardest at the start, and the refined plan fell 9.8 m below it; on the
#    eased climb it stays within 1.5 m;
#  - one outer iteration: the refinement, not the gamma* <- gamma loop, makes the plan consistent.
name: backward
description: >
  Backward transition of the paper (scenario 2): V 40 -> 0.1 m/s from the trimmed cruise. On a level path
  no trim exists below about 20 m/s within |alpha_e| <= 15 deg, so the path climbs and gravity brakes:
  h(x) = H (x/X - sin(pi x/X) / pi) with H = 180 m, X = 600 m, refined with the full dynamics.
aircraft: ../models/vahana.xml

path:
  type: eased_climb        # h(x) = H (x/X - sin(pi x/X) / pi): the slope rises from 0 to 2H/X = 31 deg as a
  height_m: 180            #   raised cosine, with no curvature at the start, so the torque-limited wing
  length_m: 600            #   can rotate up as fast as the path turns (docs/planner.md)

mesh:
  steps: 1000
  graded: true
  grade_factor: 0.5        # delta_k <= 0.5 m E_k / |f'_k| (docs/paper-notes.md)
  grade_energy_factor: 0.05  # and delta_k <= 0.05 E_k / a_max: |Delta E/E| <= 10% per step (docs/paper-notes.md: 0.5)

boundary:                  # Table II, backward
  V0_mps: 40
  Vf_mps: 0.1
  iw0_deg: 3.57            # the level trim at 40 m/s (Table II: 0)
  omega0_dps: 0
  gamma0_deg: 0

p1:
  V_min_mps: 0.1
  time_weight: 0.05
  drag_device: 0           # not needed on a climbing path (docs/paper-notes.md); d = 5 only lengthens the transition
  fix_initial_trim: false  # no level trim exists at 40 m/s with alpha_0 = 0 (b0 alone lifts 3.8 kN);
                           # at that speed a mismatch turns gamma by ~1e-3 rad per step, no stiffness
  solver: structured       # the structured interior point; ipopt gives the same optimum (docs/planner.md)

dc:
  degree: 12
  alpha_fit_deg: [-30, 80]
  grid: [32, 32]
  weights: speed
  mode: per_step           # split at each (E_k, tau_k) (beyond the paper; the table is the paper's)

tube:
  solver: structured       # block-tridiagonal interior point (docs/planner.md); IPOPT gives the same optimum
  alpha_e_max_deg: 15
  thrust_limit: true
  tilt_step: exact         # integrate the tilt dynamics (16) exactly over a step, not (31)'s expansion
  refit_half_width_deg: 5

planner:
  outer_max_iter: 1        # the refinement makes the plan consistent; a second P1 on H = 180 m is infeasible
  inner_max_iter: 3
  eps_deg: 1
  tube_eps_deg: 1.0e-4

refine:                    # the full-dynamics refinement of Algorithm 1's plan (beyond the paper)
  enabled: true
  path_band_m: 8           # inactive at the optimum (1.5 m); 5 m gives the same plan in 4x the iterations
  path_weight: 1.0e-3      # + w * integral (alt - alt_path)^2 dt in the cost [1/(m^2 s)]
  input_margin: 0.15       # T <= 0.85 T_bar and |M| <= 0.85 M_bar: authority left for the feedback
  alpha_e_margin_deg: 2    # |alpha_e| <= 15 - 2 deg
  gamma_max_deg: 40        # the path itself ends at a 29.5 deg climb
  final_trim: true         # end on the path's slope with the wing at rest
  solver: structured       # the block-tridiagonal interior point (docs/planner.md); ipopt finds the same optimum
  max_iter: 1000           # iteration limit
  max_cpu_s: 120           # IPOPT CPU-time limit [s]
