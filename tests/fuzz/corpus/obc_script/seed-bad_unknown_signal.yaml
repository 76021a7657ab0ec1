# expect: 7:27: has no signal 'Speed'
rover: ivbb
duration_s: 10
commands:
  - at: 1
    message: CMD_DRV_FL
    signals: {Mode: RATE, Speed: 0.1}
