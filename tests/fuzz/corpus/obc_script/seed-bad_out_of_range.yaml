# expect: 8:18: outside
rover: ivbb
duration_s: 10
commands:
  - at: 0
    manoeuvre: ackermann
    speed_mps: 0.03
    heading_deg: 135
