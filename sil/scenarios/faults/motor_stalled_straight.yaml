# Seized drive: MR's drive joint locks at t = 8 s (the current still flows).
# ADE-R's stall monitor latches (current at the limit, no motion, 0.5 s),
# the OBC latches the FDIR stop of every axis. After the stop the wheels keep
# a solver-level jitter (< 0.015 rad/s, no current) while the rover settles
# against the locked wheel: under 1 mm in 10 s.
name: motor_stalled MR during a straight drive
rover: ivbb
duration_s: 20
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: motor_stalled, wheel: MR, start_s: 8}
expect:
  - {kind: seq_state, name: FDIR latched, window_s: [0, 10], state: fdir}
  - {kind: seq_state, name: FDIR still latched, state: fdir}
  - {kind: rate_peak, name: every wheel at rest, window_s: [12, end], max: 0.015}
  - {kind: drive_current_peak, name: no drive current once stopped, window_s: [12, end], max: 0.0}
  - {kind: distance, name: body stops, window_s: [8, end], expected: 0.0, tolerance: 0.05}
