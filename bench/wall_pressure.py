#!/usr/bin/python3
"""The dam break's impact pressure on the downstream wall against the experiment of Lobovsky, Botia-Vera,
Castellana, Mas-Soler and Souto-Iglesias (2014, J. Fluids Struct. 48, 407-434), H = 300 mm:
scenes/dam_break_lobovsky.pbtxt as shipped, with MPS, SMPS and the recommended preset side by side.

  bench/wall_pressure.py                # about 5 minutes on 2 cores
  bench/wall_pressure.py --report-only  # redraw from OUT/wall_pressure.json

Writes OUT/wall_pressure.json (default bench/results) and docs/img/wall_pressure.png; bench/stability.py puts
the table into docs/VALIDATION.md ("Wall pressure against Lobovsky et al. 2014"), so rerun
`bench/stability.py --report-only` after this.

Figures, all in p* = p / (rho g H) against t* = t sqrt(g / H), the paper's units:
- arrival: the first t* at which sensor 1 (3 mm above the floor) reads p* > 0.1, on the measured curve and on
  the computed one;
- peak: the largest p* at each sensor (the experiment's medians and 2.5-97.5 % range over 100 repetitions,
  its Table 2, are in the data file's header);
- plateau: the mean and standard deviation of p* at sensor 2 (15 mm) over t* in [4.2, 5.0], where the paper
  gives a median of 0.58 (0.46-0.71) at t* = 4.6; the standard deviation measures the noise around it."""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)

from smpsbench.runner import run_smps  # noqa: E402

SCENE = os.path.join(REPO, "scenes", "dam_break_lobovsky.pbtxt")
DATA = os.path.join(REPO, "tests", "data", "dambreak_lobovsky_2014_h300_pressure.csv")
H, G, RHO = 0.3, 9.81, 1000.0
METHODS = ["MPS", "SMPS", "SMPS_PLUS"]
ARRIVAL_P = 0.1
PLATEAU = (4.2, 5.0)
# The experiment's statistics over 100 repetitions (Table 2 of the paper, H = 300 mm).
PEAK_MEDIAN = {1: (3.12, 2.56, 4.46), 2: (1.96, 1.82, 2.16), 3: (1.49, 1.36, 1.69), 4: (1.03, 0.82, 1.24)}
PLATEAU_MEDIAN = (0.58, 0.46, 0.71)


def measured():
    """{sensor: (t*, p*)} of the digitised curves."""
    curves = {}
    with open(DATA) as f:
        rows = [line for line in f if not line.startswith("#")]
    for r in csv.DictReader(rows):
        s = int(r["sensor"])
        curves.setdefault(s, ([], []))
        curves[s][0].append(float(r["t_star"]))
        curves[s][1].append(float(r["p_star"]))
    return {s: (np.array(t), np.array(p)) for s, (t, p) in curves.items()}


def arrival(t, p):
    above = np.nonzero(p > ARRIVAL_P)[0]
    return float(t[above[0]]) if len(above) else None


def run_one(binary, out, method):
    run_dir = os.path.join(out, "runs", "wall_pressure", method)
    result = run_smps(binary, SCENE, run_dir, [f"numerics.method={method}", "output.frame_format=NONE"],
                      threads=1, timeout=3600)
    t = np.array(result.column("time")) * math.sqrt(G / H)
    row = {"method": method, "status": result.status, "reason": result.reason, "t_star": t.tolist(),
           "removed": ((result.run_json or {}).get("particles") or {}).get("removed")}
    for s in (1, 2, 3, 4):
        row[f"sensor{s}"] = (np.array(result.column(f"p_sensor{s}")) / (RHO * G * H)).tolist()
    return row


def figures(row):
    t = np.array(row["t_star"])
    out = {"arrival": None, "peaks": {}, "plateau_mean": None, "plateau_std": None}
    if len(t) == 0:
        return out
    out["arrival"] = arrival(t, np.array(row["sensor1"]))
    for s in (1, 2, 3, 4):
        p = np.array(row[f"sensor{s}"])
        out["peaks"][s] = float(np.max(p)) if len(p) else None
    w = (t >= PLATEAU[0]) & (t <= PLATEAU[1])
    if w.any():
        p2 = np.array(row["sensor2"])[w]
        out["plateau_mean"], out["plateau_std"] = float(np.mean(p2)), float(np.std(p2))
    return out


def plot(data, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    exp = measured()
    colors = {"MPS": "tab:blue", "SMPS": "tab:red", "SMPS_PLUS": "black"}
    sensors = [s for s in (1, 3, 4) if s in exp]
    fig, axes = plt.subplots(1, len(sensors), figsize=(5 * len(sensors), 3.8), squeeze=False)
    for ax, s in zip(axes[0], sensors):
        ax.plot(*exp[s], "o", ms=2.5, color="0.4", label="Lobovsky et al. 2014")
        for row in data["runs"]:
            ax.plot(row["t_star"], row[f"sensor{s}"], color=colors.get(row["method"], "tab:green"), lw=0.8,
                    label=row["method"])
        ax.set_title(f"sensor {s}", fontsize=9)
        ax.set_xlabel("t sqrt(g / H)")
        ax.set_ylabel("p / (rho g H)")
        ax.set_xlim(1.5, 7)
        ax.set_ylim(-0.2, 4)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Dam break, H = 300 mm: pressure on the downstream wall")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=os.path.join(HERE, "results"))
    p.add_argument("--docs", default=os.path.join(REPO, "docs"))
    p.add_argument("--binary", default=os.environ.get("SMPS_RUN", os.path.join(REPO, "build", "bin", "smps-run")))
    p.add_argument("--report-only", action="store_true")
    args = p.parse_args()
    path = os.path.join(args.out, "wall_pressure.json")
    if args.report_only:
        with open(path) as f:
            data = json.load(f)
    else:
        import datetime
        import subprocess
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            runs = list(pool.map(lambda m: run_one(args.binary, args.out, m), METHODS))
        commit = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
        t_exp, p_exp = measured()[1]
        data = {"meta": {"command": " ".join(["bench/wall_pressure.py"] + sys.argv[1:]),
                         "date": datetime.datetime.now().isoformat(timespec="seconds"), "commit": commit},
                "measured_arrival": arrival(t_exp, p_exp), "runs": runs}
        for row in data["runs"]:
            row["figures"] = figures(row)
        os.makedirs(args.out, exist_ok=True)
        with open(path, "w") as f:
            json.dump(data, f, indent=1)
    plot(data, os.path.join(args.docs, "img", "wall_pressure.png"))
    print(path, file=sys.stderr)


if __name__ == "__main__":
    main()
