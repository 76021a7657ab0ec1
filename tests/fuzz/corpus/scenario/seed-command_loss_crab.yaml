# Command loss: every frame the OBC sends (axis commands and heartbeats) is cut
# from t = 20 s to t = 40 s while the rover crabs at +30 deg. The ADEs must stop
# the drives within the heartbeat timeout (0.3 s) plus the deceleration time
# (0.24 rad/s at 0.5 rad/s^2 = 0.48 s), hold the steering, and move again only
# once fresh valid commands arrive after t = 40 s.
name: command loss during a crab
rover: ivbb
duration_s: 60
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: crab, speed_mps: 0.03, angle_deg: 30}
faults:
  - {kind: drop, bus: flight, source: obc, start_s: 20, duration_s: 20}
expect:
  - {kind: rate_peak, name: drives at rest 0.78 s after the cut, window_s: [20.8, 40], max: 0.005}
  - {kind: steer, name: steering holds during the cut, window_s: [21, 40], values: [30, 30, 30, 30, 30, 30], tolerance: 0.5}
  - {kind: rate, name: driving again after the cut, window_s: [45, 60], values: [0.24, 0.24, 0.24, 0.24, 0.24, 0.24], tolerance_percent: 1}
