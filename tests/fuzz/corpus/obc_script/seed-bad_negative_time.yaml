# expect: 5:9: negative
rover: ivbb
duration_s: 10
commands:
  - at: -1
    enable: all
