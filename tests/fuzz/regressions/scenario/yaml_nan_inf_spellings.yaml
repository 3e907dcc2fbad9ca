name: nan
aircraft: ../models/vahana.xml
path: {type: level, length_m: .nan}
boundary: {V0_mps: .inf, Vf_mps: 1e999, iw0_deg: -.Inf}
