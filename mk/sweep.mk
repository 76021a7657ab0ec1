# mk/sweep.mk — parameter sweeps for tuning (issue 18, the source §6.5;
# sil/campaign/campaign_sweep.h, sil/campaigns/README.md "Sweeps").
#
#   make sweeps   the shipped sweeps sil/campaigns/sweep_*.yaml, each into
#                 build/sweeps/NAME/ (campaign.{csv,json,html}, sweep.csv,
#                 sweep_traces.csv, sweep.png, sweep.md); about 5 s each on 2 cores
#
# Their tests are part of `make test-campaign` (mk/campaign.mk): the CMocka
# suites tests/sil/campaign/test_step_metrics.c and test_campaign_sweep.c, and
# the sweep checks of tests/sil/campaign/run_campaign_tests.sh.
SWEEP_FILES := $(sort $(wildcard sil/campaigns/sweep_*.yaml))

.PHONY: sweeps
sweeps: $(ADE_SIL_BIN)
	@for f in $(SWEEP_FILES); do \
	  n=$$(basename $$f .yaml); n=$${n#sweep_}; \
	  ADE_SIL_ROOT=$(CURDIR) $(ADE_SIL_BIN) campaign $$f --out $(B)/sweeps/$$n >/dev/null || exit $$?; \
	  echo "sweeps: $$f -> $(B)/sweeps/$$n/sweep.png, sweep.md"; \
	done
