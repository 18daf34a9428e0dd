"""Cost against size: the MPS-Basic-sized scenes and the 10^3 .. 10^6 particle scaling series."""

import math
import os
import sys

from .cases import SCENES
from .methods import METHODS
import json
import re

from .runner import RunResult, _parse_time_v, read_diagnostics, run_smps

NAN = float("nan")

# The solvers of the sized and scaling runs (the matrix keeps its own two).
SCALING_SOLVERS = {
    "AMG_PCG": ["numerics.solver=AMG_PCG"],
    "PCG": ["numerics.solver=PCG"],
    "CHOLMOD": ["numerics.solver=CHOLMOD"],
}

# Long enough for the cost per step to settle (hundreds of steps), short enough that the runs complete.
SIZED_END = 0.5

# MPS-Basic's dam break: a 0.25 m x 0.5 m column in a tank 1 m wide, l0 = 0.025 m, dt = 1 ms;
# the tank is 0.7 m high so that the particle count (616 with 2 wall + 2 dummy layers) is near its 627.
MPS_BASIC_DAM = {
    "scene": os.path.join(SCENES, "dam_break.pbtxt"),
    "overrides": ["spacing=0.025", "fluid[0].box={min {x: 0 y: 0} max {x: 0.25 y: 0.5}}",
                  "walls[0].tank={min {x: 0 y: 0} max {x: 1 y: 0.7}}", "domain={min {x: -1 y: -1} max {x: 2 y: 3}}",
                  "numerics.max_dt=0.001", f"output.end_time={SIZED_END:g}", "output.output_interval=0.05",
                  "output.frame_format=NONE", "output.diagnostics[0].reference_length=0.25"],
    "reference": {"particles": 627, "us": 2.0, "ppe_share": None},
}
# MPS-Basic's hydrostatic tank has 1,752 particles; ours at l0 = 14 mm has 1,691 (0.5 m deep).
MPS_BASIC_HYDRO = {
    "scene": os.path.join(SCENES, "hydrostatic.pbtxt"),
    "overrides": ["spacing=0.014", "numerics.max_dt=0.001", f"output.end_time={SIZED_END:g}", "output.output_interval=0.05",
                  "output.frame_format=NONE"],
    "reference": {"particles": 1752, "us": 5.3, "ppe_share": 0.60},
}


def _row(kind, method, solver, threads, result, extra=None):
    rj = result.run_json
    parts = rj.get("particles", {})
    wall = rj.get("wall_seconds", NAN)
    ppe = rj.get("ppe_seconds", NAN)
    steps = rj.get("steps", 0)
    total = parts.get("fluid", 0) + parts.get("wall", 0) + parts.get("dummy", 0)
    iters = result.column("ppe_iterations")[1:]
    row = {"kind": kind, "method": method, "solver": solver, "threads": threads, "status": result.status,
           "reason": result.reason, "fluid": parts.get("fluid", 0), "wall": parts.get("wall", 0),
           "dummy": parts.get("dummy", 0), "particles_all": total, "steps": steps, "wall_seconds": wall,
           "ppe_share": ppe / wall if wall == wall and wall > 0 else NAN,
           # run.json's figure counts fluid and wall particles; MPS-Basic's counts every particle.
           "us_per_particle_step": 1e6 * rj.get("seconds_per_particle_step", NAN),
           "us_per_particle_step_all": 1e6 * wall / (total * steps) if steps and total else NAN,
           "ppe_iterations_mean": sum(iters) / len(iters) if iters else NAN,
           "peak_rss_mib": result.peak_rss_kib / 1024.0 if result.peak_rss_kib > 0 else NAN}
    if extra:
        row.update(extra)
    return row


