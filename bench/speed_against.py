#!/usr/bin/python3
"""The cost of a step, this build against another build of smps-run, side by side in one run: each scene is
run by both binaries in turn (A B A B ...), `--repeats` times each, and the table gives the medians of each
binary's settled seconds per particle-step (run.json `settled_step_seconds`: the second half of the steps),
their ratio, and the medians of each binary's peak resident set per particle. Interleaving the two puts a
load that comes and goes on both alike. The shipped-size scenes run on one OpenMP thread; the 10^5 and 10^6
particle tanks of the scaling series (AMG_PCG) on two.

  bench/speed_against.py --baseline /tmp/base/bin/smps-run            # every case, 5 repeats
  bench/speed_against.py --baseline OLD --cases hydrostatic_2d,dam_break_2d  # the shipped sizes only
  bench/speed_against.py --baseline OLD --binary NEW --repeats 7 --out bench/results/speed_against.json
  bench/speed_against.py --baseline OLD --cases dam_break_2d --methods SMPS_PLUS  # what a preset change costs

A baseline binary is built from another commit the usual way, e.g.
  git worktree add /tmp/base COMMIT && cmake -S /tmp/base -B /tmp/base/build -DCMAKE_BUILD_TYPE=Release \\
      -DSMPS_BUILD_SERVICE=OFF && cmake --build /tmp/base/build --target smps-run -j2

The scenes use only options both binaries know: the 2D hydrostatic tank and dam break as shipped, with the
method set (MPS and SMPS unless --methods names others) and dt capped so that both take the same steps."""

import argparse
import datetime
import json
import os
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from smpsbench.cases import SCENES  # noqa: E402
from run_benchmarks import git_commit  # noqa: E402
from smpsbench.report import speed_table  # noqa: E402
from smpsbench.runner import run_smps  # noqa: E402
from smpsbench.sizing import SCALING_STEPS, scaling_dt, scaling_spacing  # noqa: E402


def scaling_tank(n):
    """The scaling series' hydrostatic tank at about n fluid particles, AMG_PCG, its steps (sizing.py)."""
    s = scaling_spacing(n)
    dt = scaling_dt(s)
    return ["spacing=%.10g" % s, "numerics.max_dt=%.10g" % dt, "numerics.solver=AMG_PCG",
            "output.end_time=%.10g" % (SCALING_STEPS[n] * dt), "output.output_interval=1", "output.frame_format=NONE"]


# case: (scene, overrides, OpenMP threads)
CASES = {
    "hydrostatic_2d": ("hydrostatic.pbtxt", ["spacing=0.01", "numerics.max_dt=0.0005", "output.end_time=0.1",
                                             "output.output_interval=0.05", "output.frame_format=NONE"], 1),
    "dam_break_2d": ("dam_break.pbtxt", ["numerics.max_dt=0.0005", "output.end_time=0.1",
                                         "output.output_interval=0.05", "output.frame_format=NONE"], 1),
    "hydrostatic_1e5": ("hydrostatic.pbtxt", scaling_tank(100_000), 2),
    "hydrostatic_1e6": ("hydrostatic.pbtxt", scaling_tank(1_000_000), 2),
}
METHODS = ("MPS", "SMPS")


def seconds_per_particle_step(result):
    rj = result.run_json
    settled = rj.get("settled_step_seconds") or {}
    parts = rj.get("particles", {})
    counted = parts.get("fluid", 0) + parts.get("wall", 0)
    if result.status != "completed" or "total" not in settled or not counted:
        return float("nan")
    return settled["total"] / counted


def peak_bytes_per_particle(result):
    parts = result.run_json.get("particles", {})
    counted = parts.get("fluid", 0) + parts.get("wall", 0) + parts.get("dummy", 0)
    if result.status != "completed" or result.peak_rss_kib <= 0 or not counted:
        return float("nan")
    return 1024.0 * result.peak_rss_kib / counted


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--baseline", required=True, help="the smps-run to compare against")
    p.add_argument("--binary", default=os.path.join(os.path.dirname(HERE), "build", "bin", "smps-run"),
                   help="this build's smps-run (default build/bin/smps-run)")
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--cases", default=",".join(CASES))
    p.add_argument("--methods", default=",".join(METHODS),
                   help="numerics.method values; SMPS_PLUS compares the two builds' presets, which differ where "
                        "the preset moved")
    p.add_argument("--baseline-name", default="", help="what the baseline is (e.g. its commit), for the report")
    p.add_argument("--out", default=None,
                   help="write the table as JSON here too (bench/results/speed_against.json goes into "
                        "docs/BENCHMARKS.md at the next report)")
    args = p.parse_args(argv)
    for b in (args.baseline, args.binary):
        if not os.access(b, os.X_OK):
            sys.exit(f"{b}: not an executable smps-run")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for case in args.cases.split(","):
            scene, overrides, threads = CASES[case]
            for method in args.methods.split(","):
                times = {"baseline": [], "this": []}
                memory = {"baseline": [], "this": []}
                for rep in range(args.repeats):
                    for name, binary in (("baseline", args.baseline), ("this", args.binary)):
                        r = run_smps(binary, os.path.join(SCENES, scene), os.path.join(tmp, f"{name}{rep}"),
                                     overrides + [f"numerics.method={method}"], threads=threads)
                        times[name].append(seconds_per_particle_step(r))
                        memory[name].append(peak_bytes_per_particle(r))
                base = statistics.median(times["baseline"])
                this = statistics.median(times["this"])
                rows.append({"case": case, "method": method, "repeats": args.repeats, "threads": threads,
                             "baseline_us": 1e6 * base, "this_us": 1e6 * this, "ratio": this / base,
                             "baseline_bytes": statistics.median(memory["baseline"]),
                             "this_bytes": statistics.median(memory["this"])})
                print(f"{case} {method}: baseline {1e6 * base:.3f} us, this {1e6 * this:.3f} us per particle-step, "
                      f"ratio {this / base:.3f}; peak {rows[-1]['baseline_bytes']:.0f} and "
                      f"{rows[-1]['this_bytes']:.0f} B a particle", flush=True)
    print("\n" + "\n".join(speed_table(rows)))
    if args.out:
        with open(args.out, "w") as f:
            json.dump({"baseline": args.baseline, "baseline_name": args.baseline_name, "binary": args.binary,
                       "command": " ".join(["bench/speed_against.py"] + (argv if argv is not None else sys.argv[1:])),
                       "date": datetime.datetime.now().isoformat(timespec="seconds"), "commit": git_commit(),
                       "load_average": os.getloadavg()[0], "rows": rows}, f, indent=1)
            f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
