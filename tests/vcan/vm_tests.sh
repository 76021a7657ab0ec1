#!/bin/sh
# vm_tests.sh TESTS RESULTS — runs inside the vcan microVM (busybox sh), with
# vcan0 (flight) and vcan1 (I/O, CAN FD) up. TESTS: ci, full or a comma list of
#   errors   clear errors: missing interface, interface down
#   smoke    ade-fw --realtime L and R against obc-emu --can for 4 s, candump -l
#   short    a 10 s straight in-process and over vcan (as m4, m2 below)
#   m4, m2   the validation run in-process and over vcan (ade-fw --lockstep
#            processes), with candump -l of vcan0 during the vcan run
#   inject   a short run over vcan while cansend injects bad frames on vcan0
#   rt       ade-sil --bus vcan $MT --realtime on a short run
#   ext      ade-sil --bus vcan $MT --external-ade, twice, against ade-fw processes
#            started beforehand
# Everything lands in RESULTS/<test>/ ; the checks are made on the host
# (tests/vcan/check_results.py), which compares, decodes and counts.
T=${1:-all}; RES=${2:-/results}
A=${ADE_SIL_ROOT:-/ade}
S=$A/sil/scenarios/validation
V=$A/tests/vcan
TMP=${VCAN_TMP:-/tmp}
# A busy host can stall the VM for a while: wait long for a MOTOR frame (a
# dead ade-fw is still caught, later), so a stall never becomes a deadline miss.
MT="--motor-timeout-ms 10000"
IP=ip; [ -x /usr/local/bin/ip ] && IP=/usr/local/bin/ip   # iproute2, not busybox's applet
case $T in
  ci) T=errors,smoke,short,inject,rt,ext ;;              # make test-vcan (a few minutes)
  full|all) T=errors,smoke,short,inject,rt,ext,m4,m2 ;;  # make test-vcan-full
esac
want() { echo ",$T," | grep -q ",$1,"; }
now() { cut -d' ' -f1 /proc/uptime; }
stamp() { echo "vm: [$(now) s] $*"; }

start_candump() { # DIR: candump -l of vcan0 into DIR (its own file name)
  (cd "$1" && exec candump -l -r 8000000 vcan0) &
  CANDUMP=$!
  sleep 0.3
}
stop_candump() {
  kill -INT $CANDUMP 2>/dev/null; wait $CANDUMP 2>/dev/null
  f=$(ls "$1"/candump-*.log 2>/dev/null | head -1)
  [ -n "$f" ] && mv "$f" "$1/candump_vcan0.log"
}

if want errors; then
  d=$RES/errors; mkdir -p $d
  ade-fw --side L --flight vcan9 --io vcan1 --lockstep >$d/missing.txt 2>&1; echo $? >$d/missing.rc
  $IP link add dev vcan8 type vcan
  ade-fw --side L --flight vcan8 --io vcan1 --lockstep >$d/down.txt 2>&1; echo $? >$d/down.rc
  $IP link del vcan8
  obc-emu --can vcan9 $V/smoke_script.yaml >$d/obc_missing.txt 2>&1; echo $? >$d/obc_missing.rc
  stamp "errors done"
fi

if want smoke; then
  d=$RES/smoke; mkdir -p $d
  start_candump $d
  ade-fw --side L --flight vcan0 --io vcan1 --realtime >$d/ade_fw_L.out 2>$d/ade_fw_L.log &
  PL=$!
  ade-fw --side R --flight vcan0 --io vcan1 --realtime >$d/ade_fw_R.out 2>$d/ade_fw_R.log &
  PR=$!
  sleep 0.3
  obc-emu --can vcan0 $V/smoke_script.yaml --events $d/obc_events.csv >$d/obc.txt 2>&1; echo $? >$d/obc.rc
  # SIGTERM: the ADEs must stop cleanly and flush their counters.
  kill -TERM $PL $PR; wait $PL; echo $? >$d/ade_fw_L.rc; wait $PR; echo $? >$d/ade_fw_R.rc
  stop_candump $d
  stamp "smoke done"
fi

run_pair() { # NAME SCENARIO
  name=$1; sc=$2; d=$RES/$name; mkdir -p $d
  t0=$(now)
  ade-sil run $sc --out $TMP/$name.sim --no-report --quiet >$d/sim.txt 2>&1; echo $? >$d/sim.rc
  t1=$(now)
  start_candump $d
  ade-sil run $sc --bus vcan $MT --out $TMP/$name.vcan --no-report --quiet >$d/vcan.txt 2>&1; echo $? >$d/vcan.rc
  t2=$(now)
  stop_candump $d
  echo "sim_wall_s $t0 $t1" >$d/times.txt
  echo "vcan_wall_s $t1 $t2" >>$d/times.txt
  for m in sim vcan; do
    (cd $TMP/$name.$m && sha256sum flight.log io.log signals.csv) >$d/$m.sha256
    cp $TMP/$name.$m/summary.json $d/$m.summary.json
  done
  cp $TMP/$name.vcan/ade_fw_L.log $TMP/$name.vcan/ade_fw_R.log $d/ 2>/dev/null; cp $TMP/$name.vcan/vcan.txt $d/vcan_stats.txt 2>/dev/null
  gzip -c $TMP/$name.vcan/flight.log >$d/flight.log.gz
  gzip $d/candump_vcan0.log 2>/dev/null
  rm -rf $TMP/$name.sim $TMP/$name.vcan
  stamp "$name done: in-process $(awk -v a=$t0 -v b=$t1 'BEGIN{print b-a}') s, vcan $(awk -v a=$t1 -v b=$t2 'BEGIN{print b-a}') s"
}
if want quick; then # a short lockstep run over vcan, for debugging the image
  d=$RES/quick; mkdir -p $d
  t0=$(now)
  ade-sil run $V/rt_short.yaml --out $TMP/quick.sim --no-report >$d/sim.txt 2>&1
  stamp "quick in-process: $(awk -v a=$t0 -v b=$(now) 'BEGIN{print b-a}') s"
  t0=$(now)
  timeout 120 ade-sil run $V/rt_short.yaml --bus vcan $MT --out $TMP/quick --no-report >$d/vcan.txt 2>&1; echo $? >$d/vcan.rc
  stamp "quick: $(awk -v a=$t0 -v b=$(now) 'BEGIN{print b-a}') s"
  cp $TMP/quick/summary.json $TMP/quick/ade_fw_L.log $TMP/quick/ade_fw_R.log $d/ 2>/dev/null; cp $TMP/quick/vcan.txt $d/vcan_stats.txt 2>/dev/null
  cat $d/vcan.txt $d/ade_fw_L.log
