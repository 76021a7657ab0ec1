# A babbling node on the flight bus: identifier 0x000 (it wins every
# arbitration), 8 bytes, back to back, from t = 8 s for 2 s: the bus is
# saturated and no other frame gets through. The ADEs lose heartbeat and
# commands and stop every axis after 0.3 s; the OBC loses all telemetry and
# latches the FDIR stop after 0.1 s; once the babbling stops, the OBC's stop
# commands reach the ADEs and nothing moves again.
name: babbling node on the flight bus during a straight drive
rover: ivbb
duration_s: 20
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: babble, bus: flight, id: 0x000, dlc: 8, period_us: 0, start_s: 8, duration_s: 2}
expect:
  - {kind: seq_state, name: FDIR latched within 0.2 s, window_s: [0, 8.2], state: fdir}
  - {kind: ade_counter, name: both ADEs timed out, counter: timeouts, min: 2}
  - {kind: rate_peak, name: every wheel at rest 0.9 s after the babbling starts, window_s: [8.9, end], max: 0.005}
  - {kind: drive_current_peak, name: no drive current once stopped, window_s: [9.5, end], max: 0.0}
  - {kind: distance, name: body stops within 2 cm, window_s: [8, end], expected: 0.0, tolerance: 0.02}
  - {kind: seq_state, name: FDIR still latched, state: fdir}
