# Steering PI sweep of the source §6.5.2 (fig. 6.11): Kp 50,000 with Ki 1,000,
# 5,000 and 10,000, front right axis, pi/6 (sweeps/str_step.yaml). Units as
# sweep_str_p.yaml for kp (1.5 A/(rad/s)); Ki scaled at the middle value,
# Ki 5,000 <-> ki_a_per_rad 7.5 (the firmware default): ki = Ki x 0.0015, so
# 1.5, 7.5 and 15 A/rad.
name: STR PI sweep (source 6.5.2, fig. 6.11)
description: steering kp 1.5, ki 1.5 / 7.5 / 15 A/rad (source Kp 50,000, Ki 1,000 / 5,000 / 10,000)
seeds: 1
manoeuvres:
  - {name: str_step, scenario: sweeps/str_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: str, label: kp, values: [1.5]}
    - {firmware: ki_a_per_rad, axes: str, label: ki, values: [0, 1.5, 7.5, 15.0]}
  metrics: {axis: str_fr, step_s: 1.0, tail_s: 1.0}
