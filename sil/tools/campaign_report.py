#!/usr/bin/env python3
"""campaign_report.py DIR — writes DIR/campaign.html from DIR/campaign.json.

The campaign's C side (sil/campaign/campaign_report.c) writes campaign.csv
and campaign.json and runs this, so that the campaign page is made by the
same tooling, style and folding as a run's report.html (report.py). The page:
the headline (episodes, unsafe, wall time), the plots first (detection
latency and stop travel per class, PNGs next to the page, relative links),
the safety rule, the per-class table, then the per class x manoeuvre table,
the corruption table and every episode, each folded when long. No
JavaScript and no network; every text from the file is HTML-escaped.

Exit 0 when the page is written; 1 when campaign.json is missing or malformed.
"""

from __future__ import annotations

import argparse
import html
import json
import math
import sys
from pathlib import Path
from typing import Any, Mapping

sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parent))
from report import STYLE, _table, folded  # noqa: E402

PAGE = "campaign.html"
PLOTS = (("campaign_latency.png", "Fault-detection latency per class (median and largest)"),
         ("campaign_stops.png", "Largest wheel stop excess and body travel in a stop per class"))


def _num(v: Any, fmt: str = "{:.3f}", scale: float = 1.0) -> str:
    """A number as the C page wrote it; '-' for none (null or NaN)."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return html.escape(str(v))
    if isinstance(v, int) and scale == 1.0:  # counts stay counts
        return str(v)
    return fmt.format(v * scale)


def agg_row(name: str, man: str, a: Mapping[str, Any]) -> tuple:
    return (((html.escape(name), ""), (html.escape(man), ""), (_num(a["episodes"]), "num"),
                    (_num(a["unsafe"]), "num"), (_num(a["detected"]), "num"),
                    (_num(a.get("latency_median_ms"), "{:.0f}"), "num"),
                    (_num(a.get("latency_max_ms"), "{:.0f}"), "num"),
                    (html.escape(str(a.get("reactions", ""))), ""),
                    (_num(a.get("wheel_excess_max_m"), "{:.2f}", 100), "num"),
                    (_num(a.get("body_travel_max_m"), "{:.2f}", 100), "num"),
                    (_num(a.get("rest_after_fault_max_s")), "num"),
                    (_num(a.get("drive_current_after_stop_max_a")), "num"),
                    (_num(a.get("frames_faulted")), "num")),
            "fail" if a["unsafe"] else "")


AGG_HEAD = ("class", "manoeuvre", "episodes", "unsafe", "detected", "latency median ms", "latency max ms",
            "reactions", "wheel stop excess max cm", "body travel in stop max cm", "fault to rest max s",
            "drive A after stop max", "frames faulted")


def class_tables(d: Mapping[str, Any]) -> str:
    classes = d.get("classes", [])
    per_class = [agg_row(c["class"], "(all)", c) for c in classes]
    per_man = [agg_row(c["class"], m["manoeuvre"], m) for c in classes for m in c.get("per_manoeuvre", [])]
    return "\n".join([
        # The per-class table is the campaign's answer: always open; the detail below folds.
        "<h2>Per class</h2>", _table(AGG_HEAD, per_class),
        "<h2>Per class &times; manoeuvre</h2>",
        folded(_table(AGG_HEAD, per_man), len(per_man), "class × manoeuvre rows"),
    ])


def corruption_table(d: Mapping[str, Any]) -> str:
    rows = []
    for c in d.get("classes", []):
        n = c.get("frames_corrupted", 0)
        if not n:
            continue
        crc = c.get("rejected_crc", 0)
        rows.append(((((html.escape(c["class"]), ""), (_num(n), "num"), (_num(crc), "num"),
                       (f"{100.0 * crc / n:.3f}", "num"), (_num(n - crc), "num"),
                       (_num(c.get("rejected", 0) - crc), "num"))), ""))
    text = ("<p>Corrupted: axis-command frames the injector corrupted (each reaches one ADE). CRC-rejected: "
            "the ADEs' crc_errors counted from the fault start. Passed the CRC: the difference; such a frame "
            "is then rejected by the alive-counter check or accepted, and an accepted one that changed an "
            "axis command makes its episode unsafe by (d). Other rejections: repeats, length, mode, range "
            "and unknown-ID rejections from the fault start.</p>")
    head = ("class", "corrupted", "CRC-rejected", "CRC rejection %", "passed the CRC", "other rejections")
    body = folded(_table(head, rows), len(rows), "classes") if rows else "<p>No class corrupts frames.</p>"
    return "<h2>Corruption: frames corrupted vs rejected by the ADEs</h2>\n" + text + "\n" + body


def episode_row(e: Mapping[str, Any]) -> tuple:
    det = e.get("detected")
    lat = (e["detect_t_s"] - e["fault_start_s"]) * 1e3 if det else None
    return (((html.escape(e["class"]), ""), (html.escape(e["manoeuvre"]), ""), (_num(e["seed"]), "num"),
                    (f'{_num(e["fault_start_s"])}-{_num(e["fault_end_s"])}', "num"),
                    (_num(e.get("detect_t_s")) if det else "-", "num"), (_num(lat, "{:.0f}"), "num"),
                    (html.escape(str(e.get("detected_by", ""))) if det else "-", ""),
                    (html.escape(str(e.get("reaction", ""))), ""),
                    (f'{_num(e.get("wheel_travel_m"), "{:.2f}", 100)} / '
                     f'{_num(e.get("wheel_allowed_m"), "{:.2f}", 100)}', "num"),
                    (f'{_num(e.get("body_travel_m"), "{:.2f}", 100)} / '
                     f'{_num(e.get("body_allowed_m"), "{:.2f}", 100)}', "num"),
                    (_num(e.get("drive_current_after_stop_a")), "num"),
                    ("safe" if e["safe"] else "UNSAFE", "verdict-pass" if e["safe"] else "verdict-fail"),
                    (html.escape(str(e.get("reason", ""))), "")),
            "" if e["safe"] else "fail")


def episode_table(d: Mapping[str, Any]) -> str:
    eps = d.get("episodes", [])
    head = ("class", "manoeuvre", "seed", "fault s", "detected at s", "latency ms", "detected by", "reaction",
            "stop wheel travel / allowed cm", "body travel / allowed cm", "drive A after stop", "safe", "reason")
    unsafe = [episode_row(e) for e in eps if not e["safe"]]
    parts = ["<h2>Episodes</h2>"]
    if unsafe:  # the unsafe ones are what the reader came for: never folded
        parts += ["<h3>Unsafe episodes</h3>", _table(head, unsafe)]
    rows = [episode_row(e) for e in eps]
    parts.append(folded(_table(head, rows), len(rows), "episodes"))
    return "\n".join(parts)


def sweep_section(d: Mapping[str, Any], out_dir: Path) -> str:
    """A sweep campaign's family of step responses (sweep.png, drawn by
    sweep_plot.py before this page) and its metrics per episode; '' otherwise."""
    eps = [e for e in d.get("episodes", []) if isinstance(e.get("sweep"), dict)]
    if not eps:
        return ""
    axis = html.escape(str(eps[0]["sweep"].get("axis", "")))
    names = list(eps[0]["sweep"].get("values", {}))
    head = ("class", *names, "rise 10-90 % s", "overshoot %", "settling 2 % s", "steady error %",
            "peak current A", "current ripple A")
    rows = []
    for e in eps:
        sw = e["sweep"]
        vals = tuple((_num(sw["values"].get(k), "{:g}"), "num") for k in names)
        rows.append((((html.escape(e["class"]), ""), *vals, (_num(sw.get("rise_s")), "num"),
                      (_num(sw.get("overshoot_pct"), "{:.1f}"), "num"), (_num(sw.get("settling_s")), "num"),
                      (_num(sw.get("sse_pct"), "{:.2f}"), "num"), (_num(sw.get("peak_current_a")), "num"),
                      (_num(sw.get("ripple_a"), "{:.4f}"), "num")), ""))
    parts = [f"<h2>Sweep: step response of {axis}</h2>"]
    if (out_dir / "sweep.png").is_file():
        parts.append(f'<figure><img src="sweep.png" alt="family of step responses of {axis}">'
                     "<figcaption>one line per swept value (sweep_traces.csv)</figcaption></figure>")
    parts.append(folded(_table(head, rows), len(rows), "sweep episodes"))
    return "\n".join(parts)


def make_plots(d: Mapping[str, Any], out_dir: Path) -> None:
    """The two PNGs of PLOTS into out_dir (matplotlib, Agg)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    classes = d.get("classes", [])
    names = [c["class"] for c in classes]
    y = list(range(len(names)))
    h = max(2.5, 0.28 * len(names) + 1.2)

    def val(c, k, scale=1.0):
        v = c.get(k)
        return float("nan") if v is None else v * scale

    for fname, keys, xlabel in (
            ("campaign_latency.png", (("latency_median_ms", "median"), ("latency_max_ms", "largest")),
             "detection latency [ms]"),
            ("campaign_stops.png", (("wheel_excess_max_m", "wheel stop excess"),
                                    ("body_travel_max_m", "body travel in a stop")), "largest [cm]")):
        fig, ax = plt.subplots(figsize=(9, h))
        scale = 100.0 if "cm" in xlabel else 1.0
        for k, (key, label) in enumerate(keys):
            ax.barh([v + 0.4 * k - 0.2 for v in y], [val(c, key, scale) for c in classes], height=0.38,
                    label=label)
        for i, c in enumerate(classes):
            if c.get("unsafe"):
                ax.annotate(f"{c['unsafe']} unsafe", (0, i), color="#7a1010", fontsize=8, va="center")
        ax.set_yticks(y, names, fontsize=8)
        ax.invert_yaxis()
        ax.set_xlabel(xlabel)
        ax.legend(fontsize=8)
        ax.grid(axis="x", alpha=0.3)
        ax.set_title(d.get("campaign", "campaign"), fontsize=10)
        fig.tight_layout()
        fig.savefig(out_dir / fname, dpi=90, metadata={"Software": None})
        plt.close(fig)


