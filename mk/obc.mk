# mk/obc.mk — the OBC emulator (sil/src/obc_*.c, rover_loco.c), its CLI
# build/bin/obc-emu and its tests.
#
#   make obc        build/bin/obc-emu and build/lib/libobc.a
#   make test-obc   tests/sil/test_obc_*.c (CMocka) + tests/sil/obc/run_cli_tests.sh
#                   (the CLI: ik check values, bad scripts, sim + cantools decode)
#
# This file is included before mk/plant.mk and mk/sil.mk (sorted order), so
# their library variables are still empty while make reads the prerequisite
# lists below: those lists use $$(...) and secondary expansion.

.SECONDEXPANSION:

OBC_LIB_SRC := sil/src/rover_loco.c sil/src/obc_script.c sil/src/obc_emu.c sil/src/obc_sim.c
LIB_OBC     := $(B)/lib/libobc.a
OBC_BIN     := $(B)/bin/obc-emu
OBC_LDLIBS  := -lyaml -lm

$(LIB_OBC): $(call obj,$(OBC_LIB_SRC))

# Link order: ours, then the SIL and rover-file libraries, then the firmware.
OBC_LINK_LIBS = $(LIB_OBC) $(LIB_SIL) $(LIB_ROVERCFG) $(FW_LIBS)

$(OBC_BIN): $(B)/obj/sil/src/obc_emu_main.o $$(OBC_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(OBC_LINK_LIBS) $(LDFLAGS) $(OBC_LDLIBS)

# The run test closes the ADE axes around the unit tests' motor model.
OBC_TEST_SRC     := $(sort $(wildcard tests/sil/test_obc_*.c))
OBC_TEST_BINS    := $(patsubst tests/sil/%.c,$(B)/tests/sil/%,$(OBC_TEST_SRC))
OBC_TEST_HELPERS := tests/unit/motor_model.c

# Explicit rules: they take precedence over mk/sil.mk's pattern rule for tests/sil/.
$(OBC_TEST_BINS): $(B)/tests/sil/%: $(B)/obj/tests/sil/%.o $(call obj,$(OBC_TEST_HELPERS)) \
                  $$(OBC_LINK_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(call obj,$(OBC_TEST_HELPERS)) $(OBC_LINK_LIBS) $(LDFLAGS) \
	  -lcmocka $(OBC_LDLIBS)


.PHONY: obc test-obc
obc: $(OBC_BIN) $(LIB_OBC)
all: obc

# test_obc_run writes its candump log where the CLI tests decode it with cantools.
OBC_RUN_LOG := $(B)/obc-cli/test_obc_run_flight.log

test-obc: $(OBC_BIN) $(OBC_TEST_BINS)
	@mkdir -p $(B)/obc-cli; rm -f $(OBC_RUN_LOG)
	@ADE_SIL_ROOT=$(CURDIR) OBC_RUN_LOG=$(OBC_RUN_LOG) scripts/run_tests.sh obc $(OBC_TEST_BINS)
	@ADE_SIL_ROOT=$(CURDIR) PY=$(PY) scripts/run_check.sh obc-cli tests/sil/obc/run_cli_tests.sh \
	  $(OBC_BIN) $(B)/obc-cli $(OBC_RUN_LOG)

TEST_TARGETS += test-obc
