# mk/sil.mk — the SIL harness on top of every other layer: scenarios
# (sil/scenario/), the lockstep loop and its node transports (sil/harness/),
# the CLI (sil/apps/ade_sil_main.c), the shipped scenarios and `make run`.
#
#   make harness         build/bin/ade-sil
#   make test-harness    tests/sil/harness/test_*.c (CMocka) and the CLI checks of
#                        tests/sil/harness/run_harness_tests.sh and
#                        run_soil_cli_tests.sh (`ade-sil soil wheel`)
#   make test-scenarios  every shipped scenario, each must meet its expectations,
#                        and its logs must match tests/sil/output_sums.sha256

SCENARIO_SRC := $(sort $(wildcard sil/scenario/*.c))
HARNESS_SRC  := $(sort $(wildcard sil/harness/*.c) $(wildcard sil/harness/transport/*.c))
$(LIB_SCENARIO): $(call obj,$(SCENARIO_SRC))
$(LIB_HARNESS):  $(call obj,$(HARNESS_SRC))

# The ODE the plant links is named in summary.json (sil/harness/summary.c); a
# new .deps/ode build (its stamp) recompiles it, so the name follows the library.
$(B)/obj/sil/harness/summary.o: CFLAGS_X = $(HOST_CFLAGS) -DADE_SIL_ODE_BUILD='"$(ODE_BUILD)"'
$(B)/obj/sil/harness/summary.o: $(wildcard $(ODE_PREFIX)/.stamp)

ADE_SIL_BIN := $(B)/bin/ade-sil

# `ade-sil soil` (sil/apps/soil_main.c) is linked in beside the main program.
ADE_SIL_OBJ := $(B)/obj/sil/apps/ade_sil_main.o $(B)/obj/sil/apps/soil_main.o
# exports (issue 20): `ade-sil export` (sil/apps/export_main.c runs sil/tools/export.py).
ADE_SIL_OBJ += $(B)/obj/sil/apps/export_main.o
$(ADE_SIL_BIN): $(ADE_SIL_OBJ) $(SIL_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $(ADE_SIL_OBJ) $(SIL_LINK_LIBS) $(LDFLAGS) $(SIL_LDLIBS)

# tests/sil/scenario: the scenario layer (loader, expectations, signals, faults).
SCENARIO_TEST_SRC  := $(sort $(wildcard tests/sil/scenario/test_*.c))
SCENARIO_TEST_BINS := $(patsubst tests/%.c,$(B)/tests/%,$(SCENARIO_TEST_SRC))
$(SCENARIO_TEST_BINS): $(B)/tests/sil/scenario/%: $(B)/obj/tests/sil/scenario/%.o $(SIL_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(SIL_LINK_LIBS) $(LDFLAGS) -lcmocka $(SIL_LDLIBS)

.PHONY: test-scenario-lib
all: $(SCENARIO_TEST_BINS)
test-scenario-lib: $(SCENARIO_TEST_BINS)
	@ADE_SIL_ROOT=$(CURDIR) scripts/run_tests.sh scenario$(SUITE_SFX) $(SCENARIO_TEST_BINS)

TEST_TARGETS += test-scenario-lib

HARNESS_TEST_SRC  := $(sort $(wildcard tests/sil/harness/test_*.c))
HARNESS_TEST_BINS := $(patsubst tests/%.c,$(B)/tests/%,$(HARNESS_TEST_SRC))
$(HARNESS_TEST_BINS): $(B)/tests/sil/harness/%: $(B)/obj/tests/sil/harness/%.o $(SIL_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(SIL_LINK_LIBS) $(LDFLAGS) -lcmocka $(SIL_LDLIBS)

.PHONY: harness test-harness
harness: $(ADE_SIL_BIN) $(HARNESS_TEST_BINS)
all: harness

test-harness: $(ADE_SIL_BIN) $(HARNESS_TEST_BINS)
	@scripts/run_tests.sh harness $(HARNESS_TEST_BINS)
	@ADE_SIL_ROOT=$(CURDIR) tests/sil/harness/run_harness_tests.sh $(ADE_SIL_BIN) $(B)/harness-tests
	@ADE_SIL_ROOT=$(CURDIR) tests/sil/harness/run_soil_cli_tests.sh $(ADE_SIL_BIN) $(B)/soil-cli-tests

TEST_TARGETS += test-harness

# ---------------------------------------------------------------- make run
# The main job: the IVBB validation suite (docs/validation.md), then the
# validation table (ours against the source's rover, its simulation and the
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

# Every shipped scenario is a self-checking test: the IVBB validation runs
# (docs/validation.md), the tuning and profile runs, the ExoMars manoeuvres
# and the fault scenarios. Their flight.log, io.log and signals.csv must also
# be byte-identical to the sums recorded before the architecture change
# (tests/sil/output_sums.sha256): moving code must not move a bit.
SHIPPED_SCENARIOS := $(sort $(wildcard sil/scenarios/validation/*.yaml) $(wildcard sil/scenarios/*.yaml) \
                       $(wildcard sil/scenarios/faults/*.yaml))
.PHONY: test-scenarios
test-scenarios: $(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) scripts/run_scenarios.sh $(ADE_SIL_BIN) $(B)/scenario-tests $(SHIPPED_SCENARIOS)
	@scripts/run_check.sh output-sums scripts/check_output_sums.sh tests/sil/output_sums.sha256 \
	  $(B)/scenario-tests

TEST_TARGETS += test-scenarios
