# ExoMars crab at +30 deg (towards +y), 3 cm/s, for 1 m.
name: ExoMars crab
rover: exomars
duration_s: 50
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: crab, speed_mps: 0.03, angle_deg: 30, distance_m: 1.0}
expect:
  - {kind: direction, window_s: [5, 30], expected: 30, tolerance: 0.5}
  - {kind: distance, expected: 1.0, tolerance_percent: 2}
  - {kind: heading_change, expected: 0, tolerance: 0.5}
