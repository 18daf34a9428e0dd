#!/usr/bin/python3
"""Why the elliptical drop's area grows under a source that holds the number density at n0.

Monaghan's flow stretches the drop along y and squeezes it along x, and without shifting the particles
follow it almost affinely: the initial square lattice becomes a rectangular one with rows a l0 apart along x
and b l0 = l0 R^2 / a along y (area kept). On that lattice the rational kernel w = re/r - 1 (re = 2.1 l0)
sums to more than n0, because the close pairs along x weigh more than the far ones along y lose. A PPE source
that drives n back to n0 (the number-density source, the density term of the mixed source) therefore spreads
the particles until it holds, which costs area. This prints, at the times asked:

- n / n0 on the exactly deformed lattice (a from the exact ODE, b = R^2 / a);
- the x spacing that gives n = n0 at the exact y spacing, and the area a b / R^2 that spacing means.

  bench/deformed_lattice.py                   # t = 0.0076 s, the benchmark's last output
  bench/deformed_lattice.py --times 0.004,0.0076,0.01
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from smpsbench.references import ellipse_semi_axis_b  # noqa: E402

RE = 2.1  # the density kernel's support, l0


def lattice_density(sx, sy, re=RE):
    """Sum of re/r - 1 over the sites of a rectangular lattice of spacings (sx, sy) in l0 within re."""
    nx, ny = int(re / sx) + 1, int(re / sy) + 1
    total = 0.0
    for i in range(-nx, nx + 1):
        for j in range(-ny, ny + 1):
            r = math.hypot(i * sx, j * sy)
            if 0.0 < r < re:
                total += re / r - 1.0
    return total


def spacing_for(target, sy, lo=0.2, hi=2.0):
    """The x spacing at which the lattice of y spacing sy has number density `target` (bisection: n falls with sx)."""
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if lattice_density(mid, sy) > target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--times", default="0.0076", help="comma-separated times (s)")
    args = p.parse_args()
    n0 = lattice_density(1.0, 1.0)
    print(f"n0 = {n0:.4f} (square lattice, re = {RE} l0)")
    for t in (float(x) for x in args.times.split(",")):
        b = float(ellipse_semi_axis_b([t])[0])
        a = 1.0 / b
        sx = spacing_for(n0, b)
        print(f"t = {t:g} s: exact a = {a:.4f}, b = {b:.4f}; n / n0 on the deformed lattice = "
              f"{lattice_density(a, b) / n0:.3f}; n = n0 needs x spacing {sx:.4f} l0 at y spacing {b:.4f} l0: "
              f"area {sx * b:.3f} R^2")


if __name__ == "__main__":
    main()
