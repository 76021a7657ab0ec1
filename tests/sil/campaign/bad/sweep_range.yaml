# kp above the firmware table's 1000 A/(rad/s): refused where it is written.
name: bad sweep
seeds: 1
manoeuvres:
  - {name: drv_step, scenario: ../../../../sil/campaigns/sweeps/drv_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: drv, values: [1.5, 5000]}
  metrics: {axis: drv_fr}
