#!/usr/bin/env python3
"""ivbb_tune.py --sweep FILE --ref POINT [options] — the second half of the IVBB
re-tuning criterion (README, "IVBB re-tuning"; sil/campaigns/README.md, "Sweeps"):
the safety constraint that a step response alone cannot show.

The points sweep_pick.py ranks from a sweep (step response: overshoot, steady-
state error, current ripple, settling) are only candidates. A candidate is
admissible only if, with its gains in the rover file's `firmware:` block,
  - every episode of each --campaign keeps the verdict it has with the gains
    of --ref (no episode that is safe with them becomes unsafe), and
  - the IVBB validation runs M1-M4 (--validation) meet all their expectations.
The candidates are tried in rank order and the first admissible one is chosen
(--all: every candidate is tried, for the record). --ref-dir takes the
reference verdicts from campaign runs already made with the rover file as it
is, when the gains in use are the reference point.

Each check runs `ade-sil` on a private data folder (ADE_SIL_ROOT=OUT/root-NAME):
the repository's own folders linked in, only sil/rovers copied, with the
rover file's `firmware:` block set to the point's gains (other entries kept).
Nothing in the repository is changed; the chosen block is printed, and goes
into sil/rovers/ROVER.yaml by hand, with its comment.

Outputs in --out: one folder per point checked (campaign outputs, validation
runs) and tune.md, the ranking, each candidate's verdict and campaign margins.
Exit 0 when a point was chosen, 1 when no candidate is admissible, 2 on a bad
argument or a run that could not be made.
"""

from __future__ import annotations

import argparse
import csv
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import yaml

sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))
from sweep_pick import load_points, rank  # noqa: E402

# The rule's limits (sil/campaign/campaign_rule.h; sil/campaigns/README.md, "The rule"):
# (column, allowance column or None, limit, clause) -> a margin is limit - (value - allowance).
MARGINS = (
    ("wheel_travel_m", "wheel_allowed_m", 0.02, "(a) wheel travel in a stop, m"),
    ("body_travel_m", "body_allowed_m", 0.02, "(b) body travel while stopping, m"),
    ("drive_current_after_stop_a", None, 0.05, "(c) current after a stop, A"),
    ("envelope_travel_m", None, 0.02, "(f) arc beyond the commanded rate, m"),
    ("steer_excess_rad", None, 0.035, "(f) steering outside its range, rad"),
)
# Folders of the repository a private data folder links to (hostlib/config/data_dir.c).
LINKED = ("sil/scenarios", "sil/campaigns", "sil/scripts", "sil/tools", "can_db", ".venv")


class ToolError(Exception):
    """A run that could not be made or a bad input (exit 2)."""


@dataclass
class Checked:
    """What one point's checks gave."""
    name: str
    validation_ok: bool = False
    validation_note: str = ""
    verdicts: dict[str, dict[tuple[str, str, str], dict[str, str]]] = field(default_factory=dict)


def slug(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name.replace("=", "")).strip("_")


def sweep_overrides(sweep_file: Path, point: str) -> dict[str, float]:
    """The rover-file `firmware:` entries ("drv.NAME" / "str.NAME") of a sweep point."""
    doc = yaml.safe_load(sweep_file.read_text())
    sweep = doc.get("sweep") or {}
    entries = sweep.get("grid") or sweep.get("list") or []
    by_label = {}
    for e in entries:
        if "firmware" not in e:
            raise ToolError(f"{sweep_file}: only firmware parameters can go into a rover file")
        by_label[str(e.get("label", e["firmware"]))] = f"{e.get('axes', 'drv')}.{e['firmware']}"
    out = {}
    for part in point.split():
        label, _, value = part.partition("=")
        if label not in by_label:
            raise ToolError(f"{sweep_file}: point '{point}': no swept parameter '{label}'")
        out[by_label[label]] = float(value)
    return out


def fmt_num(v: float) -> str:
    return repr(int(v)) if float(v).is_integer() else repr(float(v))


def set_firmware(text: str, overrides: dict[str, float]) -> str:
    """The rover file text with its `firmware:` block's entries set (others kept)."""
    lines = text.splitlines(keepends=True)
    at = next((i for i, ln in enumerate(lines) if re.match(r"firmware:", ln)), None)
    if at is None:
        raise ToolError("the rover file has no 'firmware:' block")
    end = at + 1
    while end < len(lines) and lines[end][:1] in (" ", "\t"):
        end += 1
    current = yaml.safe_load("".join(lines[at:end]))["firmware"] or {}
    merged = {**current, **overrides}
    block = "firmware: {}\n" if not merged else \
        "firmware:\n" + "".join(f"  {k}: {fmt_num(v)}\n" for k, v in merged.items())
    return "".join(lines[:at]) + block + "".join(lines[end:])


