"""results.csv (one row per run of the matrix) and results.json (everything, NaN written as null)."""

import csv
import json
import math
import os

CSV_COLUMNS = ["case", "method", "solver", "resolution", "spacing", "status", "reason", "error", "fluid", "wall",
               "dummy", "steps", "sim_time", "wall_seconds", "cpu_seconds", "us_per_particle_step", "ppe_share",
               "ppe_iterations_mean", "ppe_iterations_max", "peak_rss_mib", "min_pair_distance", "ke_growth"]


def _clean(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_clean(v) for v in x]
    return x


def _relative(path, root):
    try:
        return os.path.relpath(path, root)
    except ValueError:
        return path


def write_results(data, out):
    for r in data["runs"]:
        r["out_dir"] = _relative(r["out_dir"], out)
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(_clean(data), f, indent=1, sort_keys=False)
        f.write("\n")
    with open(os.path.join(out, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for r in data["runs"]:
            w.writerow(["" if r.get(c) is None or (isinstance(r.get(c), float) and not math.isfinite(r[c]))
                        else (f"{r[c]:.6g}" if isinstance(r[c], float) else r[c]) for c in CSV_COLUMNS])


def load_results(out):
    with open(os.path.join(out, "results.json")) as f:
        return json.load(f)
