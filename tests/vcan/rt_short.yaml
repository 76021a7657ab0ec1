# vcan real-time run: ade-sil --bus vcan --realtime steps the plant at
# wall-clock speed (one 1 ms tick per millisecond) against two ade-fw
# processes; the harness reports late ticks and its worst wait for the MOTOR
# frames, the ADEs their step counts. IVBB straight at 3 cm/s, 5 s.
name: vcan realtime straight
description: short straight at wall-clock speed over vcan (tests/vcan)
rover: ivbb
seed: 1
duration_s: 5
commands:
  - at: 0.0
    enable: all
  - at: 1.0
    manoeuvre: straight
    speed_mps: 0.03
expect:
  - kind: lateral_drift
    name: lateral drift
    max: 0.01
  - kind: flight_bus_load
    name: flight-bus load
    max: 30
