# Corruption of 3 to 8 bits in the axis commands: measures how many corrupted
# frames the ADEs' E2E check (CRC-8 SAE J1850 over data ID and payload, alive
# counter) rejects. A CRC-8 detects every 1- and 2-bit error in these frames
# (fault_tolerance.yaml shows 100 %), but not every error of 3 or more bits:
# a corrupted frame that also passes the alive-counter check is accepted and
# acts for one command period (50 ms), which the rule's clause (d) counts as
# unsafe. This campaign is the measurement of that residual rate (issue #7:
# "the rejection rate for 3 to 8 bits measured and reported"); it exits 1
# while the firmware's E2E check lets such frames through. Each class has its
# own fault seed, so the classes corrupt different frames at different bits.
name: CRC escapes (3 to 8 flipped bits)
seeds: 20
manoeuvres:
  - {name: straight, scenario: manoeuvres/straight.yaml, fault_window_s: [5, 7]}
  - {name: crab, scenario: manoeuvres/crab.yaml, fault_window_s: [5, 7]}
  - {name: point_turn, scenario: manoeuvres/point_turn.yaml, fault_window_s: [5, 7]}
classes:
  - name: corrupt_3bit
    faults: [{kind: corrupt, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, bits: 3, probability: 0.3, duration_s: 3, seed: 3}]
  - name: corrupt_5bit
    faults: [{kind: corrupt, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, bits: 5, probability: 0.3, duration_s: 3, seed: 5}]
  - name: corrupt_8bit
    faults: [{kind: corrupt, bus: flight, source: obc, id: 0x100, id_mask: 0x7E0, bits: 8, probability: 0.3, duration_s: 3, seed: 8}]
