# ExoMars crab across a 10 deg side slope: the ground rises towards +y; the rover
# crabs at +20 deg (uphill component) at 3 cm/s for 60 s.
name: ExoMars crab across a 10 deg side slope
rover: exomars
duration_s: 70
terrain: {kind: slope, mu: 0.8, rise_y_deg: 10}
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: crab, speed_mps: 0.03, angle_deg: 20}
  - {at: 61.0, manoeuvre: stop}
expect:
  - {kind: direction, window_s: [10, 60], expected: 20, tolerance: 3}
  - {kind: heading_change, expected: 0, tolerance: 2}
  - {kind: distance, expected: 1.77, tolerance_percent: 5}
