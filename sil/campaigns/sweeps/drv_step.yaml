# Drive step for the sweeps of source §6.5.1 (figs. 6.8-6.9), kept short so that
# an episode costs little: ExoMars rover at rest, no OBC sequencer, every drive
# axis commanded at 1 s from 0 to 0.2105 rad/s (3 cm/s at r = 0.1425 m, as
# sil/scenarios/tuning_drv.yaml) with the largest acceleration the firmware
# takes (2 rad/s^2, so the reference reaches the rate in about 0.1 s).
name: DRV step (sweep)
description: every drive axis 0 -> 0.2105 rad/s at 1 s, rover at rest
rover: exomars
duration_s: 4
locomotion: false
commands:
  - at: 0.0
    param_write: {side: all, axis: all, name: cmd_timeout_s, value: 10}
  - at: 0.0
    enable: all
  - {at: 1.0, message: CMD_DRV_FL, signals: {Mode: RATE, Target: 0.2105, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_FR, signals: {Mode: RATE, Target: 0.2105, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_ML, signals: {Mode: RATE, Target: 0.2105, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_MR, signals: {Mode: RATE, Target: 0.2105, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_RL, signals: {Mode: RATE, Target: 0.2105, AccelLimit: 2.0}}
  - {at: 1.0, message: CMD_DRV_RR, signals: {Mode: RATE, Target: 0.2105, AccelLimit: 2.0}}
