# ExoMars generic point turn about (0.3, 0.2) m (inside the footprint), +3 deg/s
# until 60 deg. The origin circles the ICR at radius hypot(0.3, 0.2) = 0.361 m.
name: ExoMars generic point turn
rover: exomars
duration_s: 40
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: generic-point-turn, icr_x_m: 0.3, icr_y_m: 0.2, rate_degps: 3, rotation_deg: 60}
expect:
  - {kind: heading_change, expected: 60, tolerance_percent: 2}
  - {kind: radius, window_s: [8, 22], expected: 0.3606, tolerance_percent: 3}
  - {kind: no_drive_before_steer, max: 1.0}