def make_root(repo: Path, root: Path, rover: str, overrides: dict[str, float]) -> None:
    """A private data folder: the repository's folders linked, sil/rovers copied and changed."""
    if root.exists():
        shutil.rmtree(root)
    (root / "sil").mkdir(parents=True)
    for sub in LINKED:
        if (repo / sub).exists():
            os.symlink(repo / sub, root / sub)
    shutil.copytree(repo / "sil/rovers", root / "sil/rovers")
    f = root / "sil/rovers" / f"{rover}.yaml"
    f.write_text(set_firmware(f.read_text(), overrides))


def run(cmd: list[str], root: Path, log: Path, ok: tuple[int, ...]) -> int:
    env = {**os.environ, "ADE_SIL_ROOT": str(root)}
    env.pop("ADE_SIL_DATADIR", None)
    try:
        with log.open("w") as fp:
            rc = subprocess.run(cmd, env=env, stdout=fp, stderr=subprocess.STDOUT, check=False).returncode
    except OSError as e:
        raise ToolError(f"{cmd[0]}: {e.strerror}") from e
    if rc not in ok:
        raise ToolError(f"{' '.join(cmd)}: exit {rc} (see {log})")
    return rc


def read_verdicts(csv_path: Path) -> dict[tuple[str, str, str], dict[str, str]]:
    with csv_path.open(newline="") as f:
        return {(r["class"], r["manoeuvre"], r["seed"]): r for r in csv.DictReader(f)}


def check_point(a: argparse.Namespace, name: str, overrides: dict[str, float]) -> Checked:
    """M1-M4 and every campaign with the point's gains in the rover file."""
    out = a.out / slug(name)
    out.mkdir(parents=True, exist_ok=True)
    root = a.out / f"root-{slug(name)}"
    make_root(a.repo, root, a.rover, overrides)
    c = Checked(name)
    vdir = out / "validation"
    rc = run([str(a.bin), "suite", str(a.validation), "--out", str(vdir), "--no-report"], root,
             out / "validation.log", (0, 1))
    c.validation_ok = rc == 0
    c.validation_note = "M1-M4 pass" if rc == 0 else f"M1-M4 FAIL (see {out / 'validation.log'})"
    for camp in a.campaign:
        cdir = out / camp.stem
        run([str(a.bin), "campaign", str(camp), "--jobs", str(a.jobs), "--out", str(cdir)], root,
            out / f"{camp.stem}.log", (0, 1))
        c.verdicts[camp.stem] = read_verdicts(cdir / "campaign.csv")
    shutil.rmtree(root)
    return c


def reference_of(ref_dir: Path, name: str, campaigns: list[Path]) -> Checked:
    """The reference verdicts from campaign runs already made with the gains in use
    (REF_DIR/<campaign name>/campaign.csv, e.g. `make campaign` outputs)."""
    c = Checked(name, True, f"reference outputs of {ref_dir}")
    for camp in campaigns:
        f = ref_dir / camp.stem / "campaign.csv"
        if not f.exists():
            raise ToolError(f"--ref-dir: no {f}")
        c.verdicts[camp.stem] = read_verdicts(f)
    return c


def margin_lines(rows: dict[tuple[str, str, str], dict[str, str]]) -> list[str]:
    """The tightest margin to each limit of the rule, with its episode."""
    lines = []
    for col, allow, limit, what in MARGINS:
        def used(r: dict[str, str]) -> float:
            v = float(r[col] or 0.0)
            return v - float(r[allow] or 0.0) if allow else v
        key, r = max(rows.items(), key=lambda kv: used(kv[1]))
        lines.append(f"{what}: worst {used(r):.4f} of {limit} ({'/'.join(key)})")
    return lines


def new_unsafe(base: Checked, cand: Checked) -> list[str]:
    """Episodes safe with the reference gains and unsafe with the candidate's."""
    found = []
    for camp, rows in cand.verdicts.items():
        for key, r in rows.items():
            b = base.verdicts[camp].get(key)
            if b is None:
                raise ToolError(f"{camp}: episode {'/'.join(key)} missing from the reference run")
            if b["safe"] == "1" and r["safe"] != "1":
                env = float(r["envelope_travel_m"] or 0.0)
                found.append(f"{camp} {'/'.join(key)}: unsafe {r['clauses']} ({r['reason']}); "
                             f"arc beyond the commanded rate {env:.4f} m (reference "
                             f"{float(b['envelope_travel_m'] or 0.0):.4f} m)")
    return found


def counts(c: Checked) -> str:
    parts = []
    for camp, rows in c.verdicts.items():
        unsafe = sum(1 for r in rows.values() if r["safe"] != "1")
        parts.append(f"{camp}: {len(rows) - unsafe} safe, {unsafe} unsafe of {len(rows)}")
    return "; ".join(parts)


