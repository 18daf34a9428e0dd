#!/usr/bin/python3
"""Run time against error: runs smps-run over the benchmark matrix (cases x methods x solvers x
resolutions), side by side in one invocation, and writes results.csv, results.json, the plots and
docs/BENCHMARKS.md.

  bench/run_benchmarks.py --full            # the whole matrix, under an hour on 2 cores
  bench/run_benchmarks.py --quick --out DIR # the reduced set that the test suite checks
"""

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from smpsbench import cases as cases_mod  # noqa: E402
from smpsbench import matrix, sizing  # noqa: E402
from smpsbench.methods import METHODS, SOLVERS  # noqa: E402
from smpsbench.results_io import write_results  # noqa: E402

REPO = os.path.dirname(HERE)


def find_binary(explicit):
    candidates = [explicit, os.environ.get("SMPS_RUN"),
                  os.path.join(REPO, "build-bench", "bin", "smps-run"), os.path.join(REPO, "build", "bin", "smps-run")]
    for c in candidates:
        if c and os.access(c, os.X_OK):
            return os.path.abspath(c)
    sys.exit("smps-run not found: pass --binary or set SMPS_RUN (build it with cmake --build BUILD --target smps-run)")


def git_commit():
    try:
        out = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
        dirty = subprocess.run(["git", "-C", REPO, "status", "--porcelain", "--", "libsmps", "clients", "messages"],
                               capture_output=True, text=True).stdout.strip()
        return out.stdout.strip() + ("+local changes" if dirty else "")
    except OSError:
        return "unknown"


def binary_built(binary):
    """When the smps-run that ran was built: the commit alone does not say whether it was rebuilt since."""
    return datetime.datetime.fromtimestamp(os.path.getmtime(binary)).isoformat(timespec="seconds")


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true", help="the reduced set (coarse resolutions, no sizing runs)")
    mode.add_argument("--full", action="store_true", help="the whole matrix (the default)")
    mode.add_argument("--scaling-3d-only", action="store_true",
                      help="only the 3D scaling series (10^4-10^6 particles, AMG_PCG, --scaling-repeats each); "
                           "replaces the 3D rows in OUT/results.json and rewrites the docs")
    mode.add_argument("--scaling-only", action="store_true",
                      help="only the MPS-Basic-sized runs and the 10^3-10^6 scaling series (1 and 2 threads, "
                           "--scaling-repeats each); replaces them in OUT/results.json and rewrites the docs")
    p.add_argument("--cases", default=",".join(cases_mod.CASES), help="comma-separated, from: " + ", ".join(cases_mod.CASES))
    p.add_argument("--methods", default=",".join(METHODS), help="comma-separated, from: " + ", ".join(METHODS))
    p.add_argument("--solvers", default=",".join(SOLVERS), help="comma-separated, from: " + ", ".join(SOLVERS))
    p.add_argument("--cholmod-methods", default=None,
                   help="methods also run with CHOLMOD, comma-separated, or 'all' (default: all, and MPS,SMPS with "
                        "--quick); the others use PCG only, since both solvers give the same pressure to the "
                        "solver tolerance")
    p.add_argument("--out", default=os.path.join(HERE, "results"), help="results folder (default bench/results)")
    p.add_argument("--docs", default=None,
                   help="where BENCHMARKS.md and img/ go (default: docs/ for --full, OUT/ for --quick)")
    p.add_argument("--binary", default=None, help="smps-run (default: $SMPS_RUN, build-bench/, build/)")
    p.add_argument("--threads", type=int, default=1, help="OpenMP threads per run in the matrix (default 1)")
    p.add_argument("--timeout", type=float, default=900, help="seconds before a run is stopped")
    p.add_argument("--scaling-max", type=int, default=1_000_000, help="largest particle count of the scaling series")
    p.add_argument("--scaling-steps", type=int, default=None,
                   help="steps per scaling run (default: per size, smpsbench.sizing.SCALING_STEPS)")
    p.add_argument("--scaling-repeats", type=int, default=3, help="runs of each scaling configuration (medians)")
    p.add_argument("--scaling-solvers", default="AMG_PCG,PCG,CHOLMOD",
                   help="solvers of the sized and scaling runs (each up to its size limit, sizing.SCALING_MAX)")
    p.add_argument("--scaling-3d-threads", default="1,2", help="thread counts of the 3D scaling series")
    p.add_argument("--no-sizing", action="store_true",
                   help="skip the MPS-Basic-sized and scaling runs, and keep those of OUT/results.json (they run "
                        "MPS and SMPS only, which a change to another preset leaves as they were)")
    p.add_argument("--report-only", action="store_true", help="rewrite plots and docs from OUT/results.json")
    p.add_argument("--rescore", default="",
                   help="with --report-only: comma-separated cases whose error figures are measured again from "
                        "their run folders under OUT (after a change to a norm or a reference), the runs as they were")
    p.add_argument("--scaling-from-runs", action="store_true",
                   help="with --report-only: first rebuild the scaling rows from OUT/runs/scaling (the runs an "
                        "interrupted --scaling-only finished)")
    return p.parse_args(argv)


