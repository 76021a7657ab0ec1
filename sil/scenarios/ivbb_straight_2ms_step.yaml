# The 2 ms ODE step with half-way samples (rates.plant_step_ms: 2, plant.h
# "half-step sampling"): M4's straight at 3 cm/s, shortened to 30 s at speed,
# with M4's expectations. Keeps the option tested; it is not the default
# (bench/README.md: 27 of the 28 shipped scenarios pass with it, the bus-off
# stop does not). Distance: 0.03 m/s * (31 - 1.05) s = 0.8985 m.
name: IVBB straight, 2 ms ODE step
description: M4 straight for 30 s with the plant's half-step sampling
rover: ivbb
seed: 1
duration_s: 35
rates:
  plant_step_ms: 2
commands:
  - {at: 0.0, enable: all}
  - {at: 1.0, manoeuvre: straight, speed_mps: 0.03}
  - {at: 31.0, manoeuvre: stop}
expect:
  - {kind: distance, name: distance travelled, expected: 0.8985, tolerance_percent: 2}
  - {kind: lateral_drift, name: lateral drift, max: 0.01}
  - {kind: rate, name: steady wheel rate, window_s: [10, 30], values: [0.24, 0.24, 0.24, 0.24, 0.24, 0.24], tolerance_percent: 1}
  - {kind: flight_bus_load, name: flight-bus load, max: 30}
