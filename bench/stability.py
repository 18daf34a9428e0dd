#!/usr/bin/python3
"""Stability under stress: time to failure per method and case, and the largest time step that survives.

  bench/stability.py                  # everything: about 20-30 minutes on 2 cores
  bench/stability.py --cases droplet_8x,compressed_block --methods MPS,SMPS --no-sweep

Writes OUT/stability.json and OUT/stability.csv (default bench/results) and docs/VALIDATION.md with its plots.
What counts as a failure is defined in bench/smpsbench/instability.py.
"""

import argparse
import csv
import datetime
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from run_benchmarks import binary_built, cpu_model, find_binary, git_commit  # noqa: E402
from smpsbench import instability, stress_cases  # noqa: E402
from smpsbench.methods import METHODS, SOLVERS  # noqa: E402
from smpsbench.results_io import _clean  # noqa: E402
from smpsbench.runner import run_smps  # noqa: E402

REPO = os.path.dirname(HERE)
NOISE_FROM = 1.0  # s: pressure noise is measured after the start-up from p = 0


def run_one(binary, case, method, solver, out_dir, extra, threads, timeout, stop_early):
    overrides = case.settings() + METHODS[method] + SOLVERS[solver] + extra
    watch = instability.stop_watch(case.l0, case.energy_limit) if stop_early else None
    r = run_smps(binary, case.scene, out_dir, overrides, threads=threads, timeout=timeout, watch=watch)
    s = instability.evaluate(r, case.l0, case.energy_limit, case.walls, case.energy_label)
    pc, ke = r.column("center_pressure"), r.column("kinetic_energy")
    if pc and ke and all(v == 0 for v in pc) and max(ke) - min(ke) <= 1e-9 * max(ke):
        # Every pressure came out negative and was clipped: nothing but inertia acts.
        s["note"] = "ballistic: centre pressure 0 and kinetic energy constant throughout"
    if case.t_star_scale and s["failure_time"] is not None:
        s["failure_t_star"] = s["failure_time"] * case.t_star_scale
    if "pressure_rms_error" in r.diagnostics:
        t = r.column("time")
        e = r.column("pressure_rms_error")
        late = [v for tt, v in zip(t, e) if tt >= NOISE_FROM and v == v]
        if len(late) >= 2:
            mean = sum(late) / len(late)
            s["pressure_rms_mean"] = mean
            s["pressure_rms_std"] = (sum((v - mean) ** 2 for v in late) / (len(late) - 1)) ** 0.5
        s["curves"] = {"time": t, "pressure_rms_error": e, "kinetic_energy": r.column("kinetic_energy")}
    elif case.name.startswith("compressed") or case.name.startswith("rotating"):
        s["curves"] = {"time": r.column("time"), "kinetic_energy": r.column("kinetic_energy"),
                       "min_pair_distance": r.column("min_pair_distance")}
    return s


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cases", default=",".join(c.name for c in stress_cases.MAIN))
    p.add_argument("--methods", default=",".join(METHODS))
    p.add_argument("--solver", default="PCG", choices=list(SOLVERS))
    p.add_argument("--no-sweep", action="store_true", help="skip the time-step sweeps")
    p.add_argument("--out", default=os.path.join(HERE, "results"))
    p.add_argument("--docs", default=os.path.join(REPO, "docs"))
    p.add_argument("--binary", default=None)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a scene setting for every run, after the method's (repeatable): an option measured on "
                        "the presets, e.g. --set numerics.surface_compressed_interior=true --out DIR")
    p.add_argument("--timeout", type=float, default=900)
    p.add_argument("--report-only", action="store_true", help="rewrite docs/VALIDATION.md from OUT/stability.json")
    p.add_argument("--merge", action="store_true",
                   help="keep the rows of OUT/stability.json for the cases and methods not run now (a case "
                        "added, or a preset rerun alone); the meta records both commands")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    from smpsbench import validation_report

    if args.report_only:
        with open(os.path.join(out, "stability.json")) as f:
            data = json.load(f)
        validation_report.write(data, args.docs)
        return 0

    binary = find_binary(args.binary)
    names = [c for c in args.cases.split(",") if c]
    methods = [m for m in args.methods.split(",") if m]
    by_name = {c.name: c for c in stress_cases.MAIN}
    bad = [n for n in names if n not in by_name] + [m for m in methods if m not in METHODS]
    if bad:
        sys.exit(f"unknown: {', '.join(bad)}")
    started = time.monotonic()
    rows = []
    for name in names:
        case = by_name[name]
        for m in methods:
            d = os.path.join(out, "runs", "stability", f"{case.name}_{m}")
            s = run_one(binary, case, m, args.solver, d, args.set, args.threads, args.timeout, case.stop_early)
            s.update({"case": case.name, "title": case.title, "method": m, "solver": args.solver, "sweep": "",
                      "value": None, "energy_criterion": case.energy_label})
            rows.append(s)
            print(f"[stress] {case.name} {m}: " + ("survived" if s["survived"] else
                  f"{s['failed_first']} at t = {s['failure_time']:.4g} s") +
                  f" ({s['steps']} steps, {s['wall_seconds']:.1f} s, elapsed {time.monotonic() - started:.0f} s)",
                  file=sys.stderr, flush=True)
    if not args.no_sweep:
        for case in stress_cases.SWEEP_CASES:
            if case.name not in names:
                continue
            for m in methods:
                for label, value, extra in stress_cases.sweep_runs(case):
                    d = os.path.join(out, "runs", "stability", f"sweep_{case.name}_{m}_{value:g}")
                    s = run_one(binary, case, m, args.solver, d, extra + args.set, args.threads, args.timeout, True)
                    s.update({"case": case.name, "title": case.title, "method": m, "solver": args.solver,
                              "sweep": case.sweep, "value": value, "label": label,
                              "energy_criterion": case.energy_label})
                    s.pop("curves", None)
                    rows.append(s)
                    print(f"[sweep] {case.name} {m} {label}: " + ("survived" if s["survived"] else
                          f"{s['failed_first']} at t = {s['failure_time']:.4g} s") +
                          f" (elapsed {time.monotonic() - started:.0f} s)", file=sys.stderr, flush=True)
    data = {"meta": {"command": " ".join(["bench/stability.py"] + (argv if argv is not None else sys.argv[1:])),
                     "date": datetime.datetime.now().isoformat(timespec="seconds"), "commit": git_commit(),
                     "binary_built": binary_built(binary), "cpu": cpu_model(), "cores": os.cpu_count(),
                     "threads": args.threads, "solver": args.solver, "settings": args.set,
                     "pair_fraction": instability.PAIR_FRACTION, "noise_from": NOISE_FROM,
                     "total_seconds": time.monotonic() - started},
            "runs": rows}
    previous = os.path.join(out, "stability.json")
    if args.merge and os.path.exists(previous):
        with open(previous) as f:
            old = json.load(f)
        kept = [r for r in old.get("runs", []) if r.get("case") not in names or r.get("method") not in methods]
        data["runs"] = kept + rows
        if kept:  # name the earlier run only when rows of it remain
            data["meta"]["merged_into"] = old.get("meta", {})
    with open(os.path.join(out, "stability.json"), "w") as f:
        json.dump(_clean(data), f, indent=1)
        f.write("\n")
    cols = ["case", "method", "sweep", "value", "survived", "failure_time", "failed_first", "sim_time", "steps",
            "wall_seconds", "min_pair_distance", "ke_max_over_ke0", "pressure_rms_mean", "pressure_rms_std", "reason"]
    with open(os.path.join(out, "stability.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in data["runs"]:
            w.writerow(["" if r.get(c) is None else r.get(c, "") for c in cols])
    validation_report.write(json.loads(json.dumps(_clean(data))), args.docs)
    print(f"done in {time.monotonic() - started:.0f} s: {out}/stability.json, {args.docs}/VALIDATION.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
