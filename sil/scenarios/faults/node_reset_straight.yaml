# Node reset in the middle of a straight drive: ADE-L is power-cycled at
# t = 8 s (10 ms in reset: no MOTOR frame, its bridges off), then comes back
# in STANDBY with every axis disabled, as after power-on. The OBC sees the
# left axes report DISABLED although they had been enabled (TM_*, every
# 20 ms), marks FL ML RL faulty and latches the sequencer's FDIR stop: every
# axis gets a controlled stop (ADE-R ramps its drives down at 0.5 rad/s^2,
# 0.48 s from 0.24 rad/s) so the rover does not drive on with one side dead.
name: ADE-L reset during a straight drive
rover: ivbb
duration_s: 20
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: node_reset, target: ade_l, start_s: 8}
expect:
  - {kind: rate, name: driving before the reset, window_s: [5, 7.9], values: [0.24, 0.24, 0.24, 0.24, 0.24, 0.24], tolerance_percent: 1}
  - {kind: seq_state, name: FDIR stop latched 0.2 s after the reset, window_s: [0, 8.2], state: fdir}
  - {kind: seq_state, name: FDIR stop still latched, state: fdir}
  - {kind: rate_peak, name: every wheel at rest 0.8 s after the reset, window_s: [8.8, end], max: 0.005}
  - {kind: drive_current_peak, name: no drive current once stopped, window_s: [9.5, end], max: 0.0}
  - {kind: distance, name: body stops within 2 cm, window_s: [8, end], expected: 0.0, tolerance: 0.02}
