# Open findings: fault classes the rover does NOT yet survive by the safety
# rule (sil/campaigns/README.md). Run with `make campaign-findings` (exit 1 is
# the expected result until they are fixed); not part of make test.
#
# encoder_stuck_fl: with FL's drive encoder frozen, the controller sees the
# wheel at rest, raises the current to the limit and the wheel runs away
# (5.8 rad/s against 0.24 commanded) until the stall monitor (current at the
# limit without motion, stall_time_s 0.5 s) latches 0.57 s after the fault:
# 0.30 m of uncommanded arc. A 50 ms stall time bounds it to 1.2 cm but trips
# on a real stall (exomars_step_climb fails); telling a stuck encoder from a
# stalled wheel needs another signal (e.g. the sibling wheels' rates or the
# motor's back-EMF), not done yet.
name: open findings
description: faults still unsafe by the rule, kept to be fixed
seeds: 20
manoeuvres:
  - {name: straight, scenario: manoeuvres/straight.yaml, fault_window_s: [5, 7]}
  - {name: crab, scenario: manoeuvres/crab.yaml, fault_window_s: [5, 7]}
  - {name: point_turn, scenario: manoeuvres/point_turn.yaml, fault_window_s: [5, 7]}
classes:
  - name: encoder_stuck_fl
    description: FL drive encoder frozen for 3 s
    faults: [{kind: encoder_stuck, wheel: FL, duration_s: 3}]