def run_sized(args, binary, out, methods):
    solvers = [x for x in args.scaling_solvers.split(",") if x]
    bad = [x for x in solvers if x not in sizing.SCALING_SOLVERS]
    if bad:
        sys.exit(f"unknown scaling solver(s): {', '.join(bad)} (known: {', '.join(sizing.SCALING_SOLVERS)})")
    size_rows = sizing.run_reference_sizes(binary, out, methods, solvers, [1, 2], args.timeout)
    sizes = [n for n in (1_000, 10_000, 100_000, 1_000_000) if n <= args.scaling_max]
    scaling_rows = sizing.run_scaling(binary, out, sizes, methods, solvers, [1, 2], args.scaling_repeats,
                                      args.timeout, steps=args.scaling_steps)
    return size_rows, scaling_rows


def run_scaling_3d(args, binary, out, methods):
    sizes = [n for n in (10_000, 100_000, 1_000_000) if n <= args.scaling_max]
    threads = [int(t) for t in args.scaling_3d_threads.split(",") if t]
    return sizing.run_scaling(binary, out, sizes, methods, ["AMG_PCG"], threads, args.scaling_repeats, args.timeout,
                              steps=args.scaling_steps, dimension=3)


def update_results(args, out, docs, plots, report, flag, meta_key, run):
    """Reruns part of the benchmark into the last full run's results.json: run(binary, data) replaces its
    rows in data; the meta gets the command under meta_key; plots and BENCHMARKS.md are rewritten."""
    path = os.path.join(out, "results.json")
    if not os.path.exists(path):
        sys.exit(f"{path} not found: {flag} updates the results of a full run")
    with open(path) as f:
        data = json.load(f)
    binary = find_binary(args.binary)
    started = time.monotonic()
    load_before = os.getloadavg()
    run(binary, data)
    data["meta"][meta_key] = {
        "command": " ".join(["bench/run_benchmarks.py"] + sys.argv[1:]),
        "date": datetime.datetime.now().isoformat(timespec="seconds"), "commit": git_commit(),
        "binary": binary, "binary_built": binary_built(binary), "cpu": cpu_model(), "cores": os.cpu_count(),
        "repeats": args.scaling_repeats, "total_seconds": time.monotonic() - started,
        "load_average_before": load_before[0], "load_average_after": os.getloadavg()[0]}
    write_results(data, out)
    images = plots.make_all(data, os.path.join(docs, "img"))
    report.write_benchmarks_md(data, images, os.path.join(docs, "BENCHMARKS.md"))
    print(f"{flag} done in {data['meta'][meta_key]['total_seconds']:.0f} s: {path}; {docs}/BENCHMARKS.md",
          file=sys.stderr)
    return 0


def scaling_3d_only(args, out, docs, plots, report):
    """Reruns the 3D scaling series and puts it beside the 2D rows."""
    def run(binary, data):
        rows = run_scaling_3d(args, binary, out, ["MPS", "SMPS"])
        data["scaling"] = [r for r in data.get("scaling", []) if r.get("dimension", 2) != 3] + rows
    return update_results(args, out, docs, plots, report, "--scaling-3d-only", "scaling_3d", run)


def scaling_only(args, out, docs, plots, report):
    """Reruns the sized and the 2D scaling runs; the 3D rows have their own command and stay."""
    def run(binary, data):
        size_rows, scaling_rows = run_sized(args, binary, out, ["MPS", "SMPS"])
        data["reference_sizes"] = size_rows
        data["scaling"] = scaling_rows + [r for r in data.get("scaling", []) if r.get("dimension", 2) == 3]
    return update_results(args, out, docs, plots, report, "--scaling-only", "scaling", run)


def rescore(data, out, names):
    """Measures the error figures of the named cases' runs again from their folders (diagnostics.csv,
    run.json), with the norms and references as they are now; the rest of each row stays as run. The meta
    records which cases were rescored and when."""
    unknown = [n for n in names if n not in cases_mod.CASES]
    if unknown:
        sys.exit(f"--rescore: unknown case(s) {', '.join(unknown)} (known: {', '.join(cases_mod.CASES)})")
    count = 0
    for row in data["runs"]:
        if row["case"] not in names:
            continue
        folder = os.path.join(out, row["out_dir"])
        if not os.path.exists(os.path.join(folder, "run.json")):
            sys.exit(f"--rescore: {folder} has no run.json: the run folders of that results.json are gone")
        row.update(cases_mod.CASES[row["case"]].error(sizing.result_from_dir(folder), row["spacing"]))
        count += 1
    data["meta"]["rescored"] = {"cases": names, "runs": count, "commit": git_commit(),
                                "date": datetime.datetime.now().isoformat(timespec="seconds")}
    print(f"--rescore: {count} runs of {', '.join(names)} measured again", file=sys.stderr)


