# Campaign manoeuvre: IVBB point turn at 3 deg/s (steering to the point-turn
# angles, then the wheels on opposite sides in opposite directions). No
# expectations (see straight.yaml).
name: campaign point turn
rover: ivbb
duration_s: 12
commands:
  - {at: 0.0, enable: all}
  - {at: 0.5, manoeuvre: point-turn, rate_degps: 3}
