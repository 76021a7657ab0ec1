# Drive P sweep of the source §6.5.1 (fig. 6.8): proportional gain only, Kp from
# 100 to 10,000 in the source's units (N·mm per rad/s at the joint). The firmware
# commands current, so its gains are scaled at the project's tuned point
# (docs/reference.md §3): source Kp 2,000 <-> kp_a_per_radps 3.0, i.e.
# kp = Kp x 0.0015 A/(rad/s); source Ki 100 <-> ki_a_per_rad 15, ki = Ki x 0.15.
# Kp 100, 500, 1,000, 2,000, 5,000, 10,000 -> kp 0.15 ... 15.
name: DRV P sweep (source 6.5.1, fig. 6.8)
seeds: 1
manoeuvres:
  - {name: drv_step, scenario: sweeps/drv_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: drv, label: kp, values: [0.15, 0.75, 1.5, 3.0, 7.5, 15.0]}
    - {firmware: ki_a_per_rad, axes: drv, label: ki, values: [0]}
  metrics: {axis: drv_fl, step_s: 1.0}
