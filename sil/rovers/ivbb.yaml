# IVBB — the ExoMars locomotion breadboard of source chapter 8, as simulated by
# plant_ode/. Frame: x forward, y left, z up, origin at the centre of the middle
# axle (wheel-centre height). SI units unless the key name says otherwise.
# "source" = A. Barbero, Multi-body code and software control co-simulation for
# the dynamic behaviour analysis of rover exploration vehicle (master thesis,
# Politecnico di Torino, 2018), by chapter or section; "REF" = docs/reference.md;
# "ASSUMED" = our own engineering estimate, stated because the source does not
# give the number.
name: ivbb
# Earth test hall: the breadboard is built at ~38 % of the flight mass so that
# its wheel loads on Earth match the flight rover's on Mars (source 8.1).
gravity_mps2: 9.81

geometry:
  track_m: 1.20           # REF §1, w
  front_m: 0.70           # REF §1, a (middle to front axle)
  rear_m: 0.70            # REF §1, b (middle to rear axle)
  wheel_radius_m: 0.125   # REF §1, r
  wheel_width_m: 0.10     # ASSUMED (breadboard wheels narrower than flight 0.12 m)
  side_pivot_x_m: 0.35    # source 5: side-bogie pivot central between front and middle wheels (a/2)
  side_pivot_z_m: 0.25    # ASSUMED: pivot 0.25 m above the wheel centres (body lower front corner)
  rear_pivot_x_m: -0.70   # source 5: rear-bogie pivot at the rear centre; put on the rear axle line
  rear_pivot_z_m: 0.25    # ASSUMED: same height as the side pivots
  body_cm_z_m: 0.40       # REF §1: CM over the middle axle; height ASSUMED 0.40 m above the axle
  side_bogie_cm_x_m: 0.35 # ASSUMED: beam symmetric about its pivot
  side_bogie_cm_z_m: 0.12 # ASSUMED: beam + legs, about half-way between pivot and wheel centres
  rear_bogie_cm_z_m: 0.12 # ASSUMED: as the side bogies

mass:
  # Total 118 kg = 38 % of the ~310 kg flight rover (REF §1, source 8.1). Split ASSUMED.
  body_kg: 82.0
  body_inertia_kgm2: [4.99, 7.45, 11.21]      # ASSUMED: solid box 1.0 x 0.8 x 0.3 m, 82 kg
  side_bogie_kg: 6.0                          # ASSUMED: beam, two legs and two STR actuators
  side_bogie_inertia_kgm2: [0.05, 0.40, 0.37] # ASSUMED: 0.8 m beam with end masses
  rear_bogie_kg: 6.0                          # ASSUMED
  rear_bogie_inertia_kgm2: [0.72, 0.05, 0.72] # ASSUMED: 1.2 m transverse beam
  wheel_kg: 3.0                               # ASSUMED: wheel with its in-hub DRV actuator
  wheel_inertia_kgm2: [0.0234, 0.0142]        # solid cylinder r 0.125, width 0.10, 3 kg: [axle, diameter]

# Wheel drive (DRV): brushed DC motor + planetary + harmonic drive (source 6.1).
# Numbers shared with the firmware defaults (project actuator table); the source
# gives none, they are representative of a 30 mN·m/A space-qualified motor.
drive:
  torque_constant_nm_per_a: 0.030
  current_limit_a: 1.5
  rotor_inertia_kgm2: 1.0e-6
  gear_ratio: 1000            # motor turns per wheel turn
  efficiency: 0.70
  coulomb_friction_nm: 0.003  # motor side
  viscous_friction_nms_per_rad: 2.0e-6
  detent_torque_nm: 0.006     # motor-side break-away torque (0.2 A at k_t 0.030)
  stiction_rate_radps: 2.0    # ASSUMED: rest scale; above 25x (50 mrad/s at the wheel) the axis is moving
  winding_resistance_ohm: 5.0 # ASSUMED: small precious-metal brushed motor

# Steering (STR): same motor family, lower gearbox efficiency.
steer:
  torque_constant_nm_per_a: 0.030
  current_limit_a: 1.5
  rotor_inertia_kgm2: 1.0e-6
  gear_ratio: 1000
  efficiency: 0.60
  coulomb_friction_nm: 0.003
  viscous_friction_nms_per_rad: 2.0e-6
  detent_torque_nm: 0.006
  stiction_rate_radps: 2.0    # ASSUMED, as drive
  winding_resistance_ohm: 5.0 # ASSUMED
  hard_stop_rad: 1.75         # project actuator table: mechanical stop ±1.75 rad

