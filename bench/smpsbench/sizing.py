"""Cost against size: the MPS-Basic-sized scenes and the 10^3 .. 10^6 particle scaling series."""

import math
import os
import sys

from .cases import SCENES
from .methods import METHODS, SOLVERS
from .runner import run_smps

NAN = float("nan")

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
                    r = run_smps(binary, spec["scene"], out, spec["overrides"] + METHODS[m] + SOLVERS[sv],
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


def run_scaling(binary, out_root, sizes, methods, solvers, threads, steps, timeout, cholmod_max, log=sys.stderr):
    """A few steps of the hydrostatic tank at growing size (dt = 1 ms: at rest the Courant limit does not bind)."""
    rows = []
    spec = os.path.join(SCENES, "hydrostatic.pbtxt")
    for n in sizes:
        s = scaling_spacing(n)
        for m in methods:
            for sv in solvers:
                if sv == "CHOLMOD" and n > cholmod_max:
                    continue
                out = os.path.join(out_root, "runs", "scaling", f"n{n}_{m}_{sv}")
                overrides = [f"spacing={s:.10g}", "numerics.max_dt=0.001", f"output.end_time={steps * 0.001:g}",
                             "output.output_interval=0.001", "output.frame_format=NONE"]
                r = run_smps(binary, spec, out, overrides + METHODS[m] + SOLVERS[sv], threads=threads, timeout=timeout)
                row = _row("scaling", m, sv, threads, r, {"target": n, "spacing": s})
                rows.append(row)
                print(f"[scaling] n={n} {m} {sv}: {row['status']} {row['fluid'] + row['wall']} particles, "
                      f"{row['us_per_particle_step']:.2f} us/particle-step, PPE {100 * row['ppe_share']:.0f} %, "
                      f"{row['ppe_iterations_mean']:.0f} iterations, {row['peak_rss_mib']:.0f} MiB", file=log, flush=True)
    return rows
