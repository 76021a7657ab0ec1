#!/bin/sh
# vm_tests.sh TESTS RESULTS — runs inside the vcan microVM (busybox sh), with
# vcan0 (flight) and vcan1 (I/O, CAN FD) up. TESTS: ci, full or a comma list of
#   errors   clear errors: missing interface, interface down
#   smoke    ade-fw --realtime L and R against obc-emu --can for 4 s, candump -l
#   short    a 10 s straight in-process and over vcan (as m4, m2 below)
#   m4, m2   the validation run in-process and over vcan (ade-fw --lockstep
#            processes), with candump -l of vcan0 during the vcan run
#   ratio    the speed of the lockstep over vcan against in-process, for make
#            bench: 5 pairs of the 10 s straight, the two runs of each pair in
#            turn (the VM's speed drifts, so one pair is not a measurement)
#   inject   the 10 s straight over vcan while cansend injects bad frames on vcan0
#            into both ADEs' command blocks, during the motion (sim time read
#            from SIL_TICK on vcan1)
#   inject-m4  the same during the M4 validation run (separate from the m4
#            byte-identity run: injected frames change the ADE error telemetry)
#   rt       ade-sil --bus vcan $MT --realtime on a short run
#   hil      plant-only real time, four processes: ade-fw --realtime L and R,
#            ade-sil --realtime --external-ade --external-obc and obc-emu --can
#            --scenario run M4 for 20 s
#   ext      ade-sil --bus vcan $MT --external-ade, twice, against ade-fw processes
#            started beforehand
#   quick, probe  debugging only (in neither set): a short lockstep run; where a
#            5 s run spends its time in-process and as the plant only
# Everything lands in RESULTS/<test>/ ; the checks are made on the host
# (tests/vcan/check_results.py), which compares, decodes and counts.
# Every ade-sil run here asks for io.log (--io-log, issue 20): the checks compare both buses' logs.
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
  ci) T=errors,smoke,short,inject,rt,hil,ext ;;                # make test-vcan VCAN_TESTS=ci (a few minutes)
  full|all) T=errors,smoke,short,inject-m4,rt,hil,ext,m4,m2,ratio ;; # make test-vcan (the default)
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
  ade-sil run --io-log $sc --out $TMP/$name.sim --no-report --quiet >$d/sim.txt 2>&1; echo $? >$d/sim.rc
  t1=$(now)
  start_candump $d
  ade-sil run --io-log $sc --bus vcan $MT --out $TMP/$name.vcan --no-report --quiet >$d/vcan.txt 2>&1; echo $? >$d/vcan.rc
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
  ade-sil run --io-log $V/rt_short.yaml --out $TMP/quick.sim --no-report >$d/sim.txt 2>&1
  stamp "quick in-process: $(awk -v a=$t0 -v b=$(now) 'BEGIN{print b-a}') s"
  t0=$(now)
  timeout 120 ade-sil run --io-log $V/rt_short.yaml --bus vcan $MT --out $TMP/quick --no-report >$d/vcan.txt 2>&1; echo $? >$d/vcan.rc
  stamp "quick: $(awk -v a=$t0 -v b=$(now) 'BEGIN{print b-a}') s"
  cp $TMP/quick/summary.json $TMP/quick/ade_fw_L.log $TMP/quick/ade_fw_R.log $d/ 2>/dev/null; cp $TMP/quick/vcan.txt $d/vcan_stats.txt 2>/dev/null
  cat $d/vcan.txt $d/ade_fw_L.log
fi
if want probe; then # where the time goes in this VM (debugging, not in ci/full)
  d=$RES/probe; mkdir -p $d
  cat /sys/devices/system/clocksource/clocksource0/current_clocksource >$d/clocksource.txt 2>&1
  t0=$(now)
  ADE_SIL_PROFILE=1 ade-sil run --io-log $S/ivbb_m4_straight.yaml --duration-s 5 --out $TMP/probe.sim --no-report --quiet >$d/sim.txt 2>&1
  t1=$(now)
  ADE_SIL_PROFILE=1 ade-sil run --io-log $S/ivbb_m4_straight.yaml --duration-s 5 --bus vcan --realtime --external-ade --external-obc \
    --out $TMP/probe.hil --no-report --quiet >$d/hil.txt 2>&1
  t2=$(now)
  echo "in-process 5 s: $(awk -v a=$t0 -v b=$t1 'BEGIN{print b-a}') s; plant alone 5 s: $(awk -v a=$t1 -v b=$t2 'BEGIN{print b-a}') s" >$d/times.txt
  cat $d/clocksource.txt $d/times.txt $d/sim.txt $d/hil.txt
  rm -rf $TMP/probe.sim $TMP/probe.hil
