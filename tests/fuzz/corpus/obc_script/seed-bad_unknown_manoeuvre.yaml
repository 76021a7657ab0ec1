# expect: 7:16: must be one of
rover: ivbb
duration_s: 10
commands:
  - at: 0
    speed_mps: 0.1
    manoeuvre: wheelie
