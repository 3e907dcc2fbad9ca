,ame: nan
aircraft: ../models/vahana.xml
path: {type: level, length_m: .n}
