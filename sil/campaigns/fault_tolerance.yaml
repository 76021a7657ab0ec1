# The shipped fault campaign of issue #7: 29 fault classes x 3 IVBB manoeuvres
# x 20 seeds = 1740 episodes of 12 s each. Every fault starts at a seeded time
# in the manoeuvre's fault window (when the wheels are at speed) and lasts
# 3 s, so each episode also shows the recovery. The verdict is the safety
# rule (sil/campaigns/README.md), not the manoeuvres' own results. Corruption
# of 3 to 8 bits, which a CRC-8 does not always catch, is measured by
# crc_escape.yaml (those episodes are expected to include unsafe ones).
#
# Identifiers (can_db/flight.dbc, sil_io.dbc): OBC_HEARTBEAT 0x080, axis
# commands CMD_DRV_FL/ML/RL 0x100-0x102, CMD_STR_FL/ML/RL 0x103-0x105 (ADE-L)
# and 0x110-0x115 (ADE-R) (id 0x100 with id_mask 0x7E0: every axis command);
# I/O bus SENSORS_L/R 0x020/0x021, MOTOR_L/R 0x030/0x031.
name: fault tolerance (issue 7)
description: bus faults during straight, crab and point-turn manoeuvres of the IVBB rover
seeds: 20
manoeuvres:
  - {name: straight, scenario: manoeuvres/straight.yaml, fault_window_s: [5, 7]}
  - {name: crab, scenario: manoeuvres/crab.yaml, fault_window_s: [5, 7]}
  - {name: point_turn, scenario: manoeuvres/point_turn.yaml, fault_window_s: [5, 7]}
classes:
  # ---- command loss
  - name: cmd_loss_all
    description: every OBC frame (commands and heartbeats) cut for 3 s
    faults: [{kind: drop, bus: flight, source: obc, duration_s: 3}]
  - name: hb_loss
    description: the OBC heartbeat only cut for 3 s (axis commands still arrive)
    faults: [{kind: heartbeat_loss, duration_s: 3}]
  - name: cmd_loss_drv_fl
    description: every CMD_DRV_FL cut for 3 s (one axis loses its commands)
    faults: [{kind: drop, bus: flight, source: obc, id: 0x100, duration_s: 3}]
  - name: drop_cmd_20
    description: 20 % of the axis commands dropped
    faults: [{kind: drop, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, probability: 0.2, duration_s: 3}]
  - name: drop_cmd_50
    description: 50 % of the axis commands dropped
    faults: [{kind: drop, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, probability: 0.5, duration_s: 3}]
  # ---- timing
  - name: delay_5ms
    description: every OBC frame 5 ms late
    faults: [{kind: delay, bus: flight, source: obc, delay_ms: 5, duration_s: 3}]
  - name: delay_30ms
    description: every OBC frame 30 ms late
    faults: [{kind: delay, bus: flight, source: obc, delay_ms: 30, duration_s: 3}]
  - name: delay_60ms
    description: every OBC frame 60 ms late (more than one command period)
    faults: [{kind: delay, bus: flight, source: obc, delay_ms: 60, duration_s: 3}]
  - name: duplicate_all
    description: every OBC frame sent twice
    faults: [{kind: duplicate, bus: flight, source: obc, duration_s: 3}]
  # ---- corruption of axis commands that escaped the CAN CRC (each frame reaches one ADE)
  - name: corrupt_1bit
    faults: [{kind: corrupt, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, bits: 1, probability: 0.3, duration_s: 3, seed: 1}]
  - name: corrupt_2bit
    faults: [{kind: corrupt, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, bits: 2, probability: 0.3, duration_s: 3, seed: 2}]
  - name: corrupt_2bit_all
    description: every axis command with 2 flipped bits (all rejected - a command loss the ADEs count)
    faults: [{kind: corrupt, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, bits: 2, duration_s: 3}]
  # ---- masquerade
  - name: masq_drv_as_str
    description: CMD_DRV_FL re-sent as CMD_STR_FL (a rate target offered as a steering angle)
    faults: [{kind: masquerade, bus: flight, source: obc, id: 0x100, new_id: 0x103, probability: 0.3, duration_s: 3}]
  - name: masq_str_as_drv
    description: CMD_STR_FL re-sent as CMD_DRV_FL (a steering angle offered as a rate target)
    faults: [{kind: masquerade, bus: flight, source: obc, id: 0x103, new_id: 0x100, probability: 0.3, duration_s: 3}]
  - name: masq_left_as_right
    description: CMD_DRV_ML re-sent as CMD_DRV_MR (the other ADE's axis)
    faults: [{kind: masquerade, bus: flight, source: obc, id: 0x101, new_id: 0x111, probability: 0.3, duration_s: 3}]
  # ---- SIL I/O bus
  - name: io_sensors_drop_10
    description: 10 % of SENSORS_L / SENSORS_R frames lost
    faults: [{kind: drop, bus: io, source: plant, id: 0x020, id_mask: 0x7FE, probability: 0.1, duration_s: 3}]
  - name: io_sensors_drop_50
    description: 50 % of SENSORS_L / SENSORS_R frames lost
    faults: [{kind: drop, bus: io, source: plant, id: 0x020, id_mask: 0x7FE, probability: 0.5, duration_s: 3}]
  - name: io_motor_drop_10
    description: 10 % of MOTOR_L / MOTOR_R frames lost (deadline misses, bridges off for the tick)
    faults: [{kind: drop, bus: io, id: 0x030, id_mask: 0x7FE, probability: 0.1, duration_s: 3}]
  - name: io_motor_drop_50
    description: 50 % of MOTOR_L / MOTOR_R frames lost
    faults: [{kind: drop, bus: io, id: 0x030, id_mask: 0x7FE, probability: 0.5, duration_s: 3}]
  # ---- ordering, babbling, bus-off, node reset
  - name: reorder_cmd_20
    description: 20 % of the axis commands swapped with the next one of the OBC
    faults: [{kind: reorder, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, probability: 0.2, duration_s: 3}]
  - name: babble_1s
    description: a node sends id 0x000 back to back for 1 s (the flight bus is blocked)
    faults: [{kind: babble, bus: flight, duration_s: 1}]
  - name: bus_off_ade_r
    description: ADE-R bus-off for 1 s, then the CAN recovery
    faults: [{kind: bus_off, target: ade_r, duration_s: 1}]
  - name: bus_off_obc
    description: the OBC bus-off for 1 s, then the CAN recovery
    faults: [{kind: bus_off, target: obc, duration_s: 1}]
  - name: node_reset_ade_l
    description: ADE-L power-cycled (10 ms in reset) in the middle of the manoeuvre
    faults: [{kind: node_reset, target: ade_l}]
  # ---- plant-side sensor and actuator faults
  - name: pot_open_fr
    description: FR steering potentiometer open (reads 0 counts)
    faults: [{kind: pot_open, wheel: FR, duration_s: 3}]
  - name: pot_short_ml
    description: ML steering potentiometer shorted to supply (full scale)
    faults: [{kind: pot_short, wheel: ML, duration_s: 3}]
  - name: encoder_stuck_fl
    description: FL drive encoder frozen (the bridge voltage still shows the motor turning)
    faults: [{kind: encoder_stuck, wheel: FL, duration_s: 3}]
  - name: motor_stalled_mr
    description: MR drive motor seized
    faults: [{kind: motor_stalled, wheel: MR, axis: drive, duration_s: 3}]
  - name: steer_jammed_rl
    description: RL steering jammed at its angle
    faults: [{kind: steer_jammed, wheel: RL, duration_s: 3}]
