# A 6 s straight drive: the harness tests' quick scenario.
name: short straight
rover: ivbb
duration_s: 6
commands:
  - {at: 0.0, enable: all}
  - {at: 0.5, manoeuvre: straight, speed_mps: 0.03}
expect:
  # 0.03 m/s from t = 0.55 s, less the wheel and speed ramps: 0.1547 m
  - {kind: distance, expected: 0.155, tolerance_percent: 3}
  - {kind: flight_bus_load, max: 30}
