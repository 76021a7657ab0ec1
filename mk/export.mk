# mk/export.mk — exports (issue 20): `ade-sil export RUN_DIR --mf4|--blf|--mcap`
# (sil/apps/export_main.c runs sil/tools/export.py) and the browser check of the
# report pages.
#
#   make test-export   tests/export/run_export_tests.sh: a 4 s run exported in the
#                      three formats, each read back by its own library (asammdf,
#                      python-can, mcap); report.html and a small campaign's
#                      campaign.html loaded in headless Chromium, screenshots in
#                      $(B)/export-tests/*.png. Part of `make test`.
.PHONY: test-export
test-export: $(ADE_SIL_BIN)
	@ADE_SIL_ROOT=$(CURDIR) tests/export/run_export_tests.sh $(ADE_SIL_BIN) $(B)/export-tests

TEST_TARGETS += test-export
