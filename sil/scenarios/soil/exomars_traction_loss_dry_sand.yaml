# Issue 16: traction loss. The ExoMars rover is told to drive straight up a 10
# degree slope of Wong's dry sand at 3 cm/s. With these soil values its wheels
# cannot make the drawbar pull the slope asks (DP/W of this sand stays below
# 0.085 at any slip, docs/reference.md §6): every wheel spins at slip ~0.99
# and the rover slides 0.18 m down the slope in 40 s while its wheels turn
# forward, at the commanded rate.
#
# What the rover observes: nothing. The ADE rate loops hold every wheel at its
# commanded rate (they see their encoders, not the ground), the currents stay
# well below the 1.5 A limit, no ADE fault is raised, and the sequencer stays
# in MOVE until the scripted stop and then halts normally: no part of the
# firmware or the sequencer compares wheel odometry with body motion, so a
# spinning rover is reported as driving. The expectations below pin that down.
name: ExoMars traction loss on a 10 deg dry-sand slope
description: ExoMars told to climb 10 degrees of dry sand at 3 cm/s; it slides back with spinning wheels (issue 16)
rover: exomars
seed: 1
duration_s: 45
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
  - {at: 41.0, manoeuvre: stop}
terrain:
  kind: slope
  rise_x_deg: 10
  soil: dry_sand_lll
expect:
  - kind: direction
    name: the rover moves down the slope (backwards) while driving forwards
    window_s: [5, 40]
    expected: 180
    tolerance: 10
  - kind: rate
    name: every wheel at its commanded rate (0.03 / 0.1425 rad/s)
    window_s: [5, 40]
    values: [0.2105, 0.2105, 0.2105, 0.2105, 0.2105, 0.2105]
    tolerance_percent: 3
  - {kind: drive_current_peak, name: drive currents below the 1.5 A limit, window_s: [5, 40], max: 1.2}
  - {kind: seq_state, name: the sequencer is still moving, window_s: [0, 40], state: move}
  - {kind: seq_state, name: the sequencer halts normally at the scripted stop, state: stop}
