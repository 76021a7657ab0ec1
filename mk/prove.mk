# mk/prove.mk — issue 19: absence of runtime errors in the flight code, proven
# with Frama-C Eva (frama-c-base) for every bus input and sensor reading.
#
#   make prove            both analyses and the gate's self-test (in make test):
#     prove-core          tests/prove/prove_core.c: ade_init, then ade_step for
#                         ever on any frames, sensors and port counters
#     prove-loco          tests/prove/prove_loco.c: every locomotion entry point
#                         on any floats (NaN, infinities), the sequencer for ever
#     prove-selftest      tests/prove/selftest/broken_rx.c must FAIL the gate
#
# Each fails on an Eva alarm not listed in tests/prove/justified-alarms.txt,
# on the driver's loop not reached or on a library function not analysed
# (scripts/prove_check.py). Logs, CSVs and coverage go to $(B)/prove/.
# What is proven and under which assumptions: firmware/DEVIATIONS.md
# "Absence of runtime errors".

PROVE_OUT := $(B)/prove

.PHONY: prove prove-core prove-loco prove-selftest
prove: prove-core prove-loco prove-selftest

prove-core prove-loco:
	@scripts/run_check.sh $@ scripts/prove.sh $(patsubst prove-%,%,$@) $(PROVE_OUT)

# The gate on the broken copy must exit 1 (not 0, not a tool error) and name
# both planted defects.
prove-selftest:
	@mkdir -p $(PROVE_OUT); scripts/run_check.sh $@ bash -c 'scripts/prove.sh selftest $(PROVE_OUT) >$(PROVE_OUT)/selftest.out 2>&1; \
	  rc=$$?; cat $(PROVE_OUT)/selftest.out; \
	  [ $$rc -eq 1 ] && grep -q "unjustified: .*broken_rx_cost: division_by_zero" $(PROVE_OUT)/selftest.out \
	    && grep -q "unjustified: .*broken_rx_cost: index_bound" $(PROVE_OUT)/selftest.out \
	    && echo "prove self-test: the gate failed on the broken copy, as it must"'

TEST_TARGETS += prove
