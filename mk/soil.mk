# mk/soil.mk — deformable soil in the plant (issue 16).
#
#   make test-soil   the self-checking soil scenarios (sil/scenarios/soil/*
#                    that have expectations): IVBB M4 on dry sand, the
#                    ExoMars traction loss on a 10 degree slope (the slip
#                    monitor stops it), the 2 and 3 degree climbs (it must
#                    not), and the single-wheel test beds
#                    (sil/scenarios/soil_bed/*.yaml, kind: soil_bed: the ADE
#                    drive axis turning the wheel; steady DP, T, sinkage within
#                    3 % of the quasi-static model, about 1 s); part of
#                    `make test`. The contact alone on the bed (joint motor,
#                    tests/plant/test_soil_bed.c) runs in make test-plant.
#   make soil-bed-plot  the test beds' DP/W and T/(W r) against slip over the
#                    quasi-static curve -> build/soil-bed.png (sil/tools/soil_bed_plot.py)
#   make soil-runs   every scenario of sil/scenarios/soil (also the slope sweep)
#                    and the README soil table's numbers (sil/tools/soil_results.py)
#                    into build/soil-runs; not a test.

SOIL_TEST_SCENARIOS := sil/scenarios/soil/ivbb_m4_dry_sand.yaml \
                       sil/scenarios/soil/exomars_traction_loss_dry_sand.yaml
# The single-wheel test beds with the ADE in the loop (issue 16, item 4).
SOIL_BED_SCENARIOS := $(sort $(wildcard sil/scenarios/soil_bed/*.yaml))
SOIL_TEST_SCENARIOS += $(SOIL_BED_SCENARIOS)

# traction: the slip monitor's false-alarm checks (slow climbs at slip 0.55
# and 0.66 that must not trip it; the traction-loss run above must).
SOIL_TEST_SCENARIOS += sil/scenarios/soil/exomars_climb_2deg_dry_sand.yaml \
                       sil/scenarios/soil/exomars_climb_3deg_dry_sand.yaml

.PHONY: test-soil soil-runs soil-bed-plot
test-soil: $(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) scripts/run_scenarios.sh $(ADE_SIL_BIN) $(B)/soil-tests $(SOIL_TEST_SCENARIOS)

soil-runs: $(ADE_SIL_BIN)
	@mkdir -p $(B)/soil-runs
	@for f in $(sort $(wildcard sil/scenarios/soil/*.yaml)); do \
	  n=$$(basename $$f .yaml); \
	  ADE_SIL_ROOT=$(CURDIR) $(ADE_SIL_BIN) run $$f --out $(B)/soil-runs/$$n --no-report --quiet \
	    > $(B)/soil-runs/$$n.txt 2>&1; \
	done
	@$(PY) sil/tools/soil_results.py $(B)/soil-runs/*/

soil-bed-plot: $(ADE_SIL_BIN)
	@mkdir -p $(B)/soil-bed
	@for f in $(SOIL_BED_SCENARIOS); do \
	  ADE_SIL_ROOT=$(CURDIR) $(ADE_SIL_BIN) run $$f --out $(B)/soil-bed/$$(basename $$f .yaml) --no-report \
	    --quiet >/dev/null || exit 1; \
	done
	@ADE_SIL_ROOT=$(CURDIR) $(PY) sil/tools/soil_bed_plot.py $(ADE_SIL_BIN) $(B)/soil-bed.png \
	  $(patsubst sil/scenarios/soil_bed/%.yaml,$(B)/soil-bed/%,$(SOIL_BED_SCENARIOS))

TEST_TARGETS += test-soil
