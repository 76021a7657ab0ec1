# Drive P sweep of the source §6.5.1 (fig. 6.8): proportional action only, the
# source's Kp 100, 500, 1,000, 5,000, 10,000 plus its chosen 2,000, front right
# wheel, 3 cm/s step (sweeps/drv_step.yaml).
#
# Units (docs/reference.md §3): the source's gains are joint torques in N·mm per
# rad/s of rate error; the firmware commands motor current through
# (kp + ki/s)·(w_rate·e_rate + w_pos·e_pos). Each gain is scaled at the tuned
# point, the source's final value <-> the firmware default: drive Kp 2,000 <->
# kp_a_per_radps 3.0 (kp = Kp x 0.0015), Ki 100 <-> ki_a_per_rad 15
# (ki = Ki x 0.15). "P only" as in the source: ki 0 and the position weight
# w_pos_per_s 0, so the current is kp·(rate error) and nothing integrates.
name: DRV P sweep (source 6.5.1, fig. 6.8)
description: drive kp 0.15 .. 15 A/(rad/s) (source Kp 100 .. 10,000), ki 0, w_pos 0
seeds: 1
manoeuvres:
  - {name: drv_step, scenario: sweeps/drv_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: drv, label: kp, values: [0.15, 0.75, 1.5, 3.0, 7.5, 15.0]}
    - {firmware: ki_a_per_rad, axes: drv, label: ki, values: [0]}
    - {firmware: w_pos_per_s, axes: drv, label: w_pos, values: [0]}
  metrics: {axis: drv_fr, step_s: 1.0}
