"""Runs the benchmark matrix and turns each smps-run invocation into one result row."""

import math
import os
import sys
import time

import numpy as np

from . import cases as cases_mod
from .methods import METHODS, SOLVERS
from .runner import run_smps

NAN = float("nan")


def _nanmean(values):
    v = [x for x in values if x == x]
    return sum(v) / len(v) if v else NAN


def result_row(case, method, solver, spacing, result):
    rj = result.run_json
    parts = rj.get("particles", {})
    wall = rj.get("wall_seconds", NAN)
    ppe = rj.get("ppe_seconds", NAN)
    iters = result.column("ppe_iterations")[1:]  # row 0 is the initial state
    ke = result.column("kinetic_energy")
    mpd = result.column("min_pair_distance")
    row = {
        "case": case.name, "method": method, "solver": solver, "spacing": spacing,
        "resolution": case.label(spacing), "status": result.status, "reason": result.reason,
        "fluid": parts.get("fluid", 0), "wall": parts.get("wall", 0), "dummy": parts.get("dummy", 0),
        "steps": rj.get("steps", 0), "sim_time": rj.get("sim_time", NAN),
        "wall_seconds": wall, "process_seconds": result.elapsed_seconds, "cpu_seconds": result.cpu_seconds,
        "us_per_particle_step": 1e6 * rj.get("seconds_per_particle_step", NAN),
        "ppe_seconds": ppe, "ppe_share": ppe / wall if wall and wall == wall and wall > 0 else NAN,
        "ppe_iterations_mean": _nanmean(iters), "ppe_iterations_max": max(iters) if iters else NAN,
        "peak_rss_mib": result.peak_rss_kib / 1024.0 if result.peak_rss_kib > 0 else NAN,
        "min_pair_distance": min(mpd[1:]) if len(mpd) > 1 else NAN,
        "ke_growth": (max(ke) / ke[0]) if ke and ke[0] > 0 else NAN,
        "out_dir": result.out_dir,
    }
    try:
        metrics = case.error(result, spacing)
    except Exception as e:  # a malformed output is a failed measurement, not a crash of the suite
        metrics = {"error": NAN, "error_note": f"{type(e).__name__}: {e}"}
    row.update(metrics)
    # Six significant digits are plenty for plots and keep results.json small.
    row["curves"] = {c: [float(f"{v:.6g}") for v in result.column(c)] for c in case.curve_columns}
    return row


def _fill_droplet_convergence(rows):
    """The droplet error is relative to the finest run of the same method and solver."""
    groups = {}
    for r in rows:
        if r["case"] == cases_mod.DROPLET.name:
            groups.setdefault((r["method"], r["solver"]), []).append(r)
    for group in groups.values():
        if len(group) < 2:
            continue
        curves = {}
        for r in group:
            c = r["curves"]
            curves[r["spacing"]] = (np.array(c["t_star"]), np.array(c["D_over_D0"]), r["status"] == "completed")
        errs = cases_mod.drop_self_convergence(curves)
        for r in group:
            r["error"] = errs.get(r["spacing"], NAN)


def plan(case_names, method_names, solver_names, quick, cholmod_methods):
    """(case, spacing, method, solver) in run order: at each resolution all methods side by side."""
    items = []
    for cname in case_names:
        case = cases_mod.CASES[cname]
        spacings = case.quick_resolutions if quick else case.resolutions
        for s in spacings:
            for m in method_names:
                for sv in solver_names:
                    if sv == "CHOLMOD" and cholmod_methods is not None and m not in cholmod_methods:
                        continue
                    items.append((case, s, m, sv))
    return items


def run_matrix(binary, items, out_root, threads, timeout, log=sys.stderr):
    rows = []
    t_start = time.monotonic()
    for k, (case, s, m, sv) in enumerate(items, 1):
        out_dir = os.path.join(out_root, "runs", case.name, f"{m}_{sv}_{case.label(s).replace('/', '')}")
        overrides = case.settings(s) + METHODS[m] + SOLVERS[sv]
        result = run_smps(binary, case.scene, out_dir, overrides, threads=threads, timeout=timeout)
        row = result_row(case, m, sv, s, result)
        rows.append(row)
        err = row.get("error", NAN)
        print(f"[{k}/{len(items)}] {case.name} {case.label(s)} {m} {sv}: {row['status']}"
              f" error {err:.4g} wall {row['wall_seconds']:.2f} s, {row['steps']} steps,"
              f" {row['us_per_particle_step']:.2f} us/particle-step, PPE {100 * row['ppe_share']:.0f} %"
              f" (elapsed {time.monotonic() - t_start:.0f} s)", file=log, flush=True)
    _fill_droplet_convergence(rows)
    return rows


def is_finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)
