# IVBB drive re-tuning (the source re-tuned its PIDs for the breadboard, ch. 9;
# both rover files had the ExoMars gains): a kp x ki grid around the firmware
# defaults (kp 3.0 A/(rad/s), ki 15 A/rad, w_pos 5 /s; docs/reference.md §3) on
# the IVBB drive step (sweeps/ivbb_drv_step.yaml). Choice criterion (README,
# "IVBB re-tuning"): overshoot under 5 % and steady-state error under 1 %, then
# the shortest settling time to 2 %.
name: IVBB DRV re-tuning sweep
description: IVBB drive kp 1 .. 6 A/(rad/s) x ki 5 .. 30 A/rad
seeds: 1
manoeuvres:
  - {name: ivbb_drv_step, scenario: sweeps/ivbb_drv_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: drv, label: kp, values: [1.0, 1.5, 2.0, 3.0, 4.5, 6.0]}
    - {firmware: ki_a_per_rad, axes: drv, label: ki, values: [5, 7.5, 10, 15, 22.5, 30]}
  metrics: {axis: drv_fr, step_s: 1.0}
