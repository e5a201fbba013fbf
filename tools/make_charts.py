#!/usr/bin/env python3
"""Writes the synthetic charts in missions/charts/ (deterministic; run from the repository root).

flat-50m.grid      flat 50 m seabed, 2 km square centred on the datum
coastal-2km.grid   a coastline to the east, shoals, a channel and a forbidden zone, for ~2 km missions
terrain-15m.grid   rolling 12-30 m terrain under a 0-15 m deep mission, like the thesis's Fig. 5.11
"""
import math
import random

PANDAN = "# datum_lat 1.3171 datum_lon 103.7482"


def write(path, source, cell, origin_x, origin_y, rows, cols, depth, zones=()):
    with open(path, "w") as out:
        out.write(f"# source {source}\n{PANDAN}\n# cell_m {cell} rows {rows} cols {cols}\n")
        out.write(f"# origin_x_m {origin_x} origin_y_m {origin_y}\n")
        for name, polygon in zones:
            out.write(f"# forbidden {name} " + " ".join(f"{x},{y}" for x, y in polygon) + "\n")
        for r in range(rows):
            x = origin_x + r * cell
            out.write(" ".join(f"{depth(x, origin_y + c * cell):.2f}" for c in range(cols)) + "\n")


def bump(x, y, cx, cy, radius, height):
    return height * math.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * radius ** 2))


def coastal(x, y):
    # Shelf deepening to the west, land beyond y = 1500 + wiggle, shoals rising to 2-4 m.
    coast = 1500 + 120 * math.sin(x / 260.0)
    depth = 35 - 30 * max(0.0, min(1.0, (y - (coast - 700)) / 700))
    if y > coast:
        depth = -3.0
    for cx, cy, radius, height in ((300, 400, 60, 30), (-200, 800, 80, 28), (700, 900, 50, 31), (100, -300, 40, 25)):
        depth -= bump(x, y, cx, cy, radius, height)
    return max(depth, -3.0)


def terrain(x, y):
    rng_phase = (0.7, 1.9, 2.6)
    depth = 22 + 5 * math.sin(x / 210.0 + rng_phase[0]) * math.cos(y / 330.0 + rng_phase[1])
    depth += 3 * math.sin((x + y) / 150.0 + rng_phase[2])
    depth -= bump(x, y, 250, 1100, 90, 9)
    return max(depth, 6.0)


def main():
    random.seed(1)
    write("missions/charts/flat-50m.grid", "synthetic flat seabed, 50 m (Starfish tools/make_charts.py)",
          20, -1000, -1000, 101, 101, lambda x, y: 50.0)
    write("missions/charts/coastal-2km.grid",
          "synthetic coastal chart: shelf, coastline east of y~1500, four shoals, marine reserve (Starfish tools/make_charts.py)",
          10, -600, -600, 241, 241, coastal,
          zones=[("marine_reserve", [(450, -200), (850, -200), (850, 250), (450, 250)])])
    write("missions/charts/terrain-15m.grid",
          "synthetic rolling terrain 6-30 m for 0-15 m deep missions, like thesis Fig. 5.11 (Starfish tools/make_charts.py)",
          5, -700, -300, 321, 461, terrain)


if __name__ == "__main__":
    main()
