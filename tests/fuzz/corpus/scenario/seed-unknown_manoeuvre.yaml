name: unknown manoeuvre
rover: ivbb
duration_s: 5
commands:
  - {at: 1.0, manoeuvre: moonwalk}
