# Issue 16: the ExoMars rover climbing a 3 degree slope of Wong's dry sand at a
# commanded 3 cm/s for 40 s (one point of the slip against slope curve, README).
name: ExoMars climb 3 deg on dry sand
description: ExoMars straight up a 3 degree slope of dry sand at 3 cm/s (issue 16)
rover: exomars
seed: 1
duration_s: 45
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
  - {at: 41.0, manoeuvre: stop}
terrain:
  kind: slope
  rise_x_deg: 3
  soil: dry_sand_lll
# False-alarm check of the slip monitor (firmware/locomotion/slip_monitor.h, in
# make test-soil): the rover makes slow progress at slip ~0.66, below the 0.8
# threshold even with the VO noise, so the sequencer drives on in MOVE to the
# scripted stop and halts normally (no FDIR).
expect:
  - {kind: seq_state, name: still driving at the end of the drive (no traction-loss FDIR), window_s: [0, 40.9], state: move}
  - {kind: seq_state, name: halts normally at the scripted stop, state: stop, reason: aligned}
  - kind: distance
    name: climbs about 0.393 m in the 40 s drive
    window_s: [1, 41]
    expected: 0.393
    tolerance: 0.02
