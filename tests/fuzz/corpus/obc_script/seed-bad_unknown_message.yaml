# expect: 6:14: unknown message 'CMD_DRV_XX'
rover: ivbb
duration_s: 10
commands:
  - at: 1
    message: CMD_DRV_XX
    signals: {Mode: RATE}
