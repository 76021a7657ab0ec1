# expect: 8:5: unknown key 'heading_rad'
rover: ivbb
duration_s: 10
commands:
  - at: 0
    manoeuvre: ackermann
    speed_mps: 0.03
    heading_rad: -0.6
