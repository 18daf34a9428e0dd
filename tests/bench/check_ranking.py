#!/usr/bin/python3
"""Asserts on the reduced benchmark (results.json of run_benchmarks.py --quick) the ranking that the full
benchmark finds (docs/BENCHMARKS.md). Each expectation names the case, the resolution and which method has
the smaller error there; the margins in the comments are those of the full run, not tolerances: a ranking
either holds or it does not."""

import json
import math
import sys

# (case, resolution, lower error, higher error), as the full benchmark measured them. Standard MPS beats
# SMPS on the elliptical drop, the dam break and the coarser tanks; SMPS beats it on the finest tank, and
# there the kernel half of SMPS alone (MPS+kernel) does better still while the gradient half alone is worst.
RANKING = [
    ("elliptic_drop", "R/20", "MPS", "SMPS"),           # 0.0069 against 0.040
    ("hydrostatic", "H/10", "MPS", "SMPS"),             # 0.046 against 0.074
    ("hydrostatic", "H/20", "MPS", "SMPS"),             # 0.023 against 0.027
    ("hydrostatic", "H/40", "SMPS", "MPS"),             # 0.011 against 0.016
    ("hydrostatic", "H/40", "MPS+kernel", "SMPS"),      # 0.0069 against 0.011
    ("hydrostatic", "H/40", "MPS", "SMPS-gradient"),    # 0.016 against 0.043
    ("dam_break", "L/12", "MPS", "SMPS"),               # 0.22 against 0.34
]

# A freely falling block has u = g t and p = 0 exactly; the solver reproduces it up to the round-off that
# a few hundred steps of O(1) m/s velocities accumulate (about 400 x 1e-16; 1e-12 leaves room for that).
FREE_FALL_ROUNDOFF = 1e-12


def main(path):
    with open(path) as f:
        runs = json.load(f)["runs"]
    by = {(r["case"], r["resolution"], r["method"], r["solver"]): r for r in runs}
    failures = []

    def error(case, res, method, solver="PCG"):
        r = by.get((case, res, method, solver))
        if r is None:
            failures.append(f"{case} {res} {method} {solver}: not in the results")
            return None
        if r["status"] != "completed" or r.get("error") is None or not math.isfinite(r["error"]):
            failures.append(f"{case} {res} {method} {solver}: {r['status']} {r.get('reason', '')}, no error figure")
            return None
        return r["error"]

    for case, res, better, worse in RANKING:
        a, b = error(case, res, better), error(case, res, worse)
        if a is not None and b is not None:
            verdict = "holds" if a < b else "BROKEN"
            print(f"{case} {res}: {better} {a:.4g} < {worse} {b:.4g}: {verdict}")
            if not a < b:
                failures.append(f"{case} {res}: expected {better} ({a:.4g}) below {worse} ({b:.4g})")

    # Both solvers solve the same system, PCG to a relative residual of 1e-9: their errors agree to about 1e-8
    # relative in the full benchmark. 1e-3 still tells "the same system" from "a different one" while leaving
    # room for the growth of that difference over a long or chaotic run.
    for (case, res, method, solver), r in by.items():
        if solver != "CHOLMOD":
            continue
        p = by.get((case, res, method, "PCG"))
        if p and r.get("error") is not None and p.get("error") is not None and r["error"] > 1e-10:
            if abs(r["error"] - p["error"]) > 1e-3 * r["error"]:
                failures.append(f"{case} {res} {method}: CHOLMOD error {r['error']:.6g} but PCG {p['error']:.6g}")

    for (case, res, method, solver), r in by.items():
        if case == "free_fall":
            e = error(case, res, method, solver)
            if e is not None and not e < FREE_FALL_ROUNDOFF:
                failures.append(f"free_fall {res} {method} {solver}: velocity error {e:.3g} above round-off")

    for msg in failures:
        print("FAIL:", msg)
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: check_ranking.py RESULTS.json")
    sys.exit(main(sys.argv[1]))
