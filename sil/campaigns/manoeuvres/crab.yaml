# Campaign manoeuvre: IVBB crab at +30 deg, 3 cm/s (steering first, then
# every wheel at 0.24 rad/s). No expectations (see straight.yaml).
name: campaign crab
rover: ivbb
duration_s: 12
commands:
  - {at: 0.0, enable: all}
  - {at: 0.5, manoeuvre: crab, speed_mps: 0.03, angle_deg: 30}
