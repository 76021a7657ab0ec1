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
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.05}
expect:
  - {kind: x, name: past the step, expected: 3.45, tolerance: 0.3}
  - {kind: lateral_drift, max: 0.05}
