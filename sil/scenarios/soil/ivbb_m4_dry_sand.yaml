# Validation run M4 of the IVBB breadboard (source 8.3, docs/reference.md §5): straight
# at 3 cm/s for 100 s. The seed's rover travelled 2.44 m, its simulation
# 2.91 m; the kinematic truth is 3.00 m minus the ramps. Here the command is
# given at t = 1 s and the stop at t = 101 s; with the speed ramp of the rover
# file (0.05 m/s^2, 0.6 s) the distance is 0.03 m/s times the time at speed
# plus the two ramps = 0.03 * (101 - 1.05) = 2.9985 m.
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
