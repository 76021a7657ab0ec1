# mk/slurm.mk — campaigns on a Slurm cluster (`ade-sil campaign FILE --slurm`, issue 18,
# sil/campaign/campaign_slurm.h).
#
#   make test-slurm   part of `make test`: tests/sil/campaign/run_slurm_tests.sh starts a
#                     single-node Slurm cluster of its own on 127.0.0.1 (munged, slurmctld,
#                     slurmd; generated key and slurm.conf in a temp folder, stopped at the end
#                     also on failure), runs tests/sil/campaign/small.yaml as a 4-task job array
#                     plus its merge job and compares campaign.csv with the local --jobs 2 run,
#                     then cancels one task mid-run, checks the merge's list of missing episodes
#                     and that --resume reruns only that shard. About 2 min wall on 2 cores (128 s at load 19);
#                     needs root (slurmd) and the slurm-wlm and munge packages.
SLURM_TEST_OUT := $(B)/slurm-tests

.PHONY: test-slurm
test-slurm: $(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) tests/sil/campaign/run_slurm_tests.sh $(ADE_SIL_BIN) $(SLURM_TEST_OUT)

TEST_TARGETS += test-slurm