fi
want short && run_pair short $V/inject_straight.yaml
want m4 && run_pair m4 $S/ivbb_m4_straight.yaml
want m2 && run_pair m2 $S/ivbb_m2_point_turn.yaml

if want inject; then
  d=$RES/inject; mkdir -p $d
  (
    sleep 2
    i=0
    while [ $i -lt 10 ]; do
      cansend vcan0 100#0011223344556677      # CMD_DRV_FL with a wrong CRC
      cansend vcan0 100#00112233              # CMD_DRV_FL, 4 bytes instead of 8
      cansend vcan0 10A#0000000000000000      # in ADE-L's command block, no such axis
      # Stale counter: a frame the OBC just sent, sent again (same counter, valid CRC).
      f=$(candump -n 1 -L vcan0,101:7FF | awk '{print $3}')
      [ -n "$f" ] && cansend vcan0 "$f" && echo "$f" >>$d/replayed.txt
      i=$((i + 1))
      sleep 0.3
    done
    echo done >$d/injector.done
  ) >$d/injector.txt 2>&1 &
  INJ=$!
  ade-sil run $V/inject_straight.yaml --bus vcan $MT --out $TMP/inject --no-report >$d/vcan.txt 2>&1; echo $? >$d/vcan.rc
  wait $INJ
  cp $TMP/inject/summary.json $TMP/inject/ade_fw_L.log $TMP/inject/ade_fw_R.log $d/ 2>/dev/null; cp $TMP/inject/vcan.txt $d/vcan_stats.txt 2>/dev/null
  rm -rf $TMP/inject
  stamp "inject done"
fi

if want rt; then
  d=$RES/rt; mkdir -p $d
  ade-sil run $V/rt_short.yaml --out $TMP/rt.sim --no-report --quiet >$d/sim.txt 2>&1
  (cd $TMP/rt.sim && sha256sum flight.log io.log signals.csv) >$d/sim.sha256
  rm -rf $TMP/rt.sim
  t0=$(now)
  ade-sil run $V/rt_short.yaml --bus vcan $MT --realtime --out $TMP/rt --no-report >$d/vcan.txt 2>&1; echo $? >$d/vcan.rc
  t1=$(now)
  (cd $TMP/rt && sha256sum flight.log io.log signals.csv) >$d/vcan.sha256
  echo "5 s simulated at wall-clock pace in $(awk -v a=$t0 -v b=$t1 'BEGIN{print b-a}') s" >$d/times.txt
  cp $TMP/rt/summary.json $TMP/rt/ade_fw_L.log $TMP/rt/ade_fw_R.log $d/ 2>/dev/null; cp $TMP/rt/vcan.txt $d/vcan_stats.txt 2>/dev/null
  rm -rf $TMP/rt
  stamp "rt done"
fi
if want ext; then # --external-ade: two runs against the same running ade-fw processes
  d=$RES/ext; mkdir -p $d
  ade-sil run $V/rt_short.yaml --out $TMP/ext.sim --no-report --quiet >$d/sim.txt 2>&1
  (cd $TMP/ext.sim && sha256sum flight.log io.log signals.csv) >$d/sim.sha256
  rm -rf $TMP/ext.sim
  ade-fw --side L --flight vcan0 --io vcan1 --lockstep >$d/ade_fw_L.out 2>$d/ade_fw_L.log &
  PL=$!
  ade-fw --side R --flight vcan0 --io vcan1 --lockstep >$d/ade_fw_R.out 2>$d/ade_fw_R.log &
  PR=$!
  i=0
  while [ $i -lt 50 ] && ! { grep -q ready $d/ade_fw_L.out && grep -q ready $d/ade_fw_R.out; }; do
    sleep 0.1; i=$((i + 1))
  done
  for run in 1 2; do
    ade-sil run $V/rt_short.yaml --bus vcan $MT --external-ade --out $TMP/ext$run --no-report --quiet \
      >$d/vcan$run.txt 2>&1; echo $? >$d/vcan$run.rc
    (cd $TMP/ext$run && sha256sum flight.log io.log signals.csv) >$d/vcan$run.sha256
    rm -rf $TMP/ext$run
  done
  kill -TERM $PL $PR; wait $PL; wait $PR
  stamp "ext done"
fi
stamp "all done"
