# SIL side (host code): buses, logs, OBC emulator, harness. Included by the Makefile.

# The signal tables are host data: compiled as host code, with sil/src for dbc_meta.h.
$(B)/obj/can_db/generated/%_meta.o: CFLAGS_X = $(HOST_CFLAGS)

SIL_LIB_SRC := sil/src/sil_frame.c sil/src/can_timing.c sil/src/bus_sim.c sil/src/canlog.c sil/src/csv_num.c \
               sil/src/can_port_bus_sim.c sil/src/dbc_meta.c sil/src/ade_filters.c \
               sil/src/ade_tm_watch.c \
               can_db/generated/flight_meta.c can_db/generated/sil_io_meta.c
LIB_SIL := $(B)/lib/libsil.a
$(LIB_SIL): $(call obj,$(SIL_LIB_SRC))

SIL_TEST_SRC  := $(filter-out tests/sil/test_obc_%.c tests/sil/test_harness%.c,$(sort $(wildcard tests/sil/test_*.c)))
SIL_TEST_BINS := $(patsubst tests/sil/%.c,$(B)/tests/sil/%,$(SIL_TEST_SRC))

$(B)/tests/sil/%: $(B)/obj/tests/sil/%.o $(LIB_SIL) $(FW_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(LIB_SIL) $(FW_LIBS) $(LDFLAGS) -lcmocka -lm

.PHONY: test-sil sil-build
sil-build: $(LIB_SIL) $(SIL_TEST_BINS)
all: sil-build

test-sil: sil-build
	@scripts/run_tests.sh sil $(SIL_TEST_BINS)

TEST_TARGETS += test-sil

# ---------------------------------------------------------------- harness
HARNESS_SRC := sil/src/harness.c sil/src/scenario.c sil/src/expect.c sil/src/signals.c sil/src/fault_inject.c \
               sil/src/json_out.c sil/src/summary_tm.c sil/src/out_dir.c firmware/port/sil/ade_port_sil.c \
               sil/src/campaign.c sil/src/campaign_observe.c sil/src/campaign_rule.c sil/src/campaign_run.c \
               sil/src/campaign_report.c sil/src/campaign_main.c
LIB_HARNESS := $(B)/lib/libharness.a
$(LIB_HARNESS): $(call obj,$(HARNESS_SRC))

HARNESS_LINK_LIBS = $(LIB_HARNESS) $(LIB_OBC) $(LIB_SIL) $(LIB_PLANT) $(LIB_ROVERCFG) $(FW_LIBS)
ADE_SIL_BIN := $(B)/bin/ade-sil

$(ADE_SIL_BIN): $(B)/obj/sil/src/ade_sil_main.o $(HARNESS_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(HARNESS_LINK_LIBS) $(LDFLAGS) $(PLANT_LDLIBS)

HARNESS_TEST_SRC  := $(sort $(wildcard tests/sil/test_harness*.c))
HARNESS_TEST_BINS := $(patsubst tests/sil/%.c,$(B)/tests/sil/%,$(HARNESS_TEST_SRC))
$(HARNESS_TEST_BINS): $(B)/tests/sil/%: $(B)/obj/tests/sil/%.o $(HARNESS_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(HARNESS_LINK_LIBS) $(LDFLAGS) -lcmocka $(PLANT_LDLIBS)

.PHONY: harness
harness: $(ADE_SIL_BIN)
all: harness

# ---------------------------------------------------------------- make run
# The main job: the IVBB validation suite (seed 8.3, REFERENCE.md §5), then the
# validation table (ours against the seed's rover, its simulation and the
# kinematic truth) and where the reports are.
VALIDATION_SCENARIOS := sil/scenarios/validation
VALIDATION_OUT := out/validation

.PHONY: run validation
run: deps
	@$(MAKE) --no-print-directory all
	@$(MAKE) --no-print-directory validation

validation: $(ADE_SIL_BIN)
	@rm -rf $(VALIDATION_OUT)
	@ADE_SIL_ROOT=$(CURDIR) $(ADE_SIL_BIN) suite $(VALIDATION_SCENARIOS) --out $(VALIDATION_OUT); rc=$$?; \
	  echo; $(PY) sil/tools/validation_table.py $(VALIDATION_OUT)/*/; t=$$?; \
	  [ $$rc -eq 0 ] && [ $$t -eq 0 ]

# tests/sil/test_harness*.c: CMocka suites of the harness library (fault injector).
.PHONY: test-harness
all: $(HARNESS_TEST_BINS)
test-harness: $(ADE_SIL_BIN) $(HARNESS_TEST_BINS)
	@scripts/run_tests.sh harness $(HARNESS_TEST_BINS)
	@ADE_SIL_ROOT=$(CURDIR) tests/sil/harness/run_harness_tests.sh $(ADE_SIL_BIN) $(B)/harness-tests

TEST_TARGETS += test-harness

# Every shipped scenario is a self-checking test: the IVBB validation runs
# (REFERENCE.md §5), the tuning and profile runs, and the ExoMars manoeuvres.
.PHONY: test-scenarios
test-scenarios: $(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) scripts/run_scenarios.sh $(ADE_SIL_BIN) $(B)/scenario-tests \
	  $(sort $(wildcard sil/scenarios/validation/*.yaml) $(wildcard sil/scenarios/*.yaml) \
	    $(wildcard sil/scenarios/faults/*.yaml))

TEST_TARGETS += test-scenarios
