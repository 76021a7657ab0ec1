# Steering P sweep of the source §6.5.2 (fig. 6.10): Kp from 1,000 to 50,000
# (1,000, 5,000, 10,000, 25,000, 50,000), no integral term, front right axis,
# rover at rest, pi/6 through the trapezoidal planner (sweeps/str_step.yaml).
# Units (docs/reference.md §3): source N·mm per rad of angle error; scaled at the
# tuned point, Kp 50,000 <-> kp_a_per_radps 1.5 (kp = Kp x 3e-5). The firmware's
# steering loop is (kp + ki/s)·(w_rate·e_rate + w_pos·e_pos): with ki 0 it is a
# proportional action on the angle error (kp·w_pos) with rate damping (kp·w_rate).
name: STR P sweep (source 6.5.2, fig. 6.10)
description: steering kp 0.03 .. 1.5 A/(rad/s) (source Kp 1,000 .. 50,000), ki 0
seeds: 1
manoeuvres:
  - {name: str_step, scenario: sweeps/str_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: str, label: kp, values: [0.03, 0.15, 0.3, 0.75, 1.5]}
    - {firmware: ki_a_per_rad, axes: str, label: ki, values: [0]}
  metrics: {axis: str_fr, step_s: 1.0, tail_s: 1.0}
