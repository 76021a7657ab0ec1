# ExoMars climbing a 0.15 m step: a box across the path 1 m ahead, straight at 5 cm/s.
name: ExoMars 0.15 m step climb
rover: exomars
duration_s: 80
terrain:
  kind: flat
  mu: 0.8
  boxes:
    - {x_m: 3.0, y_m: 0.0, length_m: 3.0, width_m: 4.0, height_m: 0.15}
commands:
  # Climbing stalls the wheels for seconds: the drive following-error limit is
  # raised for the climb (the default, 0.3 rad for 1 s, is for flat driving).
  - {at: 0.0, param_write: {side: all, axis: 0, name: fe_limit_rad, value: 3.0}}
  - {at: 0.0, param_write: {side: all, axis: 1, name: fe_limit_rad, value: 3.0}}
  - {at: 0.0, param_write: {side: all, axis: 2, name: fe_limit_rad, value: 3.0}}
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.05}
expect:
  # Unobstructed the origin would reach 0.05 m/s * 79 s = 3.95 m; on the step with
  # all six wheels means x > 1.5 + 0.805 + 0.1425 = 2.45 m. 3.6 +- 0.6 m: every wheel
  # is up and the climb cost at most 12 s.
  - {kind: x, name: all wheels up the step, expected: 3.6, tolerance: 0.6}
  - {kind: lateral_drift, max: 0.05}
