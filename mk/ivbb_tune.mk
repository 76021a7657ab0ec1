# mk/ivbb_tune.mk — the IVBB re-tuning (issue 18, build item 4; README,
# "IVBB re-tuning"): the sweeps' step-response ranking (sil/tools/sweep_pick.py)
# followed by the safety check of sil/tools/ivbb_tune.py, which runs the ranked
# gains, best first, through M1-M4 and the IVBB fault campaigns and takes the
# first that keeps every campaign verdict of the reference gains.
#
#   make ivbb-tune   drive, then steering, into build/ivbb-tune/{drv,str}/
#                    (tune.md each); every candidate costs M1-M4 and 1920
#                    campaign episodes, about 5 min on 2 idle cores
#
# Not part of `make test` (minutes per candidate); its pure parts are tested in
# tests/tools/test_sweep_pick.py and test_ivbb_tune.py (make test-tools). The
# reference points are the firmware defaults (docs/reference.md §3).
IVBB_TUNE_CAMPAIGNS := --campaign sil/campaigns/fault_tolerance.yaml --campaign sil/campaigns/crc_escape.yaml

.PHONY: ivbb-tune
ivbb-tune: $(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) $(PY) sil/tools/ivbb_tune.py --sweep sil/campaigns/sweep_ivbb_drv.yaml \
	  --ref "kp=3 ki=15 w_pos=5" $(IVBB_TUNE_CAMPAIGNS) --jobs 2 --bin $(ADE_SIL_BIN) --out $(B)/ivbb-tune/drv
	@ADE_SIL_ROOT=$(CURDIR) $(PY) sil/tools/ivbb_tune.py --sweep sil/campaigns/sweep_ivbb_str.yaml \
	  --ref "kp=1.5 ki=7.5" $(IVBB_TUNE_CAMPAIGNS) --jobs 2 --bin $(ADE_SIL_BIN) --out $(B)/ivbb-tune/str
