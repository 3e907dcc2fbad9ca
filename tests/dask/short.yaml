# A short forward transition (120 m up to 20 m/s, planned in about a second) with a batch section: small
# enough that scripts/dask_batch.py's test flies a few shards in seconds (tests/dask/dask_batch_test.py).
name: dask_short
description: >
  120 m level transition from 0.5 to 20 m/s through random gusts and turbulence, with model error.

aircraft: ../../models/vahana.xml

path: {type: level, length_m: 120}
mesh: {steps: 240}
boundary: {V0_mps: 0.5, Vf_mps: 20, iw0_deg: 75}

batch:
  controllers: [open_loop, tvlqr]
  gust: {amplitude_mps: {uniform: [1, 4]}, start_m: {uniform: [10, 60]}, direction_deg: {choice: [-90, 90]}}
  turbulence: {w20_mps: {uniform: [0, 7.7]}}
  perturb: {mass: {uniform_pct: 10}, wing_inertia: {normal_pct: 3}, lift: {uniform_pct: 10},
            drag: {uniform_pct: 10}, thrust_limit: {uniform_pct: 5}}