fi
rtf_of() { sed -n 's/^ *"rtf": *\([0-9.eE+-]*\).*/\1/p' $1 | head -1; }
if want ratio; then
  d=$RES/ratio; mkdir -p $d; : >$d/pairs.txt
  for k in 1 2 3 4 5; do
    ade-sil run --io-log $V/inject_straight.yaml --out $TMP/ratio.sim --no-report --quiet >$d/sim_$k.txt 2>&1
    ade-sil run --io-log $V/inject_straight.yaml --bus vcan $MT --out $TMP/ratio.vcan --no-report --quiet >$d/vcan_$k.txt 2>&1
    echo "$k $(rtf_of $TMP/ratio.sim/summary.json) $(rtf_of $TMP/ratio.vcan/summary.json)" >>$d/pairs.txt
    rm -rf $TMP/ratio.sim $TMP/ratio.vcan
  done
  stamp "ratio done: $(tr '\n' ';' <$d/pairs.txt)"
fi
want short && run_pair short $V/inject_straight.yaml
want m4 && run_pair m4 $S/ivbb_m4_straight.yaml
want m2 && run_pair m2 $S/ivbb_m2_point_turn.yaml

# inject_run SCENARIO MOVE_FROM_TICK MOVE_TO_TICK PAUSE_S: the run over vcan while
# cansend injects, in batches while the rover moves (SIL_TICK's tick between the
# two bounds), alternately into ADE-L's and ADE-R's command block: a wrong CRC,
# a wrong length, an identifier of the block that names no axis, and a frame
# the OBC just sent, sent again (a stale counter with a valid CRC). Every frame
# injected is written to injected.txt: "<tick> <side> <kind> <frame>".
sil_tick() { # the tick of the next SIL_TICK on vcan1 (empty if none within 2 s)
  timeout 2 candump -n 1 -L vcan1,010:7FF 2>/dev/null |
    awk '{ split($3, a, "##"); d = substr(a[2], 2, 8);
           print substr(d, 7, 2) substr(d, 5, 2) substr(d, 3, 2) substr(d, 1, 2) }'
}
inject_batch() { # SIDE TICK
  if [ "$1" = L ]; then c=100; n=101; u=10A; else c=110; n=111; u=11A; fi
  cansend vcan0 $c#0011223344556677 && echo "$2 $1 crc $c#0011223344556677"
  cansend vcan0 $c#00112233 && echo "$2 $1 length $c#00112233"
  cansend vcan0 $u#0000000000000000 && echo "$2 $1 unknown $u#0000000000000000"
  f=$(timeout 2 candump -n 1 -L vcan0,$n:7FF | awk '{print $3}')
  [ -n "$f" ] && cansend vcan0 "$f" && echo "$2 $1 stale $f"
}
inject_run() {
  sc=$1; from=$2; to=$3; pause=$4
  d=$RES/inject; mkdir -p $d
  echo "$sc $from $to" >$d/scenario.txt
  rm -f $d/run.done
  (
    b=0
    while [ ! -f $d/run.done ] && [ $b -lt 40 ]; do
      h=$(sil_tick)
      [ -n "$h" ] || { sleep 0.2; continue; }
      k=$((0x$h))
      [ $k -ge $to ] && break
      if [ $k -ge $from ]; then
        if [ $((b % 2)) -eq 0 ]; then inject_batch L $k; else inject_batch R $k; fi >>$d/injected.txt
        b=$((b + 1))
        sleep $pause
      else
        sleep 0.2
      fi
    done
    echo "done after $b batches" >$d/injector.done
  ) >$d/injector.txt 2>&1 &
  INJ=$!
  t0=$(now)
  ade-sil run --io-log $sc --bus vcan $MT --out $TMP/inject --no-report >$d/vcan.txt 2>&1; echo $? >$d/vcan.rc
  t1=$(now)
  touch $d/run.done
  wait $INJ
  echo "vcan_wall_s $t0 $t1" >$d/times.txt
  cp $TMP/inject/summary.json $TMP/inject/ade_fw_L.log $TMP/inject/ade_fw_R.log $d/ 2>/dev/null; cp $TMP/inject/vcan.txt $d/vcan_stats.txt 2>/dev/null
  gzip -c $TMP/inject/flight.log >$d/flight.log.gz
  rm -rf $TMP/inject
  stamp "inject done ($(basename $sc), $(wc -l <$d/injected.txt) frames injected, $(awk -v a=$t0 -v b=$t1 'BEGIN{print b-a}') s)"
}
# Moving: straight from 1 s, stop at 9 s (short) or 101 s (M4); the injector keeps
# a second clear of each end.
want inject && inject_run $V/inject_straight.yaml 2000 8000 0.3
want inject-m4 && inject_run $S/ivbb_m4_straight.yaml 2000 100000 2

