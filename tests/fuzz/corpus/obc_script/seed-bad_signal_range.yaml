# expect: 7:32: outside its range
rover: ivbb
duration_s: 10
commands:
  - at: 1
    message: CMD_STR_FL
    signals: {Mode: 1, Target: 4.0}
