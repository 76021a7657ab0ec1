# IVBB drive step for the re-tuning sweep (source ch. 9 re-tuned the PIDs for
# the breadboard): as drv_step.yaml on the IVBB, 0 -> 0.24 rad/s (3 cm/s at
# r = 0.125 m) at 1 s with the largest acceleration the firmware takes.
name: IVBB DRV step (sweep)
description: every IVBB drive axis 0 -> 0.24 rad/s at 1 s, rover at rest
rover: ivbb
duration_s: 4
locomotion: false
commands:
  - at: 0.0
    param_write: {side: all, axis: all, name: cmd_timeout_s, value: 10}
  - at: 0.0
    enable: all
  - {at: 1.0, message: CMD_DRV_FL, signals: {Mode: RATE, Target: 0.24, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_FR, signals: {Mode: RATE, Target: 0.24, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_ML, signals: {Mode: RATE, Target: 0.24, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_MR, signals: {Mode: RATE, Target: 0.24, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_RL, signals: {Mode: RATE, Target: 0.24, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_RR, signals: {Mode: RATE, Target: 0.24, AccelLimit: 2.0}}
