# The paper's backward transition (Table II) on a climbing path, as docs/paper-notes.md reads it.
name: paper_backward
description: >
  Backward transition of the paper (scenario 2): V 40 -> 0.1 m/s, i_w(0) = 0 deg. On a level path no
  trim exists below about 20 m/s within |alpha_e| <= 15 deg, so the path climbs and gravity brakes:
  h(x) = H (1 - cos(pi x / 2X)) with H = 200 m, X = 500 m (docs/paper-notes.md's best run; the paper: about 200 m).
aircraft: ../models/vahana.xml

path:
  type: cosine_climb
  height_m: 200            # H
  length_m: 500            # X, horizontal

mesh:
  steps: 1000
  graded: true
  grade_factor: 0.5        # delta_k <= 0.5 m E_k / |f'_k| (docs/paper-notes.md)
  grade_energy_factor: 0.05  # and delta_k <= 0.05 E_k / a_max: |Delta E/E| <= 10% per step (docs/paper-notes.md: 0.5)

boundary:                  # Table II, backward
  V0_mps: 40
  Vf_mps: 0.1
  iw0_deg: 0
  omega0_dps: 0
  gamma0_deg: 0

p1:
  V_min_mps: 0.1
  time_weight: 0.05
  drag_device: 0           # not needed on a climbing path (docs/paper-notes.md); d = 5 only lengthens the transition
  fix_initial_trim: false  # no level trim exists at 40 m/s with alpha_0 = 0 (b0 alone lifts 3.8 kN);
                           # at that speed a mismatch turns gamma by ~1e-3 rad per step, no stiffness
  solver: auto

dc:
  degree: 12
  alpha_fit_deg: [-30, 80]
  grid: [32, 32]
  weights: speed
  mode: table

tube:
  alpha_e_max_deg: 15
  thrust_limit: true
  refit_half_width_deg: 5

planner:
  outer_max_iter: 2        # docs/paper-notes.md: the outer loop met epsilon = 1 deg at its second iteration
  inner_max_iter: 3
  eps_deg: 1
  tube_eps_deg: 1.0e-4
