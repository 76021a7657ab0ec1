# mk/bench.mk — benchmarks (never tests: not in TEST_TARGETS).
#
#   make bench       every figure of bench/README.md: one table on stdout and
#                    bench/results.json (figure, value, unit, goal, met)
#   make bench-fw    only the firmware instruction counts (callgrind)
#   make bench-campaign  only the campaign throughput and the --jobs 2 speed-up (issue 18)
#
# Programs (host code, HOST_CFLAGS):
#   build/bench/ade-sil-rec  ade-sil with ade_step and loco_seq_step wrapped by
#                            bench/rec_wrap.c (records their inputs, ADE_BENCH_REC)
#   build/bench/fw_replay    plays a recording back into the firmware, for callgrind
#   build/bench/sil_loop     harness_run without logs or with other solver iterations

.SECONDEXPANSION:

$(B)/obj/bench/%.o: CFLAGS_X = $(HOST_CFLAGS) -Ibench

BENCH_REC_BIN    := $(B)/bench/ade-sil-rec
BENCH_REPLAY_BIN := $(B)/bench/fw_replay
BENCH_LOOP_BIN   := $(B)/bench/sil_loop

# export_main.o: `ade-sil export` (issue 20), linked in beside the main program as in mk/sil.mk.
$(BENCH_REC_BIN): $(B)/obj/sil/apps/ade_sil_main.o $(B)/obj/sil/apps/soil_main.o $(B)/obj/sil/apps/export_main.o \
                  $(B)/obj/bench/rec_wrap.o $$(SIL_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(B)/obj/sil/apps/soil_main.o $(B)/obj/sil/apps/export_main.o \
	  $(B)/obj/bench/rec_wrap.o $(SIL_LINK_LIBS) $(LDFLAGS) \
	  -Wl,--wrap=ade_step -Wl,--wrap=loco_seq_step $(SIL_LDLIBS)

$(BENCH_REPLAY_BIN): $(B)/obj/bench/fw_replay.o $(FW_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(FW_LIBS) $(LDFLAGS) -lm

$(BENCH_LOOP_BIN): $(B)/obj/bench/sil_loop.o $$(SIL_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(SIL_LINK_LIBS) $(LDFLAGS) $(SIL_LDLIBS)

.PHONY: bench bench-fw bench-build
bench-build: $(BENCH_REC_BIN) $(BENCH_REPLAY_BIN) $(BENCH_LOOP_BIN) $$(ADE_SIL_BIN) $$(PLANT_BENCH)

bench: deps
	@$(MAKE) --no-print-directory bench-build
	@ADE_SIL_ROOT=$(CURDIR) PY=$(PY) B=$(B) scripts/bench.sh

bench-fw: bench-build
	@ADE_SIL_ROOT=$(CURDIR) PY=$(PY) B=$(B) scripts/bench.sh --only fw

# Campaign throughput (issue 18): episodes per core-second, speed-up of --jobs 2 over --jobs 1.
.PHONY: bench-campaign
bench-campaign: $$(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) PY=$(PY) B=$(B) scripts/bench.sh --only campaign