def run_reference_sizes(binary, out_root, methods, solvers, thread_counts, timeout, log=sys.stderr):
    rows = []
    for name, spec in (("dam_break", MPS_BASIC_DAM), ("hydrostatic", MPS_BASIC_HYDRO)):
        for threads in thread_counts:
            for m in methods:
                for sv in solvers:
                    out = os.path.join(out_root, "runs", "mps_basic_size", f"{name}_{m}_{sv}_t{threads}")
                    r = run_smps(binary, spec["scene"], out, spec["overrides"] + METHODS[m] + SCALING_SOLVERS[sv],
                                 threads=threads, timeout=timeout)
                    row = _row(name, m, sv, threads, r, {"reference": spec["reference"]})
                    rows.append(row)
                    print(f"[size] {name} {m} {sv} {threads} thread(s): {row['status']} "
                          f"{row['particles_all']} particles, {row['us_per_particle_step_all']:.2f} us/particle-step "
                          f"(all particles), PPE {100 * row['ppe_share']:.0f} %", file=log, flush=True)
    return rows


def scaling_spacing(n_fluid):
    """Spacing of the 0.5 m x 0.5 m hydrostatic block with about n_fluid particles."""
    return 0.5 / math.sqrt(n_fluid)


# Steps per run at each size: enough that the second half (whose medians are reported) has settled past the
# first steps of the run (list build, first hierarchy, pressure from zero), few enough at 10^6 to finish.
SCALING_STEPS = {1_000: 60, 10_000: 40, 100_000: 16, 1_000_000: 8}
# Largest size each solver runs at: Jacobi PCG needs ~2,000 iterations a step at 10^6 (a minute a step),
# CHOLMOD's factor grows like N log N and its time faster.
SCALING_MAX = {"AMG_PCG": 1_000_000, "PCG": 100_000, "CHOLMOD": 10_000}
# Thread counts per solver: the 1-to-2-thread speed-up is measured on the multigrid solver.
SCALING_THREADS = {"AMG_PCG": (1, 2), "PCG": (1,), "CHOLMOD": (1,)}
# Water depth of the tank (m) and the Courant number of the time step on the long-wave speed sqrt(g H):
# dt = 0.2 l0 / sqrt(g H), capped at 1 ms, is the step a run at that resolution takes once the flow moves
# (1 ms at 10^6 particles, l0 = 0.5 mm, is a Courant number of 4.4 and the tank blows up within 15 steps).
TANK_DEPTH = 0.5
COURANT = 0.2


def scaling_dt(spacing):
    return min(1e-3, COURANT * spacing / math.sqrt(9.81 * TANK_DEPTH))
STAGES = ("neighbors", "operators", "ppe_assembly", "ppe_solve")


def _median(xs):
    xs = sorted(x for x in xs if x == x)
    if not xs:
        return NAN
    m = len(xs) // 2
    return xs[m] if len(xs) % 2 else 0.5 * (xs[m - 1] + xs[m])


def _scaling_row(n, spacing, method, solver, threads, results):
    """One table row from the repeats of one configuration: medians over repeats of each run's settled medians."""
    ok = [r for r in results if r.status == "completed" and r.run_json.get("settled_step_seconds")]
    first = results[0]
    rj = (ok[0] if ok else first).run_json
    parts = rj.get("particles", {})
    counted = parts.get("fluid", 0) + parts.get("wall", 0)
    row = {"kind": "scaling", "target": n, "spacing": spacing, "method": method, "solver": solver,
           "threads": threads, "repeats": len(results), "completed": len(ok),
           "status": "completed" if len(ok) == len(results) else (results[-1].status if not ok else "partial"),
           "reason": "" if ok else first.reason, "fluid": parts.get("fluid", 0), "wall": parts.get("wall", 0),
           "dummy": parts.get("dummy", 0), "steps": rj.get("steps", 0)}
    settled = [r.run_json["settled_step_seconds"] for r in ok]
    total = _median([st["total"] for st in settled])
    row["us_per_particle_step"] = 1e6 * total / counted if counted else NAN
    # Each repeat's own figure, in run order: the speed-up pairs a round's one- and two-thread runs.
    row["us_per_particle_step_runs"] = [1e6 * r.run_json["settled_step_seconds"]["total"] / counted
                                        if r in ok and counted else NAN for r in results]
    for stage in STAGES:
        row[f"us_{stage}"] = 1e6 * _median([st[stage] for st in settled]) / counted if counted else NAN
    row["ppe_iterations"] = _median([st["ppe_iterations"] for st in settled])
    # The whole run, start-up included: what a run this short costs per particle-step.
    row["us_per_particle_step_whole_run"] = _median([1e6 * r.run_json.get("seconds_per_particle_step", NAN)
                                                     for r in ok])
    row["ppe_setups"] = _median([r.run_json.get("ppe_setups", NAN) for r in ok])
    row["peak_rss_mib"] = _median([r.peak_rss_kib / 1024.0 for r in ok if r.peak_rss_kib > 0])
    all_particles = counted + parts.get("dummy", 0)
    row["peak_bytes_per_particle"] = row["peak_rss_mib"] * 2**20 / all_particles if all_particles else NAN
    return row


