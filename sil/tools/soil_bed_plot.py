#!/usr/bin/env python3
"""soil_bed_plot.py — the single-wheel test bed's figure (issue 16): DP/W and
T/(W r) against slip, the steady points of `kind: soil_bed` runs (the ADE's
drive axis turning the wheel; soil_bed.json in each run folder) over the
quasi-static curve of `ade-sil soil wheel` for the same soil, wheel and load,
one panel per run.

    sil/tools/soil_bed_plot.py ADE_SIL OUT.png RUN_DIR...
"""
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def quasi_static(ade_sil, bed, slips):
    curve = []
    for s in slips:
        out = subprocess.run([ade_sil, "soil", "wheel", "--radius-m", repr(bed["wheel_radius_m"]),
                              "--width-m", repr(bed["wheel_width_m"]), "--load-n", repr(bed["load_n"]),
                              "--slip", "%.3f" % s, "--soil", bed["soil"]],
                             capture_output=True, text=True, check=True).stdout
        r = json.loads(out)
        curve.append((s, r["drawbar_pull_n"], r["torque_nm"]))
    return curve


def panel(ax, ade_sil, bed):
    w, r = bed["load_n"], bed["wheel_radius_m"]
    qs = quasi_static(ade_sil, bed, [0.02 + 0.02 * i for i in range(32)])
    pts = bed["points"]
    ax.plot([c[0] for c in qs], [c[1] / w for c in qs], "-", color="C0", label="DP/W quasi-static")
    ax.plot([c[0] for c in qs], [c[2] / (w * r) for c in qs], "-", color="C1", label="T/(W r) quasi-static")
    ax.plot([p["slip"] for p in pts], [p["drawbar_pull_n"] / w for p in pts], "o", color="C0",
            label="DP/W test bed (ADE drive axis, 1 ms)")
    ax.plot([p["slip"] for p in pts], [p["torque_nm"] / (w * r) for p in pts], "s", color="C1",
            label="T/(W r) test bed")
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.set_title("%s: r %.4g m, b %.3g m, W %.0f N, %.2g rad/s" % (bed["soil"], r, bed["wheel_width_m"], w,
                                                                bed["wheel_rate_radps"]), fontsize=9)
    ax.set_xlabel("slip")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)


def main(argv):
    if len(argv) < 4:
        sys.stderr.write(__doc__)
        return 2
    beds = []
    for d in argv[3:]:
        try:
            with open(os.path.join(d, "soil_bed.json")) as fp:
                beds.append(json.load(fp))
        except (OSError, ValueError) as e:
            sys.stderr.write("soil_bed_plot: %s: %s\n" % (d, e))
            return 1
    fig, axes = plt.subplots(1, len(beds), figsize=(6 * len(beds), 4.5), squeeze=False)
    for ax, bed in zip(axes[0], beds):
        panel(ax, argv[1], bed)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    print("soil_bed_plot: wrote %s" % argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
