# IVBB drive re-tuning (the source re-tuned its PIDs for the breadboard, ch. 9;
# both rover files had the ExoMars gains): a kp x ki x w_pos grid around the
# firmware defaults (kp 3.0 A/(rad/s), ki 15 A/rad, w_pos 5 /s;
# docs/reference.md §3) on the IVBB drive step (sweeps/ivbb_drv_step.yaml).
# Choice (README, "IVBB re-tuning"; sil/campaigns/README.md, "Choosing gains"):
# sil/tools/sweep_pick.py --ref "kp=3 ki=15 w_pos=5" ranks the points with an
# overshoot under 5 %, a steady-state error under 1 % and a steady-state current
# ripple no larger than the present gains' by their settling time; `make
# ivbb-tune` then takes the first that keeps every IVBB fault-campaign verdict
# and passes M1-M4 (rank 2, kp 3 ki 2.5 w_pos 2.5: sil/rovers/ivbb.yaml).
name: IVBB DRV re-tuning sweep
description: IVBB drive kp 2 .. 4.5 A/(rad/s) x ki 2.5 .. 15 A/rad x w_pos 1 .. 5 /s
seeds: 1
manoeuvres:
  - {name: ivbb_drv_step, scenario: sweeps/ivbb_drv_step.yaml, fault_window_s: [0, 0]}
sweep:
  grid:
    - {firmware: kp_a_per_radps, axes: drv, label: kp, values: [2.0, 3.0, 4.5]}
    - {firmware: ki_a_per_rad, axes: drv, label: ki, values: [2.5, 5, 10, 15]}
    - {firmware: w_pos_per_s, axes: drv, label: w_pos, values: [1, 2.5, 5]}
  metrics: {axis: drv_fr, step_s: 1.0}
