# Steering step for the sweeps of source §6.5.2 (figs. 6.10-6.11), short: the
# rover at rest, every steering axis commanded at 1 s from 0 to pi/6 through
# the firmware's trapezoidal planner (as sil/scenarios/tuning_str.yaml).
name: STR step (sweep)
description: every steering axis 0 -> pi/6 at 1 s, rover at rest
rover: exomars
duration_s: 5
locomotion: false
commands:
  - at: 0.0
    param_write: {side: all, axis: all, name: cmd_timeout_s, value: 10}
  - at: 0.0
    enable: all
  - {at: 1.0, message: CMD_STR_FL, signals: {Mode: POSITION, Target: 0.5236}}
  - {at: 1.0, message: CMD_STR_FR, signals: {Mode: POSITION, Target: 0.5236}}
  - {at: 1.0, message: CMD_STR_ML, signals: {Mode: POSITION, Target: 0.5236}}
  - {at: 1.0, message: CMD_STR_MR, signals: {Mode: POSITION, Target: 0.5236}}
  - {at: 1.0, message: CMD_STR_RL, signals: {Mode: POSITION, Target: 0.5236}}
  - {at: 1.0, message: CMD_STR_RR, signals: {Mode: POSITION, Target: 0.5236}}
