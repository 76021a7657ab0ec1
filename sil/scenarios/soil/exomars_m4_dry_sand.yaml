# Issue 16: the ExoMars rover (Mars gravity, sil/rovers/exomars.yaml) driving the
# M4 command, straight at 3 cm/s for 100 s, on Wong's dry sand.
name: ExoMars M4 straight on dry sand
description: ExoMars straight at 3 cm/s for 100 s on dry sand (issue 16)
rover: exomars
seed: 1
duration_s: 110
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
  - {at: 101.0, manoeuvre: stop}
terrain:
  kind: flat
  soil: dry_sand_lll
