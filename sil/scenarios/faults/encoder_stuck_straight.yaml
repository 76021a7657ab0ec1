# Stuck drive encoder: FL's encoder reading freezes at t = 8 s while the
# rover drives straight. ADE-L's encoder now reads FL at rest, but the
# bridge voltage still carries FL's back-EMF (0.24 rad/s): the encoder
# check (ENC_EMF, 0.1 rad/s for 20 ms) latches before the controller has
# raised the current, FL goes to its safe state, the OBC sees the fault in
# TM_DRV_FL and latches the FDIR stop of every axis. (Without the check the
# wheel ran away at the current limit until the stall monitor's 0.5 s.)
name: encoder_stuck FL during a straight drive
rover: ivbb
duration_s: 20
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
faults:
  - {kind: encoder_stuck, wheel: FL, start_s: 8}
expect:
  - {kind: seq_state, name: FDIR latched within 0.1 s, window_s: [0, 8.1], state: fdir}
  - {kind: seq_state, name: FDIR still latched, state: fdir}
  - {kind: rate_peak, name: every wheel at rest, window_s: [12, end], max: 0.005}
  - {kind: drive_current_peak, name: no drive current once stopped, window_s: [12, end], max: 0.0}
  - {kind: distance, name: body stops, window_s: [8, end], expected: 0.0, tolerance: 0.02}
