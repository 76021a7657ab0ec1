name: command after the end
rover: ivbb
duration_s: 5
commands:
  - {at: 0.0, enable: all}
  - {at: 7.5, manoeuvre: stop}
