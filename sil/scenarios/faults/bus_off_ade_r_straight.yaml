# Bus-off of ADE-R's flight-bus controller from t = 8 s for 1 s, then its
# recovery (128 x 11 recessive bits, 1.4 ms at 1 Mbit/s). While off ADE-R
# receives neither heartbeats nor commands: it times out (0.3 s) and stops
# its axes; its telemetry does not reach the OBC, which after the telemetry
# timeout (0.1 s) treats FR MR RR as dropped out and latches the FDIR stop:
# ADE-L gets a controlled stop at once, ADE-R once it is back on the bus.
name: ADE-R bus-off during a straight drive
rover: ivbb
duration_s: 20
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: bus_off, target: ade_r, start_s: 8, duration_s: 1}
expect:
  - {kind: seq_state, name: FDIR latched within 0.2 s, window_s: [0, 8.2], state: fdir}
  - {kind: seq_state, name: FDIR still latched after the recovery, state: fdir}
  - {kind: ade_counter, name: ADE-R counted the heartbeat timeout, counter: timeouts, side: r, min: 1}
  - {kind: rate_peak, name: every wheel at rest 0.9 s after the bus-off, window_s: [8.9, end], max: 0.005}
  - {kind: drive_current_peak, name: no drive current once stopped, window_s: [9.5, end], max: 0.0}
  - {kind: distance, name: body stops within 2 cm, window_s: [8, end], expected: 0.0, tolerance: 0.02}
