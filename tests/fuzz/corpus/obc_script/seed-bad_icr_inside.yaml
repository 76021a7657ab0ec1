# expect: 5:5: rejected by the IK
rover: ivbb
duration_s: 10
commands:
  - at: 1
    manoeuvre: generic-ackermann
    icr_x_m: 0
    icr_y_m: 0.2
    speed_mps: 0.03
