# expect: 6:43: unknown ADE parameter name
rover: ivbb
duration_s: 10
commands:
  - at: 1
    param_write: {side: L, axis: 3, name: kp_gain, value: 1}
