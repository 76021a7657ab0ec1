# mk/pil.mk — processor-in-the-loop (issue 15): the ADE image for the
# emulated MPS2 AN386 (Cortex-M4F) and its checks.
#
#   make pil        build/pil/ade_pil.elf: the archives of the cross build
#                   (scripts/cross.sh, rebuilt first) with the SIL port and
#                   the board port firmware/port/mps2 (scripts/pil.sh)
#   make test-pil   the PIL checks (tests/pil/run_pil_tests.sh): the image
#                   answers, the cost counter against a loop of known length,
#                   M4 and M2 under --ade pil byte-identical to in-process,
#                   a 2-episode campaign under --ade pil with the in-process
#                   campaign.csv, and every error path of the link
#                   (M4 and M2 for 10 s; about 3 minutes)
#   make test-pil-full  M4, M2 and every fault scenario at full length under
#                   --ade pil against in-process (tests/pil/run_pil_full.sh;
#                   about 25 minutes: not in make test)

PIL_IMG := $(B)/pil/ade_pil.elf

.PHONY: pil test-pil test-pil-full
pil:
	@mkdir -p $(B)
	@scripts/cross.sh $(B) >$(B)/pil-cross.txt 2>&1 || { cat $(B)/pil-cross.txt; exit 1; }
	@scripts/pil.sh $(B)

test-pil: pil $(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) scripts/run_check.sh pil tests/pil/run_pil_tests.sh $(ADE_SIL_BIN) $(PIL_IMG) $(B)/pil-tests

TEST_TARGETS += test-pil

test-pil-full: pil $(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) tests/pil/run_pil_full.sh $(ADE_SIL_BIN) $(PIL_IMG) $(B)/pil-full

# make bench's pil part (scripts/bench.py bench_pil) runs the image.
bench-build: pil

# make install (mk/install.mk) builds the image when it is missing.
$(PIL_IMG):
	@$(MAKE) --no-print-directory pil
