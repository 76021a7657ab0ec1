# Issue 16: ivbb_m4_straight of the validation set on Wong's dry sand (sil/rovers/soils.yaml)
# instead of rigid ground. Compare with validation/ivbb_m4_straight.yaml.
name: M4 straight on dry sand
description: IVBB straight at 3 cm/s for 100 s on Wong's dry sand (issue 16)
rover: ivbb
seed: 1
duration_s: 110
commands:
  - at: 0.0
    enable: all
  - at: 1.0
    manoeuvre: straight
    speed_mps: 0.03
  - at: 101.0
    manoeuvre: stop
terrain:
  kind: flat
  soil: dry_sand_lll
expect:
  - kind: distance
    name: distance travelled on dry sand (rigid ground 2.9985 m)
    expected: 0.810
    tolerance_percent: 5
    reference: {truth: "this plant on soil, README soil table"}
  - kind: rate
    name: steady wheel rate as on rigid ground
    window_s: [10, 95]
    values: [0.24, 0.24, 0.24, 0.24, 0.24, 0.24]
    tolerance_percent: 1
  - kind: lateral_drift
    name: lateral drift
    max: 0.02
