# Runs fine, but expects a distance the rover cannot cover: must exit 1 with complete logs.
name: failing expectation
rover: ivbb
duration_s: 3
commands:
  - {at: 0.0, enable: all}
  - {at: 0.5, manoeuvre: straight, speed_mps: 0.03}
expect:
  - {kind: distance, expected: 5.0, tolerance: 0.1}
