# expect: 5:9: after the end of the run
rover: ivbb
duration_s: 10
commands:
  - at: 12
    enable: all
