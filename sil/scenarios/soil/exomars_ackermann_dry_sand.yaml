# Issue 16: exomars_ackermann (sil/scenarios/exomars_ackermann.yaml) on Wong's dry sand instead of rigid ground;
# no expectations of the rigid run apply.
name: ExoMars Ackermann on dry sand
rover: exomars
duration_s: 120
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: ackermann, speed_mps: 0.05, heading_deg: 20}
terrain:
  kind: flat
  soil: dry_sand_lll