sensors:
  encoder_counts_per_rev: 2048   # DRV motor-side encoder, 512 lines x4 quadrature (project table)
  pot_adc_bits: 12               # STR joint potentiometer on a 12-bit ADC
  pot_counts_at_zero: 2048       # mid-scale at 0 rad
  pot_counts_per_rad: 1024       # ±2 rad span over the ADC range
  pot_noise_counts: 1            # ±1 count
  pot_open_below_counts: 16      # reading < 16: open circuit
  pot_short_above_counts: 4079   # reading > 4079: short circuit
  steer_rate_radps_per_count: 0.1  # STR motor-side rate sensor, int16 counts
  steer_rate_noise_radps: 0.05   # ASSUMED: half a count, Gaussian sigma
  current_noise_ma: 2.0          # ASSUMED: shunt amplifier + ADC, Gaussian sigma
  ambient_temperature_c: 20.0    # test hall
  temperature_noise_c: 0.1       # ASSUMED: Gaussian sigma
  thermal_resistance_k_per_w: 8.0  # ASSUMED: actuator housing to ambient
  thermal_time_constant_s: 300.0   # ASSUMED

# Locomotion limits (OBC side). IVBB values from source 8.1 / REF §1 where given.
locomotion:
  ackermann_speed_at: virtual_wheel  # source 8.2.1: IVBB commands the speed at the front virtual wheel
  max_heading_deg: 35.0        # source 8.1: Ackermann heading ±35°
  max_speed_mps: 0.10          # source 8.1: ±10 cm/s
  max_crab_deg: 60.0           # source 8.1: crab ≤ 60°
  crab_speed_mps: 0.03         # source 8.1: crab forward only, 3 cm/s
  max_yaw_rate_degps: 5.0      # ASSUMED: point turns run at 3°/s in source 8.3 M2
  steer_tolerance_deg: 1.0     # ASSUMED: "steering reached" window before driving starts
  max_steer_rate_radps: 0.4    # REF §3: STR maximum rate
  max_steer_accel_radps2: 0.3056  # REF §4: trapezoid example q̈_max
  max_wheel_accel_radps2: 0.5  # ASSUMED
  speed_rate_limit_mps2: 0.05  # ASSUMED
  heading_rate_limit_degps: 10.0  # ASSUMED
  steer_joint_limit_rad: 1.70  # ASSUMED: software limit 0.05 rad inside the ±1.75 rad hard stop

# ADE parameter overrides (name: value): drv.NAME / str.NAME set an axis
# parameter of firmware/core/axis_param_table.h on every drive / steering axis,
# a plain NAME a node parameter; the OBC writes them at power-on and the
# firmware's range check validates them (sil/scenario/rover_fw_params.h).
# The IVBB's own drive gains (the source re-tuned its PIDs for the breadboard,
# ch. 9), chosen by `make ivbb-tune` (sil/tools/ivbb_tune.py; criterion in
# sil/campaigns/README.md "Choosing gains" and README "IVBB re-tuning"): from the
# sweep sil/campaigns/sweep_ivbb_drv.yaml, the step-response ranking of
# sweep_pick.py --ref "kp=3 ki=15 w_pos=5" (overshoot < 5 %, |steady-state error|
# < 1 %, ripple no larger than the defaults', shortest settling), then the first
# ranked point that keeps every verdict of the IVBB fault campaigns
# (fault_tolerance.yaml, crc_escape.yaml) and passes M1-M4. Rank 1 (ki 2.5,
# w_pos 1) was rejected: io_sensors_drop_50 / point turn / seed 15 unsafe by
# (f), 2.04 cm beyond the commanded rate (limit 2 cm). Rank 2, below: on the
# IVBB drive step overshoot 10.6 -> 4.2 %, settling (2 %) 0.34 -> 0.49 s,
# steady-state current ripple 4.1 -> 3.7 mA (defaults -> these). kp is the
# default, written for the record. Steering: the defaults (kp 1.5, ki 7.5) are
# admissible and no point of sweep_ivbb_str.yaml settles 5 % sooner.
firmware:
  drv.kp_a_per_radps: 3
  drv.ki_a_per_rad: 2.5
  drv.w_pos_per_s: 2.5
