#!/usr/bin/python3
"""What each technique buys: SMPS as the paper writes it plus one named option at a time, side by side with MPS,
SMPS and the recommended preset, on the benchmark's error cases and on three runs of survival. Writes
docs/TECHNIQUES.md and OUT/techniques.json.

  bench/techniques.py                       # about 15 min on 2 cores (two runs side by side)
  bench/techniques.py --part errors         # only the error table
  bench/techniques.py --report-only         # rewrite the page from OUT/techniques.json

Errors: the benchmark's own norms (bench/smpsbench/cases.py) at one resolution per case. Survival: the dam break
as shipped (2 s, L/25); the hydrostatic tank at H/20 held for 5,000 steps of 1 ms, with the kinetic energy
against the issue's bound of 1e-4 of rho g H^2 W / 2; the rotating patch with its negative pressure kept, to
t = 5 s, with the time its kinetic energy leaves 5 % of KE(0)."""

import argparse
import concurrent.futures
import datetime
import functools
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)

from smpsbench import cases as cases_mod  # noqa: E402
from smpsbench import methods as methods_mod  # noqa: E402
from smpsbench.matrix import result_row  # noqa: E402
from smpsbench.runner import run_smps  # noqa: E402

BASE = ["numerics.method=SMPS"]


def mixed_corrected(gamma):
    """The mixed-corrected PPE source with density weight gamma (0: divergence-free)."""
    return ["numerics.ppe_source=MIXED_CORRECTED", f"numerics.mixed_source_gamma={gamma:g}"]


DIVERGENCE_FREE = mixed_corrected(0)
PROJECTION = ["numerics.position_correction=DENSITY_PROJECTION"]
DISTRIBUTION = ["numerics.surface_rule=DISTRIBUTION"]
# The recommended preset before it took the SPH quintic for its source's density term with the rational kernel
# where the free surface cuts the quintic's support (the SMPS_PLUS+source-quintic+surface-fallback column): the
# base of every column below that starts from SMPS_PLUS, so that each still shows what it measured.
PLUS_9B4103F = ["numerics.method=SMPS_PLUS", "numerics.source_density_kernel={type: RATIONAL radius: 2.1}",
                "numerics.source_density_surface_fallback=false", "numerics.surface_compressed_interior=false"]
# The recommended preset before it kept squeezed fragments in the pressure equation.
PLUS_E5AF1BC = ["numerics.method=SMPS_PLUS", "numerics.surface_compressed_interior=false"]
# The base of the SMPS_PLUS+... columns: the recommended preset as it was before it moved its collision model
# from 0.5 l0 to 0.9 l0 (the SMPS_PLUS+collision-0.9 column), took the centroid test beside the density test on
# the free surface (SMPS_PLUS+collision-0.9+density-and-distribution), and then the corrected source, the density
# projection, shifting and the centroid test alone (SMPS_PLUS); pinned so that each column still shows what its
# option buys on the base it was measured on.
PLUS = PLUS_9B4103F + ["numerics.collision_distance=0.5", "numerics.surface_rule=DENSITY_THRESHOLD",
        "numerics.surface_neighbor_ratio=0.85", "numerics.ppe_source=MIXED_DIVERGENCE",
        "numerics.mixed_source_gamma=0.05", "numerics.position_correction=POSITION_CORRECTION_NONE",
        "numerics.shifting=SHIFTING_NONE", "numerics.wall_pressure=WALL_SOLVED", "numerics.fallback_det_ratio=0.2",
        "numerics.viscous_laplacian=VISCOUS_LAPLACIAN_MPS"]
# The recommended preset before it took the local viscous Laplacian (f7062bf), the base of the columns that take
# one of its parts away.
PLUS_F7062BF = PLUS_9B4103F + ["numerics.viscous_laplacian=VISCOUS_LAPLACIAN_MPS"]
GRADIENT_DUMMIES = ["numerics.wall_pressure=WALL_SOLVED_GRADIENT_DUMMIES"]
EARLY_FALLBACK = ["numerics.fallback_det_ratio=0.8"]


def recipe(gamma, *extra):
    """The recommended preset with the mixed-corrected source (gamma), the distribution surface rule and the
    density projection, then each list of `extra` in turn."""
    return PLUS + mixed_corrected(gamma) + DISTRIBUTION + PROJECTION + [o for e in extra for o in e]