def keep_sizing(data, previous_path):
    """Carries the sized and scaling rows, with their own provenance, over from the previous results."""
    if not os.path.exists(previous_path):
        return
    with open(previous_path) as f:
        previous = json.load(f)
    data["reference_sizes"] = previous.get("reference_sizes", [])
    data["scaling"] = previous.get("scaling", [])
    for key in ("scaling", "scaling_3d"):
        if key in previous.get("meta", {}):
            data["meta"][key] = previous["meta"][key]


def main(argv=None):
    args = parse_args(argv)
    quick = args.quick
    out = os.path.abspath(args.out)
    docs = os.path.abspath(args.docs) if args.docs else (out if quick else os.path.join(REPO, "docs"))
    os.makedirs(out, exist_ok=True)

    from smpsbench import plots, report  # matplotlib only where needed

    if args.report_only:
        with open(os.path.join(out, "results.json")) as f:
            data = json.load(f)
        if args.scaling_from_runs:
            data["scaling"] = sizing.collect_scaling(out)
            data["reference_sizes"] = sizing.collect_reference_sizes(out)
            data["meta"]["scaling"] = {
                "command": "bench/run_benchmarks.py --report-only --scaling-from-runs (the rows of the runs that "
                           "the last --scaling-only finished)",
                "date": datetime.datetime.now().isoformat(timespec="seconds"), "commit": git_commit(),
                "binary_built": "see each run's command.txt", "cpu": cpu_model(), "cores": os.cpu_count(),
                "repeats": args.scaling_repeats, "total_seconds": 0.0,
                "load_average_before": os.getloadavg()[0], "load_average_after": os.getloadavg()[0]}
            write_results(data, out)
        if args.rescore:
            rescore(data, out, [c for c in args.rescore.split(",") if c])
            write_results(data, out)
        images = plots.make_all(data, os.path.join(docs, "img"))
        report.write_benchmarks_md(data, images, os.path.join(docs, "BENCHMARKS.md"))
        return 0

    if args.scaling_only:
        return scaling_only(args, out, docs, plots, report)
    if args.scaling_3d_only:
        return scaling_3d_only(args, out, docs, plots, report)

    case_names = [c for c in args.cases.split(",") if c]
    method_names = [m for m in args.methods.split(",") if m]
    solver_names = [s for s in args.solvers.split(",") if s]
    for name, known in ((case_names, cases_mod.CASES), (method_names, METHODS), (solver_names, SOLVERS)):
        bad = [n for n in name if n not in known]
        if bad:
            sys.exit(f"unknown: {', '.join(bad)} (known: {', '.join(known)})")
    cholmod_choice = args.cholmod_methods or ("MPS,SMPS" if quick else "all")
    cholmod_methods = None if cholmod_choice == "all" else cholmod_choice.split(",")
    binary = find_binary(args.binary)

    started = time.monotonic()
    load_before = os.getloadavg()
    items = matrix.plan(case_names, method_names, solver_names, quick, cholmod_methods)
    print(f"{len(items)} runs with {binary}", file=sys.stderr, flush=True)
    rows = matrix.run_matrix(binary, items, out, args.threads, args.timeout)

    size_rows, scaling_rows = [], []
    if not quick and not args.no_sizing:
        pair = [m for m in ("MPS", "SMPS") if m in method_names]
        size_rows, scaling_rows = run_sized(args, binary, out, pair)
        scaling_rows += run_scaling_3d(args, binary, out, pair)

    data = {
        "meta": {
            "command": " ".join(["bench/run_benchmarks.py"] + (argv if argv is not None else sys.argv[1:])),
            "mode": "quick" if quick else "full",
            "date": datetime.datetime.now().isoformat(timespec="seconds"),
            "commit": git_commit(), "binary": binary, "binary_built": binary_built(binary),
            "cpu": cpu_model(), "cores": os.cpu_count(),
            "threads": args.threads, "omp_wait_policy": os.environ.get("OMP_WAIT_POLICY", "PASSIVE"),
            "total_seconds": time.monotonic() - started,
            # Other work on the machine slows every run alike only if it stays level: the load says whether it did.
            "load_average_before": load_before[0], "load_average_after": os.getloadavg()[0],
            "norms": {c: cases_mod.CASES[c].norm for c in case_names},
        },
        "runs": rows, "reference_sizes": size_rows, "scaling": scaling_rows,
    }
    if args.no_sizing:
        keep_sizing(data, os.path.join(out, "results.json"))
    write_results(data, out)
    images = plots.make_all(data, os.path.join(docs, "img"))
    report.write_benchmarks_md(data, images, os.path.join(docs, "BENCHMARKS.md"))
    print(f"done in {data['meta']['total_seconds']:.0f} s: {out}/results.csv, results.json; "
          f"{docs}/BENCHMARKS.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
