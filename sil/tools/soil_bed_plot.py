#!/usr/bin/env python3
"""soil_bed_plot.py — the single-wheel test bed's figure (issue 16): DP/W and
T/(W r) against slip, the dynamic bed's steady points (the "# bed" lines that
build/tests/plant/test_soil_bed prints) over the quasi-static curve of
`ade-sil soil wheel` (the same soils, wheel and load), one panel per soil.

    sil/tools/soil_bed_plot.py BED_BINARY ADE_SIL OUT.png
"""
import json
import re
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RADIUS_M, WIDTH_M, LOAD_N = 0.1425, 0.12, 185.0  # as in tests/plant/test_soil_bed.c
LINE = re.compile(r"# bed (\S+) s ([\d.]+): slip ([\d.]+) DP (-?[\d.]+) \(qs -?[\d.]+\) N, "
                  r"T (-?[\d.]+) \(qs -?[\d.]+\) N m")


def bed_points(binary):
    out = subprocess.run([binary], capture_output=True, text=True, check=False).stdout
    pts = {}
    for m in LINE.finditer(out):
        pts.setdefault(m.group(1), []).append((float(m.group(3)), float(m.group(4)), float(m.group(5))))
    return pts


def quasi_static(ade_sil, soil, slips):
    curve = []
    for s in slips:
        out = subprocess.run([ade_sil, "soil", "wheel", "--radius-m", str(RADIUS_M), "--width-m", str(WIDTH_M),
                              "--load-n", str(LOAD_N), "--slip", "%.3f" % s, "--soil", soil],
                             capture_output=True, text=True, check=True).stdout
        r = json.loads(out)
        curve.append((s, r["drawbar_pull_n"], r["torque_nm"]))
    return curve


def main(argv):
    if len(argv) != 4:
        sys.stderr.write(__doc__)
        return 2
    pts = bed_points(argv[1])
    if not pts:
        sys.stderr.write("soil_bed_plot: no '# bed' lines from %s\n" % argv[1])
        return 1
    slips = [0.02 + 0.02 * i for i in range(48)]
    fig, axes = plt.subplots(1, len(pts), figsize=(6 * len(pts), 4.5), squeeze=False)
    for ax, soil in zip(axes[0], sorted(pts)):
        qs = quasi_static(argv[2], soil, slips)
        ax.plot([c[0] for c in qs], [c[1] / LOAD_N for c in qs], "-", color="C0", label="DP/W quasi-static")
        ax.plot([c[0] for c in qs], [c[2] / (LOAD_N * RADIUS_M) for c in qs], "-", color="C1",
                label="T/(W r) quasi-static")
        ax.plot([p[0] for p in pts[soil]], [p[1] / LOAD_N for p in pts[soil]], "o", color="C0",
                label="DP/W test bed (ODE, 1 ms)")
        ax.plot([p[0] for p in pts[soil]], [p[2] / (LOAD_N * RADIUS_M) for p in pts[soil]], "s", color="C1",
                label="T/(W r) test bed")
        ax.axhline(0.0, color="0.7", lw=0.8)
        ax.set_title("%s: r %.4g m, b %.3g m, W %.0f N" % (soil, RADIUS_M, WIDTH_M, LOAD_N))
        ax.set_xlabel("slip")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[3], dpi=110)
    print("soil_bed_plot: wrote %s" % argv[3])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
