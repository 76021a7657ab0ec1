# Issue 16: the ExoMars rover climbing a 25 degree slope of Wong's dry sand at a
# commanded 3 cm/s for 40 s (one point of the slip against slope curve, README).
name: ExoMars climb 25 deg on dry sand
description: ExoMars straight up a 25 degree slope of dry sand at 3 cm/s (issue 16)
rover: exomars
seed: 1
duration_s: 45
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
  - {at: 41.0, manoeuvre: stop}
terrain:
  kind: slope
  rise_x_deg: 25
  soil: dry_sand_lll
