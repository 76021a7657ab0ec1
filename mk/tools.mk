# mk/tools.mk — the Python tools of the SIL harness (sil/tools/) and their tests.
#
#   make test-tools   pytest on tests/tools (synthetic run folders, no C harness),
#                     counts recorded in $(RESULTS); part of `make test`
#
# The tools themselves, for a run folder DIR written by `ade-sil run`:
#   $(PY) sil/tools/plots.py DIR                six PNGs into DIR
#   $(PY) sil/tools/report.py DIR               DIR/report.html (makes missing PNGs)
#   $(PY) sil/tools/validation_table.py DIR...  suite table; exit 1 if an expectation failed
#   $(PY) sil/tools/decode_check.py DBC LOG     strict decode of a candump -l log

# No `deps` prerequisite: `make test` runs deps first, and a plain
# `make test-tools` should not rebuild the venv; run_pytest.sh says when it is missing.
.PHONY: test-tools
test-tools:
	@tests/tools/run_pytest.sh $(PY) tests/tools

TEST_TARGETS += test-tools