# One option each on top of SMPS; the names are the scene options (docs/SCENES.md).
TECHNIQUES = {
    "+mixed": BASE + ["numerics.ppe_source=MIXED_DIVERGENCE", "numerics.mixed_source_gamma=0.05"],
    "+mixed-corrected": BASE + ["numerics.ppe_source=MIXED_CORRECTED", "numerics.mixed_source_gamma=0.05"],
    "+ECS": BASE + ["numerics.ppe_source=ERROR_COMPENSATING"],
    "+compressibility": BASE + ["numerics.compressibility=1e-7"],
    "+eigenvalue-surface": BASE + ["numerics.surface_rule=EIGENVALUE_SCAN"],
    "+distribution-surface": BASE + ["numerics.surface_rule=DISTRIBUTION"],
    "+density-and-distribution": BASE + ["numerics.surface_rule=DENSITY_AND_DISTRIBUTION"],
    "+surface-extrapolated": BASE + ["numerics.surface_pressure=SURFACE_EXTRAPOLATED"],
    "+surface-hydrostatic": BASE + ["numerics.surface_pressure=SURFACE_HYDROSTATIC"],
    "+wall-dummies": BASE + ["numerics.wall_pressure=WALL_SOLVED_HYDROSTATIC_DUMMIES"],
    "+wall-hydrostatic": BASE + ["numerics.wall_pressure=WALL_HYDROSTATIC"],
    "+wall-wet": BASE + ["numerics.wall_pressure=WALL_SOLVED_WET"],
    "+shifting": BASE + ["numerics.shifting=SHIFTING_FICKIAN"],
    "+shifting-10": BASE + ["numerics.shifting=SHIFTING_FICKIAN", "numerics.shifting_coefficient=10"],
    "+wall-mirrored": BASE + ["numerics.wall_velocity=WALL_VELOCITY_MIRRORED"],
    "+collision": BASE + ["numerics.collision=true"],
    "+spray-guard": BASE + ["numerics.spray_neighbor_ratio=0.5"],
    "+own-reference": BASE + ["numerics.gradient_reference=REFERENCE_OWN"],
    # The mixed-corrected source without its density term: a divergence-free
    # source (the corrected divergence is exact for a linear velocity on any
    # distribution), alone, with the distribution surface rule, and on top of
    # the recommended preset.
    "+divergence-free": BASE + DIVERGENCE_FREE,
    "+divergence-free+distribution": BASE + DIVERGENCE_FREE + DISTRIBUTION,
    "SMPS_PLUS+divergence-free+distribution": PLUS + DIVERGENCE_FREE + DISTRIBUTION,
    # The same with the gradients subtracting p_i: the combination that keeps
    # the rotating patch's tension longest.
    "SMPS_PLUS+own-reference+divergence-free+distribution": PLUS + DIVERGENCE_FREE + DISTRIBUTION
    + ["numerics.gradient_reference=REFERENCE_OWN"],
    # The density projection (Hu and Adams 2007): alone on SMPS, and with the
    # corrected source whose density term is kept just large enough to hold
    # the tank (gamma 0.0003) on the recommended preset.
    "+density-projection": BASE + PROJECTION,
    "SMPS_PLUS+corrected-3e-4+distribution+projection": recipe(0.0003),
    # ... and with the dummies carrying the hydrostatic extrapolation in the
    # pressure gradient (not in the PPE): without it the 3D tank's corner
    # particles sink through the floor under this near-divergence-free source.
    "SMPS_PLUS+corrected-3e-4+distribution+projection+gradient-dummies": recipe(0.0003, GRADIENT_DUMMIES),
    # ... and with the gradient and the corrected divergence falling back to
    # their uncorrected forms already where det(L) drops to 0.8 of a
    # regular neighbourhood's (0.2 otherwise): on the rotating patch's
    # stretched lattice the corrected divergence otherwise blows up at 1.2 s.
    "SMPS_PLUS+corrected-3e-4+distribution+projection+gradient-dummies+fallback-0.8":
    recipe(0.0003, GRADIENT_DUMMIES, EARLY_FALLBACK),
    # ... and with ten times the density term (gamma 0.003): without it the
    # compressed block's particles are pushed through its walls (0.71 s) and
    # the drop at 2 m/s without the collision model collapses a pair at 3.8 ms.
    "SMPS_PLUS+corrected-3e-3+distribution+projection+gradient-dummies+fallback-0.8":
    recipe(0.003, GRADIENT_DUMMIES, EARLY_FALLBACK),
    # The recommended preset without its mirrored wall velocity (what the
    # mirror buys there), and with strong shifting on top.
    "SMPS_PLUS-prescribed-walls": PLUS + ["numerics.wall_velocity=WALL_VELOCITY_PRESCRIBED"],
    # ... and with the paper's minimum as the gradient's reference on the free
    # surface too (what the own surface pressure buys under tension).
    "SMPS_PLUS-minimum-reference": PLUS + ["numerics.gradient_reference=REFERENCE_MINIMUM"],
    "SMPS_PLUS+shifting-10": PLUS + ["numerics.shifting=SHIFTING_FICKIAN",
                              "numerics.shifting_coefficient=10"],
    # The recommended preset keeping negative pressure: below the ambient
    # pressure is physical in a liquid (the viscous drop behind its rim), and
    # clipping it to 0 takes a restraint away from the spreading.
    "SMPS_PLUS+negative-pressure": PLUS + ["numerics.clip_negative_pressure=false"],
    # ... and with the normal viscous stress as the free surface's pressure
    # (p = 0 there drops it; it is of the order of the dynamic pressure at Re = 5).
    "SMPS_PLUS+negative-pressure+viscous-surface": PLUS + ["numerics.clip_negative_pressure=false",
                                                    "numerics.surface_pressure=SURFACE_VISCOUS_STRESS"],
    # The collision model acting from 0.9 l0 instead of 0.5 l0 (the first
    # of the two moves to the preset as it is now): an approaching pair
    # closer than that loses its approach speed (restitution 0.2), which
    # damps the pairs that close in at the tank's contact line
    # (bench/tank_energy.py) before they collide.
    "SMPS_PLUS+collision-0.9": PLUS + ["numerics.collision_distance=0.9"],
    # ... and the centroid test beside the density test: the preset before
    # its last move.
    "SMPS_PLUS+collision-0.9+density-and-distribution": PLUS + [
        "numerics.collision_distance=0.9", "numerics.surface_rule=DENSITY_AND_DISTRIBUTION",
        "numerics.surface_neighbor_ratio=0.5"],
    # The preset of f7062bf without one of what its move then added.
    "SMPS_PLUS-shifting": PLUS_F7062BF + ["numerics.shifting=SHIFTING_NONE"],
    "SMPS_PLUS-projection": PLUS_F7062BF + ["numerics.position_correction=POSITION_CORRECTION_NONE"],
    "SMPS_PLUS-corrected-source": PLUS_F7062BF + ["numerics.ppe_source=MIXED_DIVERGENCE",
                                                  "numerics.mixed_source_gamma=0.05"],
    # The preset of f7062bf with the collision model blind to the local
    # linear flow: the elliptical drop's rows, 0.6 l0 apart along its axis of
    # compression, are no longer stopped as if they collided.
    "SMPS_PLUS+non-affine-collision": PLUS_F7062BF + ["numerics.collision_velocity=COLLISION_NON_AFFINE"],
    # The preset of 9b4103f with the standard viscous Laplacian: the preset
    # of f7062bf, what the local Laplacian buys.
    "SMPS_PLUS-local-laplacian": PLUS_F7062BF,
    # The preset of 9b4103f, with the shifted particle's velocity carried
    # along the local velocity gradient (Xu et al. 2009; Lind et al. 2012).
    "SMPS_PLUS+shift-velocity-correction": PLUS_9B4103F + ["numerics.shifting_velocity_correction=true"],
    # The preset of 9b4103f with the density term of its source taken with the SPH
    # quintic (3 l0), smooth where the rational kernel's kink at re makes a
    # strained lattice's density jump; and with the same kernel for every
    # number density, the surface test's included.
    "SMPS_PLUS+source-quintic": PLUS_9B4103F + [
        "numerics.source_density_kernel={type: SPH_QUINTIC radius: 3.0}"],
    "SMPS_PLUS+density-quintic": PLUS_9B4103F + [
        "numerics.density_kernel={type: SPH_QUINTIC radius: 3.0}",
        "numerics.source_density_kernel={type: SPH_QUINTIC radius: 3.0}"],
    # ... the source's quintic with the collision model blind to the local
    # linear flow: the two events at which the elliptical drop's whole
    # pressure jumps (a density shell crossing re, the rows reaching the
    # collision distance) both gone.
    "SMPS_PLUS+source-quintic+non-affine-collision": PLUS_9B4103F + [
        "numerics.source_density_kernel={type: SPH_QUINTIC radius: 3.0}",
        "numerics.collision_velocity=COLLISION_NON_AFFINE"],
    # ... at half the preset's Courant number (0.1): the elliptical drop's
    # semi-axis and area both within the bounds.
    "SMPS_PLUS+source-quintic+non-affine-collision+courant-0.1": PLUS_9B4103F + [
        "numerics.source_density_kernel={type: SPH_QUINTIC radius: 3.0}",
        "numerics.collision_velocity=COLLISION_NON_AFFINE", "numerics.courant=0.1"],
    # ... the source's quintic only where the free surface leaves its support
    # whole, the rational kernel's density within 3 l0 of the surface: the
    # tank at rest no longer closes up its top rows. The preset of e5af1bc.
    "SMPS_PLUS+source-quintic+surface-fallback": PLUS_9B4103F + [
        "numerics.source_density_kernel={type: SPH_QUINTIC radius: 3.0}",
        "numerics.source_density_surface_fallback=true"],
    # ... with the collision model blind to the local linear flow: on the
    # source quintic alone it took the elliptical drop's b error to 0.24 %
    # but let the tank at rest gain energy. On the preset of e5af1bc the
    # tank stays under its bound and b falls to 0.43 %, but the paper's drop
    # loses its 3 % (5.3 % at D0/30).
    "SMPS_PLUS+source-quintic+surface-fallback+non-affine-collision": PLUS_9B4103F + [
        "numerics.source_density_kernel={type: SPH_QUINTIC radius: 3.0}",
        "numerics.source_density_surface_fallback=true", "numerics.collision_velocity=COLLISION_NON_AFFINE"],
    # The preset of e5af1bc with a fluid fragment squeezed together (fewer
    # than half the lattice's neighbours, n* > n0) kept in the pressure
    # equation: two particles of a sheet closing on each other at p = 0 are
    # parted by their own compression (the drop at 16 m/s without the
    # collision model). The preset as it is now.
    "SMPS_PLUS+compressed-interior": PLUS_E5AF1BC + ["numerics.surface_compressed_interior=true"],
}
PRESETS = ["MPS", "SMPS", "SMPS_PLUS"]
COLUMNS = PRESETS + list(TECHNIQUES)

