# expect: 9:9: goes back in time
rover: ivbb
duration_s: 10
commands:
  - at: 2
    enable: all
  - at: 3
    manoeuvre: stop
  - at: 2.5
    disable: L
