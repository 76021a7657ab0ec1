# mk/vcan.mk — the SocketCAN transport, the ade-fw process (firmware/port/linux)
# and the microVM test of the multi-process SIL over vcan.
#
#   make ade-fw       build/bin/ade-fw (one ADE on two SocketCAN interfaces)
#   make test-vcan-full  the full set with its own results file (as make test-vcan's default)
#   make test-vcan    (in make test; VCAN_TESTS=ci for the quick subset) host checks of the SocketCAN code (clear errors without CAN),
#                     then the microVM test (tests/vcan/run_vcan_tests.sh): builds an
#                     initramfs with Debian's kernel, boots it under qemu (TCG),
#                     creates vcan0/vcan1, runs the scenarios, copies the results out
#                     and checks them. Skips (recorded, not passed) when the VM
#                     cannot be built here.
#
# Included after mk/sil.mk and mk/obc.mk (sorted), so LIB_SIL is defined: the
# SocketCAN port joins libsil.a (the archive rule takes every prerequisite),
# which obc-emu and ade-sil already link.

$(LIB_SIL): $(call obj,sil/src/bus_socketcan.c sil/src/harness_vcan.c sil/src/harness_rt.c)

# The Linux port is firmware (strict flags) that talks to the host transport.
$(B)/obj/firmware/port/linux/%.o: CFLAGS_X = $(FW_CFLAGS) -Isil/src

ADE_FW_BIN := $(B)/bin/ade-fw
ADE_FW_OBJ := $(call obj,firmware/port/linux/ade_fw_main.c firmware/port/sil/ade_port_sil.c)

$(ADE_FW_BIN): $(ADE_FW_OBJ) $(LIB_SIL) $(FW_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $(ADE_FW_OBJ) $(LIB_SIL) $(FW_LIBS) $(LDFLAGS) -lm

VCAN_TEST_SRC  := $(sort $(wildcard tests/vcan/test_*.c))
VCAN_TEST_BINS := $(patsubst tests/vcan/%.c,$(B)/tests/vcan/%,$(VCAN_TEST_SRC))
$(B)/obj/tests/vcan/%.o: CFLAGS_X = $(TEST_CFLAGS)
$(VCAN_TEST_BINS): $(B)/tests/vcan/%: $(B)/obj/tests/vcan/%.o $(LIB_SIL) $(FW_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(LIB_SIL) $(FW_LIBS) $(LDFLAGS) -lcmocka -lm

.PHONY: ade-fw test-vcan
ade-fw: $(ADE_FW_BIN)
all: ade-fw $(VCAN_TEST_BINS)

VCAN_OUT := $(B)/vcan

# The VM script writes one record per check itself (and a "skip" record when
# the VM cannot be built here), so it is not wrapped in run_check.sh.
# make test runs the full set (issue #6: M2 and M4 byte-identical over vcan, frames
# injected while M4 runs, the four-process real-time M4 for 20 s; tens of minutes
# under TCG, see sil/vm/README.md); VCAN_TESTS=ci gives the few-minute subset.
VCAN_TESTS ?= full
test-vcan: $(ADE_FW_BIN) $(ADE_SIL_BIN) $(OBC_BIN) $(VCAN_TEST_BINS)
	@scripts/run_tests.sh vcan-host $(VCAN_TEST_BINS)
	@PY=$(PY) VCAN_VM_TIMEOUT_S=3600 tests/vcan/run_vcan_tests.sh $(B) $(VCAN_OUT) $(VCAN_TESTS)

# Not in make test (about 15 minutes under TCG): adds the M4 and M2 validation
# runs, in-process and over vcan, byte-identical.
.PHONY: test-vcan-full
test-vcan-full: $(ADE_FW_BIN) $(ADE_SIL_BIN) $(OBC_BIN) $(VCAN_TEST_BINS)
	@mkdir -p build; rm -f $(RESULTS)
	@scripts/run_tests.sh vcan-host $(VCAN_TEST_BINS)
	@PY=$(PY) VCAN_VM_TIMEOUT_S=3600 tests/vcan/run_vcan_tests.sh $(B) $(B)/vcan-full full; rc=$$?; \
	  scripts/test_summary.sh $(RESULTS); s=$$?; [ $$rc -eq 0 ] && [ $$s -eq 0 ]

TEST_TARGETS += test-vcan
