#!/usr/bin/env python3
"""Strong-scaling projection of the paper scene's shear (docs/cluster.md).

Ghost grains per grain for a brick grid and for balanced slabs over the ring (a uniform ring of
the paper cell sampled on a fine grid; the ghost shell is the pair cutoff 2 a_max plus the skin),
then efficiency and wall time for

  cost(P) = W f(P) + other1 + c_g g(P)     [core-us per atom-step]

with the measured inputs given on the command line: W (the work that shares out), other1 (Other
on one rank), c_g (cost per ghost-step, an upper bound) and f(P) (imbalance, bench/decomposition.sh).

  bench/scaling-projection.py --W 0.150 --other1 0.0017 --cg 0.155 \
      --grid-imbalance 4:1.004,16:1.21,64:1.56 --slab-imbalance 4:1.0,16:1.001,64:1.004 \
      --parameters studies/screening/results/ref-s4711/kc0/parameters.txt --grains 150865

The cell, the grain radii and the steps per 0.5 rad come from a run's parameters.txt (in.shear
writes it; any scale: the cell is scaled to the paper's), the grain count of the paper scene
from --grains (a fill's count).
"""
import argparse
import bisect
import math


class Cell:
    """The paper cell (scale 1) and the ghost shell's width, from a run's parameters.txt."""

    def __init__(self, path):
        p = {}
        with open(path) as f:
            for line in f:
                if "=" in line and not line.startswith("#"):
                    k, v = line.strip().split("=", 1)
                    p[k] = v
        try:
            scale = float(p["cell.scale"])
            self.ri = float(p["cell.inner_radius_m"]) / scale
            self.ro = float(p["cell.outer_radius_m"]) / scale
            self.amax = float(p["grains.max_radius_m"])
            amin = float(p["grains.min_radius_m"])
            self.steps = round(float(p["drive.steps"]) * 0.5 / float(p["drive.angle_rad"]))
        except (KeyError, ValueError) as e:
            raise SystemExit(f"scaling-projection: {path}: no usable {e}")
        self.delta = 2 * self.amax + 0.3 * amin  # the pair cutoff + the skin (in.shear: 0.3 a_min)


def ring_points(cell, scale=1.0, n=600):
    side = 2 * (scale * cell.ro + 2 * cell.amax)
    pts = []
    for i in range(n):
        x = (i + 0.5) / n * side - side / 2
        for j in range(n):
            y = (j + 0.5) / n * side - side / 2
            if scale * cell.ri < math.hypot(x, y) < scale * cell.ro:
                pts.append((x, y))
    return pts, side


def grid_ghosts(pts, side, p1, delta):
    cell = side / p1
    owned, ghosts = 0, 0
    for x, y in pts:
        a = min(int((x + side / 2) // cell), p1 - 1)
        b = min(int((y + side / 2) // cell), p1 - 1)
        owned += 1
        for da in (-1, 0, 1):
            for db in (-1, 0, 1):
                c, d = a + da, b + db
                if (da, db) == (0, 0) or not (0 <= c < p1 and 0 <= d < p1):
                    continue
                x0, y0 = -side / 2 + c * cell, -side / 2 + d * cell
                dx = max(x0 - x, x - (x0 + cell), 0)
                dy = max(y0 - y, y - (y0 + cell), 0)
                ghosts += math.hypot(dx, dy) < delta
    return ghosts / owned


def slab_ghosts(pts, side, p, delta):
    xs = sorted(x for x, _ in pts)
    cuts = [xs[k * len(xs) // p] for k in range(1, p)]
    edges = [-side] + cuts + [side]
    ghosts = 0
    for x in xs:
        s = bisect.bisect(cuts, x)
        ghosts += sum(1 for t in range(p) if t != s and
                      max(edges[t] - x, x - edges[t + 1], 0) < delta)
    return ghosts / len(xs)


def pairs(text):
    return {int(k): float(v) for k, v in (kv.split(":") for kv in text.split(","))}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--W", type=float, required=True)
    ap.add_argument("--other1", type=float, required=True)
    ap.add_argument("--cg", type=float, required=True)
    ap.add_argument("--grid-imbalance", type=pairs, required=True)
    ap.add_argument("--slab-imbalance", type=pairs, required=True)
    ap.add_argument("--parameters", required=True, help="a run's parameters.txt")
    ap.add_argument("--grains", type=int, required=True, help="grains of the paper scene")
    a = ap.parse_args()
    cell = Cell(a.parameters)
    work = a.grains * cell.steps  # atom-steps of 0.5 rad
    pts, side = ring_points(cell)
    serial = a.W + a.other1
    print("| decomposition | ranks | f | ghosts/grain | efficiency | wall time of 0.5 rad (min) |")
    print("|---|---|---|---|---|---|")
    for name, imbalance in (("grid", a.grid_imbalance), ("slabs", a.slab_imbalance)):
        for p, f in sorted(imbalance.items()):
            g = grid_ghosts(pts, side, round(math.sqrt(p)), cell.delta) if name == "grid" else \
                slab_ghosts(pts, side, p, cell.delta)
            hi = a.W * f + a.other1
            lo = hi + a.cg * g
            minutes = [c * 1e-6 * work / p / 60 for c in (hi, lo)]
            print(f"| {name} | {p} | {f:.2f} | {g:.2f} | {serial / lo:.2f} - {serial / hi:.2f} | "
                  f"{minutes[0]:.0f} - {minutes[1]:.0f} |")
    print(f"serial: {serial * 1e-6 * work / 60:.0f} min")
    half, half_side = ring_points(cell, 0.5)
    print(f"for c_g: the half cell on 2 ranks (2 slabs) has "
          f"{slab_ghosts(half, half_side, 2, cell.delta):.3f} "
          "ghosts per grain")


if __name__ == "__main__":
    main()
