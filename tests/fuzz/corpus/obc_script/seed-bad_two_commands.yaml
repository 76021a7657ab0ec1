# expect: 7:5: one command per entry
rover: ivbb
duration_s: 10
commands:
  - at: 1
    enable: all
    disable: L
