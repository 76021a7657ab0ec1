# SIL side (host code): buses, logs, OBC emulator, harness. Included by the Makefile.

# The signal tables are host data: compiled as host code, with sil/src for dbc_meta.h.
$(B)/obj/can_db/generated/%_meta.o: CFLAGS_X = $(HOST_CFLAGS)

SIL_LIB_SRC := sil/src/sil_frame.c sil/src/can_timing.c sil/src/bus_sim.c sil/src/canlog.c \
               sil/src/can_port_bus_sim.c sil/src/dbc_meta.c \
               can_db/generated/flight_meta.c can_db/generated/sil_io_meta.c
LIB_SIL := $(B)/lib/libsil.a
$(LIB_SIL): $(call obj,$(SIL_LIB_SRC))

SIL_TEST_SRC  := $(sort $(wildcard tests/sil/test_*.c))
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