# (case, spacing) of the error table: the benchmark's finest resolution, or the next where the finest takes minutes.
ERROR_RUNS = [("elliptic_drop", 0.025), ("hydrostatic", 0.0125), ("dam_break", cases_mod.DAM_L / 20),
              ("droplet_impact", cases_mod.PAPER_D0 / 30)]

HYDRO_H, HYDRO_W, RHO, G = 0.5, 0.5, 1000.0, 9.81
KE_BOUND = 1e-4 * 0.5 * RHO * G * HYDRO_H**2 * HYDRO_W  # J per metre: the bound for the tank at rest
# title: (kind, scene, settings); the kind names the run folders and picks each cell's figures.
SURVIVAL = {
    "dam break, 2 s (scene as shipped, L/25)": ("dam", "dam_break.pbtxt", ["output.frame_format=NONE"]),
    "tank H/20, 5,000 steps of 1 ms": ("tank", "hydrostatic.pbtxt", [
        "spacing=0.025", "numerics.max_dt=0.001", "output.end_time=5", "output.output_interval=0.05",
        "output.frame_format=NONE"]),
    # Inviscid and without gravity: kinetic energy is conserved exactly, and
    # the issue asks for it within 5 % to t = 5 s.
    "rotating patch, negative pressure kept, 5 s": ("patch", "rotating_patch.pbtxt", [
        "numerics.clip_negative_pressure=false", "output.end_time=5", "output.output_interval=0.01",
        "output.frame_format=NONE"]),
}
PATCH_KE_TOLERANCE = 0.05


