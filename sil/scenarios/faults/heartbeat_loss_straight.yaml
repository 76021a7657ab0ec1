# OBC heartbeat loss during a straight drive: the OBC_HEARTBEAT frames are lost
# from t = 8 s to t = 12 s while the axis commands keep flowing (command loss
# is command_loss_crab.yaml). Both ADEs time out on the heartbeat (0.3 s) and
# make a controlled stop of every axis (0.48 s at 0.5 rad/s^2), count the
# timeout, and ignore the axis commands until heartbeats are back; with the
# drives idle their bridges are off (no current). This is not a rover fault:
# the OBC does not latch FDIR, and once the heartbeat is back the fresh
# commands start the drives again.
name: OBC heartbeat loss during a straight drive
rover: ivbb
duration_s: 20
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: heartbeat_loss, start_s: 8, duration_s: 4}
expect:
  - {kind: rate_peak, name: drives at rest 0.9 s after the loss, window_s: [8.9, 12], max: 0.005}
  - {kind: drive_current_peak, name: no drive current after the timeout stop, window_s: [9.0, 12], max: 0.0}
  - {kind: ade_counter, name: both ADEs counted the heartbeat timeout, counter: timeouts, side: l, min: 1}
  - {kind: ade_counter, name: ADE-R counted the heartbeat timeout, counter: timeouts, side: r, min: 1}
  - {kind: steer, name: steering holds, window_s: [8, 12], values: [0, 0, 0, 0, 0, 0], tolerance: 0.2}
  - {kind: seq_state, name: no FDIR (the ADEs stopped on their own), state: move}
  - {kind: rate, name: driving again after the loss, window_s: [15, 20], values: [0.24, 0.24, 0.24, 0.24, 0.24, 0.24], tolerance_percent: 1}