# The 3D series: scenes/hydrostatic_3d.pbtxt, a 0.2 m cube of water (0.2 m deep), at l0 = 0.2 m / N^(1/3);
# the same Courant number on sqrt(g H). Steps per size as in 2D (fewer at 10^6: a 3D step there takes tens
# of seconds); the multigrid solver only, as the others' limits are set by 2D sizes already.
TANK_DEPTH_3D = 0.2
SCALING_STEPS_3D = {10_000: 40, 100_000: 16, 1_000_000: 6}


def scaling_spacing_3d(n_fluid):
    """Spacing of the 0.2 m cube of water with about n_fluid particles."""
    return TANK_DEPTH_3D / n_fluid ** (1.0 / 3.0)


def scaling_dt_3d(spacing):
    return min(1e-3, COURANT * spacing / math.sqrt(9.81 * TANK_DEPTH_3D))


def run_scaling(binary, out_root, sizes, methods, solvers, thread_counts, repeats, timeout, log=sys.stderr,
                steps=None, dimension=2):
    """The hydrostatic tank at growing size, each configuration run `repeats` times; each run reports the
    medians of its second half of steps (run.json settled_step_seconds), the table the median over repeats.
    dt = scaling_dt(l0) (scaling_dt_3d in 3D)."""
    rows = []
    three = dimension == 3
    spec = os.path.join(SCENES, "hydrostatic_3d.pbtxt" if three else "hydrostatic.pbtxt")
    for n in sizes:
        s = scaling_spacing_3d(n) if three else scaling_spacing(n)
        nsteps = steps or (SCALING_STEPS_3D if three else SCALING_STEPS).get(n, 20)
        dt = scaling_dt_3d(s) if three else scaling_dt(s)
        overrides = [f"spacing={s:.10g}", f"numerics.max_dt={dt:.10g}",
                     f"output.end_time={nsteps * dt:.10g}", f"output.output_interval={nsteps * dt:.10g}",
                     "output.frame_format=NONE"]
        for sv in solvers:
            if n > SCALING_MAX.get(sv, 0):
                continue
            configs = [(threads, m) for threads in thread_counts if threads in SCALING_THREADS.get(sv, (1,))
                       for m in methods]
            # Each round runs every configuration once, so that a load that comes and goes on this shared
            # machine falls on the one- and the two-thread runs alike (the speed-up compares them).
            results = {c: [] for c in configs}
            for rep in range(repeats):
                for threads, m in configs:
                    folder = f"{'d3_' if three else ''}n{n}_{m}_{sv}_t{threads}_r{rep}"
                    out = os.path.join(out_root, "runs", "scaling", folder)
                    results[(threads, m)].append(run_smps(binary, spec, out, overrides + METHODS[m] +
                                                          SCALING_SOLVERS[sv], threads=threads, timeout=timeout))
            for threads, m in configs:
                row = _scaling_row(n, s, m, sv, threads, results[(threads, m)])
                row["dimension"] = dimension
                rows.append(row)
                print(f"[scaling] {dimension}D n={n} {m} {sv} {threads} thread(s): {row['status']} "
                      f"{row['fluid'] + row['wall']} particles, {row['us_per_particle_step']:.2f} us/particle-step "
                      f"(PPE solve {row['us_ppe_solve']:.2f}), {row['ppe_iterations']:.0f} iterations, "
                      f"{row['peak_rss_mib']:.0f} MiB", file=log, flush=True)
    return rows


