# vcan injection run: IVBB straight at 3 cm/s for 8 s while tests/vcan/vm_tests.sh
# injects bad frames on vcan0 with cansend (wrong CRC, wrong length, unknown
# ID, a replayed frame with a stale counter). The ADEs must reject and count
# them, and the manoeuvre must still hold: distance 0.03 * (9.0 - 1.05) m.
name: vcan inject straight
description: short straight under cansend injection (tests/vcan)
rover: ivbb
seed: 1
duration_s: 10
commands:
  - at: 0.0
    enable: all
  - at: 1.0
    manoeuvre: straight
    speed_mps: 0.03
  - at: 9.0
    manoeuvre: stop
expect:
  - kind: distance
    name: distance travelled
    expected: 0.2385
    tolerance_percent: 3
  - kind: lateral_drift
    name: lateral drift
    max: 0.01
  - kind: rate
    name: steady wheel rate
    window_s: [4, 8.5]
    values: [0.24, 0.24, 0.24, 0.24, 0.24, 0.24]
    tolerance_percent: 1
