# Issue 16: exomars_point_turn (sil/scenarios/exomars_point_turn.yaml) on Wong's dry sand instead of rigid ground;
# no expectations of the rigid run apply.
name: ExoMars point turn on dry sand
rover: exomars
duration_s: 40
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: point-turn, rate_degps: -4, rotation_deg: 90}
terrain:
  kind: flat
  soil: dry_sand_lll