def result_from_dir(out_dir):
    """A RunResult rebuilt from a finished run's folder (run.json, diagnostics.csv, /usr/bin/time's log)."""
    with open(os.path.join(out_dir, "run.json")) as f:
        rj = json.load(f)
    rss, cpu = -1, NAN
    tl = os.path.join(out_dir, "time.txt")
    if os.path.exists(tl):
        with open(tl) as f:
            rss, cpu = _parse_time_v(f.read())
    return RunResult(out_dir=out_dir, exit_code=0, status=rj.get("status", "failed"), reason=rj.get("reason", ""),
                     run_json=rj, diagnostics=read_diagnostics(os.path.join(out_dir, "diagnostics.csv")),
                     elapsed_seconds=NAN, cpu_seconds=cpu, peak_rss_kib=rss)


def collect_scaling(out_root, methods=("MPS", "SMPS")):
    """The scaling rows from the run folders an interrupted --scaling-only left (complete configurations)."""
    root = os.path.join(out_root, "runs", "scaling")
    groups = {}
    for name in sorted(os.listdir(root)) if os.path.isdir(root) else []:
        m = re.fullmatch(r"(d3_)?n(\d+)_(.+?)_(AMG_PCG|PCG|CHOLMOD)_t(\d+)_r(\d+)", name)
        if not m or not os.path.exists(os.path.join(root, name, "run.json")):
            continue
        dimension = 3 if m.group(1) else 2
        n, method, solver, threads = int(m.group(2)), m.group(3), m.group(4), int(m.group(5))
        if method not in methods:
            continue
        try:
            groups.setdefault((dimension, n, solver, threads, method), []).append(
                result_from_dir(os.path.join(root, name)))
        except (OSError, ValueError):
            continue
    rows = []
    order = {sv: k for k, sv in enumerate(SCALING_SOLVERS)}
    for (dimension, n, solver, threads, method), results in sorted(
            groups.items(), key=lambda kv: (kv[0][0], kv[0][1], order[kv[0][2]], kv[0][3], kv[0][4])):
        if results[0].run_json.get("status") == "running":
            continue
        spacing = scaling_spacing_3d(n) if dimension == 3 else scaling_spacing(n)
        row = _scaling_row(n, spacing, method, solver, threads, results)
        row["dimension"] = dimension
        rows.append(row)
    return rows


def collect_reference_sizes(out_root, methods=("MPS", "SMPS")):
    """The MPS-Basic-sized rows from the run folders of an interrupted --scaling-only."""
    root = os.path.join(out_root, "runs", "mps_basic_size")
    rows = []
    order = {sv: k for k, sv in enumerate(SCALING_SOLVERS)}
    found = []
    for name in os.listdir(root) if os.path.isdir(root) else []:
        m = re.fullmatch(r"(dam_break|hydrostatic)_(.+?)_(AMG_PCG|PCG|CHOLMOD)_t(\d+)", name)
        if m and m.group(2) in methods and os.path.exists(os.path.join(root, name, "run.json")):
            found.append((m.group(1), int(m.group(4)), methods.index(m.group(2)), order[m.group(3)], name, m))
    for scene, threads, _, _, name, m in sorted(found):
        spec = MPS_BASIC_DAM if scene == "dam_break" else MPS_BASIC_HYDRO
        r = result_from_dir(os.path.join(root, name))
        rows.append(_row(scene, m.group(2), m.group(3), threads, r, {"reference": spec["reference"]}))
    return rows
