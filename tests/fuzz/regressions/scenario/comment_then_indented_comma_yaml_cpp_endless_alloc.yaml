#  / |fÙ is small: = T
































Ùîõ–‘™õõß   # 2
  ,