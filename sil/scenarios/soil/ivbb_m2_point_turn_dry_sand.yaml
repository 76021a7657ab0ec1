# Issue 16: ivbb_m2_point_turn of the validation set on Wong's dry sand (sil/rovers/soils.yaml)
# instead of rigid ground; no expectations of the rigid run apply. Compare with validation/ivbb_m2_point_turn.yaml.
name: M2 point turn on dry sand
description: IVBB point turn at 3 deg/s for 300 deg (source 8.3 M2)
rover: ivbb
seed: 1
duration_s: 125
commands:
  - at: 0.0
    enable: all
  - at: 1.0
    manoeuvre: point-turn
    rate_degps: 3
    rotation_deg: 300
terrain:
  kind: flat
  soil: dry_sand_lll
