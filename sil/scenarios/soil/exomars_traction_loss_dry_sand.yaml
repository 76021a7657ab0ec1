# Issue 16: traction loss. The ExoMars rover is told to drive straight up a 10
# degree slope of Wong's dry sand at 3 cm/s. With these soil values its wheels
# cannot make the drawbar pull the slope asks (DP/W of this sand stays below
# 0.085 at any slip, docs/reference.md §6): every wheel spins at slip ~0.99
# and the rover slides down the slope while its wheels turn forward at the
# commanded rate.
#
# What the ADEs observe: nothing wrong. Each rate loop holds its wheel at the
# commanded 0.2105 rad/s (it sees its encoder, not the ground), the currents
# stay well below the 1.5 A limit (0.47 A front, 0.86 A middle, 0.79 A rear),
# no ADE fault is raised.
#
# What the sequencer observes: its slip monitor (firmware/locomotion/
# slip_monitor.h, on by default) compares the wheel odometry with the OBC's
# visual odometry (1 Hz, 5 mm noise): over the 4 s window the wheels claim
# 0.12 m forward while VO sees the rover move back, slip 1.16 (> 1: sliding
# back). Held >= 0.8 for 3 s, it latches FDIR with reason traction_loss at
# t = 7.0 s (6 s after the command): rates 0 at once and a controlled stop of
# every axis. The ADEs ramp the drives down and switch their bridges off; the
# unbraked rover still creeps down the slope at ~2.7 mm/s (it does the same
# after a normal stop: nothing holds the wheels on this sand). With
# slip_monitor: {enabled: false} the rover spins on until the scripted stop
# (docs/design.md "Slip monitor" has both runs).
name: ExoMars traction loss on a 10 deg dry-sand slope
description: ExoMars told to climb 10 degrees of dry sand at 3 cm/s; its wheels spin, the slip monitor stops it (issue 16)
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
    window_s: [2, 6.5]
    expected: 180
    tolerance: 15
  - kind: rate
    name: every wheel at its commanded rate (0.03 / 0.1425 rad/s) until the stop
    window_s: [2, 6.5]
    values: [0.2105, 0.2105, 0.2105, 0.2105, 0.2105, 0.2105]
    tolerance_percent: 3
  - {kind: drive_current_peak, name: drive currents below the 1.5 A limit, window_s: [2, 6.5], max: 1.2}
  - {kind: seq_state, name: the sequencer drives until the monitor fires, window_s: [0, 6.9], state: move}
  - kind: seq_state
    name: FDIR for traction loss within 7 s of the drive command
    window_s: [0, 8]
    state: fdir
    reason: traction_loss
  - {kind: seq_state, name: the FDIR stop stays latched, window_s: [0, 40.9], state: fdir, reason: traction_loss}
  - kind: rate
    name: no wheel driven after the stop (they roll back with the creep, ~0.01 rad/s)
    window_s: [9, 40]
    values: [0, 0, 0, 0, 0, 0]
    tolerance: 0.02
  - {kind: drive_current_peak, name: drive bridges off after the stop, window_s: [9, 40], max: 0.05}
  - kind: distance
    name: slid 2.4 cm down from the drive command to the stop
    window_s: [1, 8]
    expected: 0.024
    tolerance: 0.006
  - kind: distance
    name: creeps 8.8 cm further down in 33 s, unbraked
    window_s: [8, 41]
    expected: 0.088
    tolerance: 0.015
  - {kind: seq_state, name: the scripted STOP clears the FDIR stop, state: stop}
