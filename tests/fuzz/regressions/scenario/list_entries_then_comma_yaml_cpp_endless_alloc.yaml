Ÿpe<= 5.05  # 
  - mthe _bar
  - _mae_d_ba&
  - mthe _bar
  ,- max_a