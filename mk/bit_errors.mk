# mk/bit_errors.mk — bit-error rejection of OBC->ADE axis commands
# (tests/bit_errors/, issue #7 "Corruption").
#
#   make bit-errors        the full measurement: every 1- and 2-bit data and ID
#                          error, every wrong DLC, 1 000 000 random patterns for
#                          each of 3..8 bits (BIT_ERRORS_TRIALS); table on stdout,
#                          build/bit_errors.json. Fails if a 1- or 2-bit error
#                          was accepted.
#   make test-bit-errors   (in make test) the CMocka test (exhaustive 1/2 bits
#                          must all be rejected, plus checks of the measurement
#                          itself) and the quick measurement (20 000 random
#                          patterns per n >= 3; table in build/bit_errors_quick.txt).
#
# Both link only the firmware libraries and the generated codec: the frames go
# through the real cmd_receive() and axis_command().

BIT_ERRORS_TRIALS ?= 1000000
BIT_ERRORS_QUICK  ?= 20000
BIT_ERRORS_BIN    := $(B)/bin/bit-errors
BIT_ERRORS_TEST   := $(B)/tests/bit_errors/test_bit_errors
BIT_ERRORS_OBJ    := $(B)/obj/tests/bit_errors/bit_errors.o

$(B)/obj/tests/bit_errors/%.o: CFLAGS_X = $(TEST_CFLAGS) -Itests/bit_errors

$(BIT_ERRORS_BIN): $(B)/obj/tests/bit_errors/bit_errors_main.o $(BIT_ERRORS_OBJ) $(FW_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(BIT_ERRORS_OBJ) $(FW_LIBS) $(LDFLAGS) -lm

$(BIT_ERRORS_TEST): $(B)/obj/tests/bit_errors/test_bit_errors.o $(BIT_ERRORS_OBJ) $(FW_LIBS)
	@mkdir -p $(@D)
	$(CC) $(EXTRA_CFLAGS) -o $@ $< $(BIT_ERRORS_OBJ) $(FW_LIBS) $(LDFLAGS) -lcmocka -lm

.PHONY: bit-errors bit-errors-build test-bit-errors
bit-errors-build: $(BIT_ERRORS_BIN) $(BIT_ERRORS_TEST)
all: bit-errors-build

bit-errors: $(BIT_ERRORS_BIN)
	@$(BIT_ERRORS_BIN) --trials $(BIT_ERRORS_TRIALS) --json build/bit_errors.json
	@echo "bit-errors: build/bit_errors.json"

test-bit-errors: bit-errors-build
	@rc=0; scripts/run_tests.sh bit-errors $(BIT_ERRORS_TEST) || rc=1; \
	  scripts/run_check.sh bit-errors-quick sh -c '"$$0" "$$@" >"$(B)/bit_errors_quick.txt"' \
	    $(BIT_ERRORS_BIN) --trials $(BIT_ERRORS_QUICK) --json $(B)/bit_errors_quick.json || rc=1; \
	  exit $$rc

TEST_TARGETS += test-bit-errors
