name: long
aircraft: ../models/vahana.xml
path: {type: level, length_m: 1000000}
boundary: {V0_mps: 0.5, Vf_mps: 20, iw0_deg: 75}