if want rt; then
  d=$RES/rt; mkdir -p $d
  ade-sil run --io-log $V/rt_short.yaml --out $TMP/rt.sim --no-report --quiet >$d/sim.txt 2>&1
  (cd $TMP/rt.sim && sha256sum flight.log io.log signals.csv) >$d/sim.sha256
  rm -rf $TMP/rt.sim
  t0=$(now)
  ade-sil run --io-log $V/rt_short.yaml --bus vcan $MT --realtime --out $TMP/rt --no-report >$d/vcan.txt 2>&1; echo $? >$d/vcan.rc
  t1=$(now)
  (cd $TMP/rt && sha256sum flight.log io.log signals.csv) >$d/vcan.sha256
  echo "5 s simulated at wall-clock pace in $(awk -v a=$t0 -v b=$t1 'BEGIN{print b-a}') s" >$d/times.txt
  cp $TMP/rt/summary.json $TMP/rt/ade_fw_L.log $TMP/rt/ade_fw_R.log $d/ 2>/dev/null; cp $TMP/rt/vcan.txt $d/vcan_stats.txt 2>/dev/null
  rm -rf $TMP/rt
  stamp "rt done"
fi
# One TCG vCPU cannot hold four processes at 1 kHz: every one falls behind and
# says by how much (the ADEs' overruns and worst step, the OBC's late steps, the
# harness's late ticks and lag); the harness's profile line (ADE_SIL_PROFILE)
# shows where its own time went.
if want hil; then # plant-only real time: four processes, each on its own clock
  d=$RES/hil; mkdir -p $d
  ade-fw --side L --flight vcan0 --io vcan1 --realtime --duration-s 300 >$d/ade_fw_L.out 2>$d/ade_fw_L.log &
  PL=$!
  ade-fw --side R --flight vcan0 --io vcan1 --realtime --duration-s 300 >$d/ade_fw_R.out 2>$d/ade_fw_R.log &
  PR=$!
  i=0
  while [ $i -lt 50 ] && ! { grep -q ready $d/ade_fw_L.out && grep -q ready $d/ade_fw_R.out; }; do
    sleep 0.1; i=$((i + 1))
  done
  t0=$(now)
  ADE_SIL_PROFILE=1 ade-sil run --io-log $S/ivbb_m4_straight.yaml --bus vcan --realtime --external-ade --external-obc --duration-s 20 \
    --out $TMP/hil --no-report >$d/sil.txt 2>$d/sil.err &
  PS=$!
  i=0
  while [ $i -lt 600 ] && ! grep -q "first tick" $d/sil.err; do sleep 0.1; i=$((i + 1)); done
  t1=$(now)
  # The OBC plays M4 on its own wall clock (the straight from 1 s, the stop at
  # 101 s, the end at 110 s) and is stopped, if still running, once the harness
  # has simulated its 20 s (later than 20 s where the plant cannot hold 1 kHz).
  # Starved ADEs send their telemetry late: with the scenario's 100 ms the OBC
  # would (rightly) brake for lost telemetry within a second; 5 s lets it drive.
  obc-emu --can vcan0 $S/ivbb_m4_straight.yaml --scenario --telemetry-timeout-ms 5000 \
    --events $d/obc_events.csv >$d/obc.txt 2>&1 &
  PO=$!
  wait $PS; echo $? >$d/sil.rc
  t2=$(now)
  kill -TERM $PO; wait $PO; echo $? >$d/obc.rc
  kill -TERM $PL $PR; wait $PL; echo $? >$d/ade_fw_L.rc; wait $PR; echo $? >$d/ade_fw_R.rc
  echo "setup_s $t0 $t1" >$d/times.txt
  echo "run_wall_s $t1 $t2" >>$d/times.txt
  cp $TMP/hil/summary.json $TMP/hil/signals.csv $d/ 2>/dev/null; cp $TMP/hil/vcan.txt $d/vcan_stats.txt 2>/dev/null
  gzip -c $TMP/hil/flight.log >$d/flight.log.gz
  gzip -c $TMP/hil/io.log >$d/io.log.gz
  rm -rf $TMP/hil
  stamp "hil done: 20 s of M4 in $(awk -v a=$t1 -v b=$t2 'BEGIN{print b-a}') s wall"
fi
if want ext; then # --external-ade: two runs against the same running ade-fw processes
  d=$RES/ext; mkdir -p $d
  ade-sil run --io-log $V/rt_short.yaml --out $TMP/ext.sim --no-report --quiet >$d/sim.txt 2>&1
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
    ade-sil run --io-log $V/rt_short.yaml --bus vcan $MT --external-ade --out $TMP/ext$run --no-report --quiet \
      >$d/vcan$run.txt 2>&1; echo $? >$d/vcan$run.rc
    (cd $TMP/ext$run && sha256sum flight.log io.log signals.csv) >$d/vcan$run.sha256
    rm -rf $TMP/ext$run
  done
  kill -TERM $PL $PR; wait $PL; wait $PR
  stamp "ext done"
fi
stamp "all done"
