# Issue 16: ivbb_m1_ackermann of the validation set on Wong's dry sand (sil/rovers/soils.yaml)
# instead of rigid ground; no expectations of the rigid run apply. Compare with validation/ivbb_m1_ackermann.yaml.
name: M1 Ackermann on dry sand
description: IVBB double Ackermann, 3 cm/s at the virtual wheel, heading -35 deg (source 8.3 M1)
rover: ivbb
seed: 1
duration_s: 200
commands:
  - at: 0.0
    enable: all
  - at: 1.0
    manoeuvre: ackermann
    speed_mps: 0.03
    heading_deg: -35
terrain:
  kind: flat
  soil: dry_sand_lll
