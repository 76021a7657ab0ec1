#!/usr/bin/env python3
"""bench_terrain.py OUT.pgm — writes the height field of the ExoMars generic
Ackermann benchmark (sil/scenarios/exomars_generic_ackermann_heightfield.yaml).

Gentle, deterministic undulations (a sum of three sine waves, peak to peak
about 6 cm, wavelengths 1.7 to 3.1 m) on a 10 m x 10 m grid with 0.2 m cells:
enough relief that every wheel keeps changing its contact normal and the
bogies work, small enough that the generic Ackermann still holds its radius.
Plain-text PGM (P2), so the committed file is small and diffable; the scenario
scales a count by 0.5 mm.
"""
import math
import sys

COLS = ROWS = 51          # 0.2 m cells -> 10 m x 10 m
CELL_M = 0.2
SCALE_M = 0.0005          # one count = 0.5 mm (height_scale_m in the scenario)
ORIGIN = (-6.0, -8.5)     # terrain origin_x_m, origin_y_m in the scenario
MEAN = 100                # counts; the rover is placed on the surface anyway


def height_m(x, y):
    return (0.015 * math.sin(2 * math.pi * x / 2.3 + 0.4)
            + 0.010 * math.sin(2 * math.pi * y / 3.1 + 1.1)
            + 0.008 * math.sin(2 * math.pi * (x + y) / 1.7))


def main():
    out = sys.argv[1]
    rows = []
    for r in range(ROWS):
        y = ORIGIN[1] + r * CELL_M
        rows.append([MEAN + int(round(height_m(ORIGIN[0] + c * CELL_M, y) / SCALE_M)) for c in range(COLS)])
    with open(out, "w") as f:
        f.write("P2\n# ade-sil benchmark terrain, scripts/bench_terrain.py; 0.2 m cells, 0.5 mm per count\n")
        f.write("%d %d\n255\n" % (COLS, ROWS))
        for row in rows:
            f.write(" ".join(str(v) for v in row) + "\n")


if __name__ == "__main__":
    main()
