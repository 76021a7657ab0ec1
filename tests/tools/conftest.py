"""pytest setup for the SIL tool tests: the tools and the synthetic-run helper
are plain modules in sil/tools/ and tests/tools/, not an installed package."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT / "sil" / "tools", Path(__file__).resolve().parent):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))


import shutil  # noqa: E402

import pytest  # noqa: E402


@pytest.fixture(scope="session")
def plotted_run_master(tmp_path_factory):
    """One synthetic run with its plots made, shared: plotting costs about a second."""
    import plots
    import synth

    run = synth.make_run(tmp_path_factory.mktemp("plotted") / "run")
    plots.make_plots(run)
    return run


@pytest.fixture
def plotted_run(plotted_run_master, tmp_path):
    """A private copy of the plotted run, free to modify."""
    return shutil.copytree(plotted_run_master, tmp_path / "run")
