# Jammed steering: FL's steering joint locks at 0 at t = 0.5 s, before a
# crab at 30 deg is commanded. The sequencer steers first; STR FL cannot
# follow its planned position and ADE-L latches a following or stall fault
# on it; the OBC latches the FDIR stop before any wheel is driven.
name: steering of FL jammed before a crab
rover: ivbb
duration_s: 15
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: crab, speed_mps: 0.03, angle_deg: 30}
faults:
  - {kind: steer_jammed, wheel: FL, start_s: 0.5}
expect:
  - {kind: seq_state, name: FDIR latched, window_s: [0, 5], state: fdir}
  - {kind: seq_state, name: FDIR still latched, state: fdir}
  - {kind: rate_peak, name: no wheel driven, max: 0.005}
  - {kind: distance, name: rover does not move, expected: 0.0, tolerance: 0.005}
