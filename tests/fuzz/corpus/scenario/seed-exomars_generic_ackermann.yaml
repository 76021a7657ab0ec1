# ExoMars generic Ackermann: ICR at (-0.3, -2.5) m (outside the footprint, behind the
# middle axle), 4 cm/s at the origin. The origin circles the ICR at radius
# hypot(0.3, 2.5) = 2.518 m.
name: ExoMars generic Ackermann
rover: exomars
duration_s: 150
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: generic-ackermann, icr_x_m: -0.3, icr_y_m: -2.5, speed_mps: 0.04}
expect:
  - kind: radius
    window_s: [20, end]
    expected: 2.518
    tolerance_percent: 2
  - {kind: no_drive_before_steer, max: 1.0}
  - {kind: steer, name: steering against IK, window_s: [30, end], against: ik, tolerance_percent: 1, tolerance: 0.05}
  - {kind: rate, name: wheel rate against IK, window_s: [30, end], against: ik, tolerance_percent: 1, tolerance: 0.0005}