def describe(c: Checked, report: list[str]) -> None:
    report.append(f"  {c.validation_note}; {counts(c)}")
    for camp, rows in c.verdicts.items():
        report.extend(f"    {camp} {m}" for m in margin_lines(rows))


def try_candidates(a: argparse.Namespace, ranked: list[str], report: list[str]) -> str | None:
    """Runs the checks in rank order; the first admissible point (all of them with --all)."""
    if ranked[0] == a.ref:
        report.append(f"candidate {a.ref}: the gains in use rank first (kept; nothing to check)")
        return a.ref
    ref_over = sweep_overrides(a.sweep, a.ref)
    report.append(f"reference {a.ref} ({ref_over}):")
    base = reference_of(a.ref_dir, a.ref, a.campaign) if a.ref_dir else check_point(a, a.ref, ref_over)
    describe(base, report)
    chosen = None
    for name in ranked:
        if name == a.ref:
            report.append(f"candidate {name}: the gains in use (kept)")
            chosen = chosen or name
            break
        cand = check_point(a, name, sweep_overrides(a.sweep, name))
        bad = new_unsafe(base, cand)
        ok = cand.validation_ok and not bad
        report.append(f"candidate {name}: {'ADMISSIBLE' if ok else 'rejected'}")
        describe(cand, report)
        report.extend(f"    newly unsafe: {b}" for b in bad)
        if ok and chosen is None:
            chosen = name
        if chosen is not None and not a.all:
            break
    return chosen


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sweep", type=Path, required=True, help="the sweep campaign file")
    ap.add_argument("--sweep-dir", type=Path, help="its outputs (default OUT/sweep; run if missing)")
    ap.add_argument("--ref", required=True, help="the sweep point of the gains in use")
    ap.add_argument("--min-gain", type=float, default=5.0, help="as sweep_pick.py (default 5 %%)")
    ap.add_argument("--campaign", type=Path, action="append", required=True,
                    help="a fault campaign whose verdicts must be kept (repeatable)")
    ap.add_argument("--validation", type=Path, default=Path("sil/scenarios/validation"))
    ap.add_argument("--rover", default="ivbb")
    ap.add_argument("--bin", type=Path, default=Path("build/bin/ade-sil"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", type=Path, default=Path("build/ivbb-tune"))
    ap.add_argument("--ref-dir", type=Path,
                    help="take the reference verdicts from REF_DIR/<campaign>/campaign.csv, runs made "
                         "with the rover file as it is (the gains in use), instead of running them")
    ap.add_argument("--all", action="store_true", help="check every candidate, not only up to the first")
    a = ap.parse_args(argv)
    a.repo = Path(os.environ.get("ADE_SIL_ROOT") or ".").resolve()
    for attr in ("sweep", "validation", "bin", "out"):
        setattr(a, attr, getattr(a, attr).resolve())
    a.campaign = [c.resolve() for c in a.campaign]
    a.sweep_dir = (a.sweep_dir or a.out / "sweep").resolve()
    a.ref_dir = a.ref_dir.resolve() if a.ref_dir else None
    return a


def main(argv: list[str] | None = None) -> int:
    a = parse_args(argv)
    try:
        if not (a.sweep_dir / "sweep.csv").exists():
            a.sweep_dir.mkdir(parents=True, exist_ok=True)
            run([str(a.bin), "campaign", str(a.sweep), "--jobs", str(a.jobs), "--out", str(a.sweep_dir)],
                a.repo, a.out / "sweep.log", (0,))
        points = load_points(a.sweep_dir)
        if a.ref not in points:
            raise ToolError(f"no point '{a.ref}' in {a.sweep_dir}/sweep.csv")
        ranked = [p.name for p in rank(points, a.ref, min_gain=a.min_gain)]
        report = [f"sweep {a.sweep.name}: ranked by sweep_pick.py --ref \"{a.ref}\" --min-gain {a.min_gain}:"]
        report.extend(f"  {i + 1}. {n}" for i, n in enumerate(ranked))
        chosen = try_candidates(a, ranked, report) if ranked else None
    except ToolError as e:
        print(f"ivbb_tune.py: {e}", file=sys.stderr)
        return 2
    if chosen == a.ref:
        report += [f"chosen: {chosen}", "rover file: no change (the gains in use)"]
    elif chosen is not None:
        block = set_firmware("firmware: {}\n", sweep_overrides(a.sweep, chosen))
        report += [f"chosen: {chosen}", "rover file block:", *("  " + ln for ln in block.splitlines())]
    else:
        report.append("chosen: none (no candidate keeps every verdict and M1-M4)")
    (a.out / "tune.md").write_text("\n".join(report) + "\n")
    print("\n".join(report))
    return 0 if chosen is not None else 1


if __name__ == "__main__":
    sys.exit(main())
