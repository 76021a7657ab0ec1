# Drive PI sweep of the source §6.5.1 (fig. 6.9): Kp 2,000 and Ki from 0 to 100
# (0, 10, 25, 50, 100), front right wheel, 3 cm/s step (sweeps/drv_step.yaml).
# Units as sweep_drv_p.yaml: kp = Kp x 0.0015 = 3.0 A/(rad/s), ki = Ki x 0.15 =
# 0 .. 15 A/rad; w_pos_per_s 0, so that the integral term is the ki one alone
# (a PI on the rate error, the source's structure).
name: DRV PI sweep (source 6.5.1, fig. 6.9)
description: drive kp 3.0, ki 0 .. 15 A/rad (source Kp 2,000, Ki 0 .. 100), w_pos 0
seeds: 1
manoeuvres:
  - {name: drv_step, scenario: sweeps/drv_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: drv, label: kp, values: [3.0]}
    - {firmware: ki_a_per_rad, axes: drv, label: ki, values: [0, 1.5, 3.75, 7.5, 15.0]}
    - {firmware: w_pos_per_s, axes: drv, label: w_pos, values: [0]}
  metrics: {axis: drv_fr, step_s: 1.0}
