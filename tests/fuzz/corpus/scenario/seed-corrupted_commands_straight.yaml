# Bad input on the flight bus during a straight drive: 8 % of the OBC's axis
# commands get 1 or 2 flipped bits (errors that escaped the CAN CRC), some are
# duplicated, and a few are re-sent under another axis's identifier
# (masquerade). The E2E check (CRC-8 over data ID and payload, alive counter)
# must reject all of them (see ade_l / ade_r counters in summary.json) and the
# drive must not notice: the commands are cyclic, a rejected one is simply
# replaced 50 ms later.
name: corrupted, duplicated and masqueraded commands
rover: ivbb
duration_s: 40
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: corrupt, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, bits: 1, probability: 0.04, start_s: 5, duration_s: 30, seed: 1}
  - {kind: corrupt, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, bits: 2, probability: 0.04, start_s: 5, duration_s: 30, seed: 2}
  - {kind: duplicate, bus: flight, source: obc, id: 0x101, probability: 0.5, start_s: 5, duration_s: 30, seed: 3}
  - {kind: masquerade, bus: flight, source: obc, id: 0x103, new_id: 0x100, probability: 0.1, start_s: 5, duration_s: 30, seed: 4}
expect:
  - {kind: rate, name: drive unaffected, window_s: [5, 35], values: [0.24, 0.24, 0.24, 0.24, 0.24, 0.24], tolerance_percent: 1}
  - {kind: steer, name: steering unaffected, window_s: [5, 35], values: [0, 0, 0, 0, 0, 0], tolerance: 0.1}
  - {kind: lateral_drift, max: 0.01}
