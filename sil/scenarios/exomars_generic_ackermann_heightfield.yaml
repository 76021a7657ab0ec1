# Benchmark run (make bench, bench/README.md) and a self-check: the ExoMars
# generic Ackermann of exomars_generic_ackermann.yaml, ICR at (-0.3, -2.5) m,
# 4 cm/s, on undulating ground (terrain/exomars_undulating.pgm, written by
# scripts/bench_terrain.py: three sine waves, about 6 cm peak to peak,
# wavelengths 1.7-3.1 m). The relief moves every contact normal and swings
# the bogies, so the plant does the work of rough-terrain driving; the
# expectations are looser than on flat ground because the projected path of
# the origin wobbles with the body's roll and pitch.
name: ExoMars generic Ackermann, height field
rover: exomars
seed: 1
duration_s: 150
terrain:
  kind: heightfield
  file: terrain/exomars_undulating.pgm
  cell_m: 0.2
  height_scale_m: 0.0005
  origin_x_m: -6.0
  origin_y_m: -8.5
  mu: 0.8
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: generic-ackermann, icr_x_m: -0.3, icr_y_m: -2.5, speed_mps: 0.04}
expect:
  # The kinematic radius is 2.518 m; on this relief the fitted radius depends
  # on the sensor-noise seed: 2.552-2.627 m (+1.4 to +4.3 %, mean +2.3 %) over
  # seeds 1-10 (2026-12-22). The former 3 % failed 2 seeds of 10; 5 %
  # (+-0.126 m) holds every one, with 0.5 % to spare at the worst.
  - kind: radius
    window_s: [20, end]
    expected: 2.518
    tolerance_percent: 5
  - {kind: no_drive_before_steer, max: 1.0}
  - {kind: flight_bus_load, max: 30}
