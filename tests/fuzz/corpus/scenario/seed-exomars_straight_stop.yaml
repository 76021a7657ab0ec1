# ExoMars straight at 5 cm/s, then stop: the rates ramp down and the wheels realign.
name: ExoMars straight and stop
rover: exomars
duration_s: 40
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.05}
  - {at: 21.0, manoeuvre: stop}
expect:
  - {kind: distance, expected: 1.0, tolerance_percent: 2}
  - {kind: lateral_drift, max: 0.01}
  - {kind: rate_peak, name: at rest after the stop, window_s: [25, end], max: 0.005}
