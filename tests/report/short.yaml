# A short forward transition (120 m level, up to 20 m/s: about 9 s of flight, planned in about a
# second) with a small video and a batch section, for the headless-browser check of both report pages
# (tests/report/check_reports_chromium.py).
name: report_short
description: >
  120 m level transition from 0.5 to 20 m/s, a 320x180 video, and a few Monte Carlo samples through
  gusts, turbulence and model error.

aircraft: ../../models/vahana.xml

path: {type: level, length_m: 120}
mesh: {steps: 240}
boundary: {V0_mps: 0.5, Vf_mps: 20, iw0_deg: 75}
render: {width: 320, height: 180, fps: 10, figure_size: [800, 500]}

batch:
  controllers: [open_loop, tvlqr]
  gust: {amplitude_mps: {uniform: [1, 4]}, start_m: {uniform: [10, 60]}, direction_deg: {choice: [-90, 90]}}
  turbulence: {w20_mps: {uniform: [0, 7.7]}}
  perturb: {mass: {uniform_pct: 10}, wing_inertia: {normal_pct: 3}, lift: {uniform_pct: 10},
            drag: {uniform_pct: 10}, thrust_limit: {uniform_pct: 5}}
