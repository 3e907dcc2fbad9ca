name: dev
aircraft: /dev/zero
path: {type: level, length_m: 100}
boundary: {V0_mps: 0.5, Vf_mps: 20, iw0_deg: 75}