def overrides_of(column):
    return methods_mod.METHODS[column] if column in methods_mod.METHODS else TECHNIQUES[column]


def error_run(binary, out, case_name, spacing, column):
    case = cases_mod.CASES[case_name]
    run_dir = os.path.join(out, "runs", case_name, f"{column}_{case.label(spacing).replace('/', '')}")
    result = run_smps(binary, case.scene, run_dir, case.settings(spacing) + overrides_of(column) +
                      ["numerics.solver=PCG"], threads=1, timeout=3600)
    row = result_row(case, column, "PCG", spacing, result)
    return {"case": case_name, "resolution": case.label(spacing), "column": column, "status": row["status"],
            "error": row.get("error"), "wall_seconds": row.get("wall_seconds")}


def survival_run(binary, out, title, column):
    kind, scene, sets = SURVIVAL[title]
    run_dir = os.path.join(out, "runs", "survival", f"{kind}_{column}")
    result = run_smps(binary, os.path.join(REPO, "scenes", scene), run_dir, sets + overrides_of(column),
                      threads=1, timeout=3600)
    times, ke_all = result.column("time"), result.column("kinetic_energy")
    ke = [k for k in ke_all if math.isfinite(k)]
    p = result.column("pressure_rms_error")
    late = [x for x in p[len(p) // 2:] if math.isfinite(x)]
    rj = result.run_json or {}
    # The patch: the first output with |KE / KE(0) - 1| above the tolerance (None: never).
    ke_left = next((t for t, k in zip(times, ke_all)
                    if not (math.isfinite(k) and abs(k / ke_all[0] - 1.0) <= PATCH_KE_TOLERANCE)), None) \
        if ke_all and ke_all[0] > 0 else None
    return {"case": title, "column": column, "status": result.status, "reason": result.reason,
            "sim_time": rj.get("sim_time"), "removed": (rj.get("particles") or {}).get("removed"),
            "ke_max": max(ke) if ke else None, "p_rms_late": sum(late) / len(late) if late else None,
            "ke_ratio_max": max(ke) / ke_all[0] if ke and ke_all and ke_all[0] > 0 else None,
            "ke_leaves_tolerance": ke_left}


def run_all(binary, out, part, columns=COLUMNS):
    jobs = []
    if part in ("all", "errors"):
        jobs += [("error", c, s, col) for c, s in ERROR_RUNS for col in columns]
    if part in ("all", "survival"):
        jobs += [("survival", t, None, col) for t in SURVIVAL for col in columns]
    rows = []
    # Two runs side by side on the two cores: errors and survival, not timings, are compared here.
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        futures = [pool.submit(error_run if kind == "error" else survival_run, binary, out,
                               *((c, s, col) if kind == "error" else (c, col)))
                   for kind, c, s, col in jobs]
        for k, f in enumerate(concurrent.futures.as_completed(futures), 1):
            row = f.result()
            row["kind"] = "error" if "resolution" in row else "survival"
            rows.append(row)
            print(f"[{k}/{len(jobs)}] {row['case']} {row['column']}: {row['status']} "
                  f"{row.get('error', row.get('ke_max'))}", file=sys.stderr, flush=True)
    return rows


def fmt(x, spec=".3g"):
    return format(x, spec) if isinstance(x, (int, float)) and math.isfinite(x) else "–"


def _columns_of(command):
    """The --columns of a techniques.py command line, or None when it ran them all."""
    parts = command.split()
    return parts[parts.index("--columns") + 1].split(",") if "--columns" in parts else None


def _run_of(column, meta):
    """The run (command, date, commit) that produced a kept row of `column`: the page's run when it named the
    column, else the run it had kept that row from (older pages kept one earlier run in meta.kept_from)."""
    own = {k: meta.get(k, "?") for k in ("command", "date", "commit")}
    named = _columns_of(meta.get("command", ""))
    if named is None or column in named or not isinstance(meta.get("kept_from"), dict):
        return own
    return _run_of(column, meta["kept_from"])


def _kept_lines(data):
    """One line per earlier run whose rows the page keeps, with the columns each gave."""
    runs = {}
    for r in data["rows"]:
        if "run" in r:
            key = (r["run"]["command"], r["run"]["date"], r["run"]["commit"])
            runs.setdefault(key, [])
            if r["column"] not in runs[key]:
                runs[key].append(r["column"])
    return [f"- kept from `{cmd}`, date {date}, source tree {commit} (their presets and options did not change "
            f"since): {', '.join(f'`{c}`' for c in cols)}" for (cmd, date, commit), cols in sorted(runs.items(),
                                                                                            key=lambda x: x[0][1])]


# Commits that changed an option under the columns that use it: a kept row measured before one of them no longer
# shows what its column's options do now, and the page says so until the column is run again.
OPTION_CHANGES = [
    ("e9e598f", "numerics.surface_rule=DISTRIBUTION",
     "a wall particle below beta n0 is now on the free surface only where no fluid is within its density radius "
     "or a fluid neighbour is on it"),
]


@functools.lru_cache(maxsize=None)
def _measured_before(commit, change):
    """Whether `commit` (a kept row's source tree) is older than `change`; unknown trees count as older. Cached:
    the page asks once per row, and the rows of one run share their commit."""
    import subprocess
    known = subprocess.run(["git", "-C", REPO, "merge-base", "--is-ancestor", change, commit.split("-")[0]],
                           capture_output=True)
    return known.returncode != 0


def _stale_lines(data):
    """One line per option change with the kept columns that were measured before it."""
    lines = []
    for change, option, what in OPTION_CHANGES:
        cols = list(dict.fromkeys(r["column"] for r in data["rows"] if "run" in r and r["column"] in TECHNIQUES
                                  and option in TECHNIQUES[r["column"]]
                                  and _measured_before(r["run"]["commit"], change)))
        if cols:
            lines.append(f"- measured before {change} changed `{option}` ({what}), not rerun since: "
                         + ", ".join(f"`{c}`" for c in cols))
    return lines


def write_page(data, path):
    rows = data["rows"]
    L = ["# What each technique buys", "",
         "Generated by `bench/techniques.py`; do not edit by hand: rerun it. "
         + ("Every run below is of the same build, in one invocation." if not any("run" in r for r in rows) else
            "The columns run now are of one build, in one invocation; the others are kept from the earlier runs "
            "named below."), "",
         f"- command: `{data['meta']['command']}`; date {data['meta']['date']}, source tree {data['meta']['commit']}",
         *_kept_lines(data),
         *_stale_lines(data),
         "- each `+` column is SMPS as the paper writes it with that one scene option added (the options are in "
         "docs/SCENES.md; the values are in `bench/techniques.py`); MPS, SMPS and SMPS_PLUS are the presets; "
         "`+divergence-free` is the mixed-corrected source with gamma = 0 (a divergence-free source), and "
         "`SMPS_PLUS+...` columns add the options to the recommended preset instead of to SMPS "
         "(`SMPS_PLUS-prescribed-walls` takes its mirrored wall velocity away), to the preset as it was with its "
         "collision model acting from 0.5 l0 and the density test alone on the free surface (they pin those "
         "settings); `SMPS_PLUS+collision-0.9` and `SMPS_PLUS+collision-0.9+density-and-distribution` are the "
         "preset's first two moves since; its third (the corrected source with gamma 0.003, the density "
         "projection, Fickian shifting with A = 10, the centroid test alone on the free surface, hydrostatic "
         "dummies in the gradient and the fallback from det ratio 0.8) made the preset of f7062bf, which "
         "`SMPS_PLUS-local-laplacian` is; `SMPS_PLUS-shifting`, `SMPS_PLUS-projection` and "
         "`SMPS_PLUS-corrected-source` (the mixed source uncorrected, gamma 0.05) take one of those away from it, "
         "and `SMPS_PLUS+non-affine-collision` adds `COLLISION_NON_AFFINE` to it; the preset of f7062bf with the "
         "viscous Laplacian over each particle's own second moment (`VISCOUS_LAPLACIAN_LOCAL`) is the preset of "
         "9b4103f, the base of the columns from `SMPS_PLUS+shift-velocity-correction` on; "
         "`SMPS_PLUS+source-quintic+surface-fallback` is the preset of e5af1bc, and "
         "`SMPS_PLUS+compressed-interior` adds `surface_compressed_interior` to it: the `SMPS_PLUS` row, the "
         "preset as it is now (equal to the one before, figure for figure, wherever no squeezed fragment forms: "
         "none does in these runs; the stress suite's drop at 16 m/s without the collision model is where it "
         "acts).",
         "- errors use the benchmark's norms (docs/BENCHMARKS.md, \"Error norms\"), PCG, one resolution per case; "
         "the ratio is to SMPS's error in the same case (below 1: the technique helps).", "",
         "## Errors", "",
         "| column | " + " | ".join(f"{c} {r}" for c, r in
                                     dict.fromkeys((x["case"], x["resolution"]) for x in rows
                                                   if x["kind"] == "error")) + " |"]
    keys = list(dict.fromkeys((x["case"], x["resolution"]) for x in rows if x["kind"] == "error"))
    L.append("| --- |" + " --- |" * len(keys))
    by = {(x["case"], x["column"]): x for x in rows if x["kind"] == "error"}
    for col in COLUMNS:
        cells = []
        for case, _res in keys:
            r, base = by.get((case, col)), by.get((case, "SMPS"))
            if r is None:
                cells.append("not run")
            elif r["status"] != "completed":
                cells.append(f"{r['status']}")
            else:
                ratio = (r["error"] / base["error"]) if base and base.get("error") else None
                cells.append(f"{fmt(r['error'])} ({fmt(ratio, '.2f')})")
        L.append(f"| {col} | " + " | ".join(cells) + " |")
    L += ["", "## Survival", "",
          f"The tank's kinetic-energy bound is 1e-4 of rho g H² W / 2 = {KE_BOUND:.3g} J per metre (the issue's); "
          "its pressure error is the time mean over the second half of the run. The rotating patch is inviscid and "
          f"without gravity, so its kinetic energy is conserved exactly; the issue asks for it within "
          f"{PATCH_KE_TOLERANCE:.0%} to t = 5 s.", ""]
    titles = list(SURVIVAL)
    L.append("| column | " + " | ".join(titles) + " |")
    L.append("| --- |" + " --- |" * len(titles))
    sv = {(x["case"], x["column"]): x for x in rows if x["kind"] == "survival"}
    for col in COLUMNS:
        cells = []
        for t in titles:
            r = sv.get((t, col))
            if r is None:
                cells.append("not run")
                continue
            head = "completed" if r["status"] == "completed" else f"{r['status']} at {fmt(r['sim_time'])} s"
            kind = SURVIVAL[t][0]
            if kind == "dam":
                cells.append(f"{head}, {r['removed']} removed")
            elif kind == "patch":
                kept = (f"to t = {fmt(r['ke_leaves_tolerance'])} s" if r.get("ke_leaves_tolerance") is not None
                        else "throughout" if r["status"] == "completed" else "until it failed")
                cells.append(f"{head}; KE within {PATCH_KE_TOLERANCE:.0%} {kept}; "
                             f"KE max {fmt(r.get('ke_ratio_max'))} KE(0)")
            else:
                cells.append(f"{head}; KE max {fmt(r['ke_max'])} J/m; p RMS {fmt(r['p_rms_late'], '.2%')}")
        L.append(f"| {col} | " + " | ".join(cells) + " |")
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=os.path.join(HERE, "results", "techniques"))
    p.add_argument("--docs", default=os.path.join(REPO, "docs"))
    p.add_argument("--binary", default=os.environ.get("SMPS_RUN", os.path.join(REPO, "build", "bin", "smps-run")))
    p.add_argument("--part", choices=["all", "errors", "survival"], default="all")
    p.add_argument("--report-only", action="store_true")
    p.add_argument("--columns", default=None,
                   help="comma-separated: run these columns only and keep the others' rows from OUT/techniques.json "
                        "(a preset changed: the columns built on it); the page names both runs")
    args = p.parse_args()
    columns = COLUMNS if args.columns is None else [c for c in args.columns.split(",") if c]
    unknown = [c for c in columns if c not in COLUMNS]
    if unknown:
        sys.exit(f"unknown column(s): {', '.join(unknown)} (known: {', '.join(COLUMNS)})")
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "techniques.json")
    if args.report_only:
        with open(path) as f:
            data = json.load(f)
    else:
        import subprocess
        commit = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
        rows = run_all(args.binary, args.out, args.part, columns)
        data = {"meta": {"command": " ".join(["bench/techniques.py"] + sys.argv[1:]),
                         "date": datetime.datetime.now().isoformat(timespec="seconds"), "commit": commit},
                "rows": rows}
        if args.columns is not None and os.path.exists(path):
            with open(path) as f:
                previous = json.load(f)
            kept = [r for r in previous.get("rows", []) if r.get("column") not in columns and r.get("column") in COLUMNS]
            for r in kept:
                r.setdefault("run", _run_of(r["column"], previous.get("meta", {})))
            data["rows"] = kept + rows
        with open(path, "w") as f:
            json.dump(data, f, indent=1)
    write_page(data, os.path.join(args.docs, "TECHNIQUES.md"))
    print(f"{path}; {os.path.join(args.docs, 'TECHNIQUES.md')}", file=sys.stderr)


if __name__ == "__main__":
    main()
