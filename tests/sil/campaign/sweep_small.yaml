# A small sweep for the CLI tests: drive P only at two gains, one seed (2 episodes).
name: sweep small
seeds: 1
manoeuvres:
  - {name: drv_step, scenario: ../../../sil/campaigns/sweeps/drv_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: drv, label: kp, values: [1.5, 15]}
    - {firmware: ki_a_per_rad, axes: drv, label: ki, values: [0]}
    - {firmware: w_pos_per_s, axes: drv, label: w_pos, values: [0]}
  metrics: {axis: drv_fr, step_s: 1.0}
