# Open steering potentiometer: FR's pot reads 0 counts (open circuit) from
# t = 8 s. ADE-R's range check (below pot_min_counts for 5 ms) latches
# SENSOR_RANGE on STR FR; the OBC latches the FDIR stop of every axis.
name: pot_open FR during a straight drive
rover: ivbb
duration_s: 20
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: pot_open, wheel: FR, start_s: 8}
expect:
  - {kind: seq_state, name: FDIR latched, window_s: [0, 10], state: fdir}
  - {kind: seq_state, name: FDIR still latched, state: fdir}
  - {kind: rate_peak, name: every wheel at rest, window_s: [12, end], max: 0.005}
  - {kind: drive_current_peak, name: no drive current once stopped, window_s: [12, end], max: 0.0}
  - {kind: distance, name: body stops, window_s: [8, end], expected: 0.0, tolerance: 0.05}
