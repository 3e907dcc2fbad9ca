name: long
aircraft: ../models/vahana.xml
path:
  type: segments
  segments: [{length_m: 1000000, gamma_deg: 0}, {length_m: 1000000, gamma_deg: 1}, {length_m: 1000000, gamma_deg: 0}]
boundary: {V0_mps: 0.5, Vf_mps: 20, iw0_deg: 75}
