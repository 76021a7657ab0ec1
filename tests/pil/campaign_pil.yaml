# The campaign of tests/pil/run_pil_tests.sh: 2 episodes (one fault class x
# two manoeuvres x one seed; the command loss ends in timeout stops, whose
# detection reads the axes' state) run in-process and under --ade pil; the two
# campaign.csv must be byte-identical (the episode observer reads the ADEs'
# state, which the boards send with each step: pil_proto.h PIL_HELLO_STATE).
name: pil
seeds: 1
manoeuvres:
  - {name: straight, scenario: ../../sil/campaigns/manoeuvres/straight.yaml, fault_window_s: [5, 7]}
  - {name: point_turn, scenario: ../../sil/campaigns/manoeuvres/point_turn.yaml, fault_window_s: [5, 7]}
classes:
  - name: cmd_loss_all
    faults: [{kind: drop, bus: flight, source: obc, duration_s: 3}]
