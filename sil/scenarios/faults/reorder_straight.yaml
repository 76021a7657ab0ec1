# Reordered commands on the flight bus during a straight drive: a fifth of
# the OBC's CMD_DRV_FL frames are held back and sent after the next
# CMD_DRV_FL (50 ms later), so the ADE sees alive counter n+1 before n. The
# E2E check rejects the late one (a backwards alive counter is a jump, ADE_ERRORS) and the
# drive does not notice: the commands are cyclic.
name: reordered commands during a straight drive
rover: ivbb
duration_s: 30
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: reorder, bus: flight, source: obc, id: 0x100, probability: 0.2, start_s: 5, duration_s: 20, seed: 5}
expect:
  - {kind: ade_counter, name: late frames rejected by the alive counter, counter: counter_jumps, side: l, min: 20}
  - {kind: rate, name: drive unaffected, window_s: [5, 25], values: [0.24, 0.24, 0.24, 0.24, 0.24, 0.24], tolerance_percent: 1}
  - {kind: seq_state, name: no FDIR, state: move}
  - {kind: lateral_drift, max: 0.01}
