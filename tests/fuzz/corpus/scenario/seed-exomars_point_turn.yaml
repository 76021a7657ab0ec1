# ExoMars point turn at -4 deg/s (clockwise) until 90 deg of rotation.
name: ExoMars point turn
rover: exomars
duration_s: 40
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: point-turn, rate_degps: -4, rotation_deg: 90}
expect:
  - {kind: heading_change, expected: -90, tolerance_percent: 1}
  - {kind: distance, name: centre stays in place, expected: 0, tolerance: 0.03}
  - {kind: steer, name: steering against IK, window_s: [10, 20], against: ik, tolerance_percent: 1, tolerance: 0.05}
