# IVBB steering re-tuning: a kp x ki grid around the firmware defaults (kp 1.5
# A/(rad/s), ki 7.5 A/rad, w_pos 5 /s) on the IVBB steering step
# (sweeps/ivbb_str_step.yaml); criterion as sweep_ivbb_drv.yaml.
name: IVBB STR re-tuning sweep
description: IVBB steering kp 0.5 .. 4.5 A/(rad/s) x ki 2.5 .. 22.5 A/rad
seeds: 1
manoeuvres:
  - {name: ivbb_str_step, scenario: sweeps/ivbb_str_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: str, label: kp, values: [0.5, 0.75, 1.5, 3.0, 4.5]}
    - {firmware: ki_a_per_rad, axes: str, label: ki, values: [2.5, 3.75, 7.5, 15, 22.5]}
  metrics: {axis: str_fr, step_s: 1.0, tail_s: 1.0}