def render(d: Mapping[str, Any], out_dir: Path = Path(".")) -> str:
    name = html.escape(str(d.get("campaign", "campaign")))
    n, unsafe = d.get("episodes_total", 0), d.get("unsafe_total", 0)
    n_cls = len(d.get("classes", []))
    n_man = len(d["classes"][0].get("per_manoeuvre", [])) if n_cls else 0
    verdict = ('<div class="banner fail">UNSAFE OUTCOMES' if unsafe else
               '<div class="banner pass">All episodes safe')
    figs = "\n".join(f'<figure><img src="{f}" alt="{html.escape(c)}"><figcaption>{html.escape(c)}'
                     "</figcaption></figure>" for f, c in PLOTS)
    body = [
        "<!DOCTYPE html>", '<html lang="en">', '<head><meta charset="utf-8">',
        f"<title>{name} — ade-sil campaign report</title>", f"<style>{STYLE}</style></head>", "<body>",
        f"<h1>{name}</h1>",
        f"{verdict} — {unsafe} of {n} episodes unsafe</div>",
        f"<p>{n} episodes ({n_cls} classes &times; {n_man} manoeuvres &times; {d.get('seeds')} seeds), "
        f"<b>{unsafe} unsafe</b>, {d.get('wall_s', 0):.1f} s wall time on {d.get('jobs')} workers. "
        f'Campaign file {html.escape(str(d.get("file", "")))}. Files: <a href="campaign.csv">campaign.csv</a>'
        ' · <a href="campaign.json">campaign.json</a></p>',
        sweep_section(d, out_dir), "<h2>Plots</h2>", figs,
        "<h2>Rule</h2>", f'<p class="rule">{html.escape(str(d.get("rule", "")))}</p>',
        class_tables(d), corruption_table(d), episode_table(d),
        "</body></html>",
    ]
    return "\n".join(body) + "\n"


def write_page(out_dir: Path) -> Path:
    """Writes out_dir/campaign.html and its plots; raises ValueError for a missing or bad campaign.json."""
    try:
        d = json.loads((out_dir / "campaign.json").read_text(encoding="utf-8"))
        if not isinstance(d, dict) or "classes" not in d or "episodes" not in d:
            raise ValueError("campaign.json: no classes or episodes")
    except (OSError, json.JSONDecodeError) as e:
        raise ValueError(f"campaign.json: {e}") from e
    make_plots(d, out_dir)
    page = out_dir / PAGE
    page.write_text(render(d, out_dir), encoding="utf-8")
    return page


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="HTML page of a campaign folder (from its campaign.json).")
    ap.add_argument("dir", type=Path, help="campaign output folder with campaign.json")
    args = ap.parse_args(argv)
    try:
        print(write_page(args.dir))
    except ValueError as e:
        print(f"campaign_report: error: {args.dir}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
