"""docs/BENCHMARKS.md from results.json: every figure and every sentence comparing methods comes from the data."""

import json
import math
import os
import statistics

import numpy as np

from . import references as ref
from .methods import DESCRIPTIONS, METHODS

CASE_TITLES = {
    "elliptic_drop": "Elliptical drop (Monaghan 1994), exact",
    "hydrostatic": "Hydrostatic tank, exact",
    "dam_break": "Dam break against Koshizuka & Oka (1996) and Martin & Moyce (1952)",
    "droplet_impact": "Droplet impact, the SMPS paper's case (Fang et al. 2006), against OpenFOAM interFoam",
    "droplet_splash": "Droplet splash (fast impact, Re = 200), convergence under refinement",
    "free_fall": "Free-falling block, exact",
}


# What each reference can and cannot tell; the numbers that go with them are computed below.
CASE_NOTES = {
    "elliptic_drop": "The semi-axis is the diagnostic `semi_axis_y`: half the fluid's extent along y plus l0 / 2, so "
                     "a single particle standing off the surface moves it. The product of the two measured semi-axes "
                     "should stay R² (incompressibility); its drift at the end is listed as `area drift`. Why it "
                     "drifts by 20-30 % under every source that holds the number density at n0: without shifting "
                     "the particles follow the flow almost affinely, into rows a l0 apart along x and R² l0 / a "
                     "along y, and on that lattice the rational kernel sums to more than n0 (the close pairs along "
                     "x gain more than the far ones along y lose), so the PPE spreads the particles until n = n0 "
                     "again, at the cost of area. `bench/deformed_lattice.py` computes it: at t = 0.0076 s the "
                     "exactly deformed lattice has n = 1.43 n0, and n = n0 at the exact y spacing needs 0.63 l0 "
                     "along x instead of 0.51 l0, an area of 1.22 R². A divergence-free source, which does not pin "
                     "n (the mixed-corrected source with gamma = 0, `+divergence-free` in docs/TECHNIQUES.md), "
                     "keeps the area; docs/TECHNIQUES.md shows what it costs elsewhere. The centre pressure "
                     "(`center_pressure`) is compared with the exact rho a² (A² - dA/dt) / 2 over the outputs after "
                     "0.001 s. Under the density test an output counted under `p = 0 at the centre` is one where the "
                     "spread drop's interior has fallen below beta n0 (0.95 n0 on average at R/40, 0.0076 s) and "
                     "the centre particle was taken for free surface, so the pressure there is not solved at all; "
                     "SMPS_PLUS's surface rule does not flag it, and its outputs so counted are steps whose pressure "
                     "swung below 0 over most of the drop and was clipped (at R/40 it has none). What moves the "
                     "whole drop's pressure from one output to the next: run with steps of 1e-5 s (`smps-run "
                     "scenes/elliptic_drop.pbtxt --set spacing=0.025 --set numerics.method=SMPS_PLUS --set "
                     "'numerics.source_density_kernel={type: RATIONAL radius: 2.1}' --set "
                     "output.output_interval=1e-5`), the preset with the rational kernel in its source's density "
                     "term, as it was before it took the SPH quintic there, has a centre pressure 0.98 of the exact value to "
                     "step 49 and 1.43 of it from step 51: a whole shell of the strained lattice's neighbours "
                     "crosses the rational kernel's re in those steps, the interior number density then rises 80 "
                     "times faster, and the source's density term gamma / dt² (n - n0) / n0 turns that into "
                     "pressure; at step 108 it falls by a quarter (to 0.7 of the exact value by step 130), when "
                     "the rows closing along x reach the collision model's 0.9 l0 together and lose their "
                     "approach speed. With the SPH quintic in the source (`source_density_kernel`, the preset's "
                     "now) and `collision_velocity=COLLISION_NON_AFFINE` neither happens, and the centre "
                     "pressure stays within 0.85-1.03 of the exact one to the end at those steps; at the scene's "
                     "own Courant-limited steps (about 4e-5 s) the swings remain (docs/TECHNIQUES.md).",
    "hydrostatic": "The pressure starts at zero everywhere, so the first outputs carry the start-up; the error is "
                   "averaged over the second half of the run.",
    "dam_break": "The measured fronts start late: in the experiments the gate takes time to lift, which a "
                 "computation without a gate does not see, so computed fronts run ahead of the data and the gap "
                 "need not shrink under refinement (it is a model difference, not only a discretisation error). "
                 "Digitisations of the Koshizuka-Oka figure also differ by up to about 8 %.",
    "droplet_impact": "The reference is a grid solution, not an exact one: interFoam (VOF, water and air) on D0/80, "
                      "whose width differs from the D0/40 solution by at most 2.5 % of D0 "
                      "(bench/openfoam/README.md). `D_over_D0` is the largest extent of the connected liquid, spray "
                      "left out, as the reference measures it.",
    "droplet_splash": "No exact D/D0(t*) exists, so the error is the distance to the same method's finest run: "
                      "it measures convergence, not accuracy. `D_over_D0` leaves out detached spray. The scene's "
                      "collision model is on, for every method alike.",
    "free_fall": "Uniform translation keeps every particle's neighbourhood as it was, so the PPE source vanishes "
                 "and surface particles are held at p = 0: every method reproduces u = g t to round-off. The case "
                 "checks that no method makes spurious forces; it cannot rank the methods.",
}


# The case-specific figures of each run table: (result key, column header, format).
EXTRA_COLUMNS = {
    "elliptic_drop": [("area_drift_final", "area drift a b / R² - 1 at the end", ".3g"),
                      ("centre_pressure_error_max", "centre pressure: largest relative error after 0.001 s", ".3g"),
                      ("centre_pressure_zero_outputs", "outputs with p = 0 at the centre", "d")],
    "hydrostatic": [("max_error_late", "max error (same average)", ".3g")],
    "dam_break": [("error_martin_moyce", "RMS vs Martin & Moyce", ".3g"),
                  ("error_interfoam", "RMS vs interFoam (no gate)", ".3g"),
                  ("band_excess", "most outside the measured fronts (T ≤ 3)", ".1%")],
    "droplet_impact": [("rms_relative", "RMS relative width difference", ".3g")],
    "droplet_splash": [("contact_prefactor_over_2", "contact prefactor / 2", ".3g")],
    "free_fall": [("max_pressure_over_rho_g_h", "max abs(p) / (rho g h)", ".3g")],
}


def _dam_break_interfoam_note():
    """What the grid solver says about the experiments' late start, from its reference file."""
    Tf, Zf = ref.dambreak_interfoam()
    excess, at = ref.dambreak_band_excess(Tf, Zf)
    ko_T, ko_Z = ref.dambreak_koshizuka_oka()
    keep = (ko_Z < 3.9) & (ko_T <= Tf[-1])
    ahead = np.interp(ko_T[keep], Tf, Zf) / ko_Z[keep] - 1.0
    return ("A grid solver released the same way, without a gate (OpenFOAM interFoam, VOF, on L/80: "
            "bench/reference/dam_break_interfoam.csv, `bench/openfoam/dam_break_reference.py`), runs ahead of the "
            f"measured fronts as the particle methods do: {ahead.max():.0%} ahead of Koshizuka-Oka at most, and "
            f"{excess:.1%} outside the band of the three measured fronts at T = {at:.2f}. "
            + ("A front within 5 % of that band is therefore not what a computation of the scene as specified "
               "should give; " if excess > 0.05 else "")
            + "the column `RMS vs interFoam (no gate)` compares each run with the grid solution in the norm of "
            "`error`.")


def _ok(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def f(x, spec=".3g", none="–"):
    return format(x, spec) if _ok(x) else none


def _runs(data, case=None, method=None, solver=None, spacing=None):
    return [r for r in data["runs"] if (case is None or r["case"] == case) and (method is None or r["method"] == method)
            and (solver is None or r["solver"] == solver) and (spacing is None or r["spacing"] == spacing)]


def _one(data, **kw):
    rs = _runs(data, **kw)
    return rs[0] if rs else None


def _cases(data):
    order = list(CASE_TITLES)
    present = {r["case"] for r in data["runs"]}
    return [c for c in order if c in present] + sorted(present - set(order))


def _spacings(data, case):
    return sorted({r["spacing"] for r in _runs(data, case)}, reverse=True)


def _failed_note(r):
    if r is None:
        return "not run"
    if r["status"] == "completed":
        return ""
    t = r.get("sim_time")
    return f"{r['status']} at t = {f(t)} s: {r.get('reason', '')}"


def headline(data, solver="PCG", method="SMPS"):
    """Per case at the finest resolution where MPS and `method` both ran: their two runs."""
    rows = []
    for case in _cases(data):
        for s in sorted(_spacings(data, case)):
            mps, other = _one(data, case=case, method="MPS", solver=solver, spacing=s), \
                _one(data, case=case, method=method, solver=solver, spacing=s)
            if mps is None or other is None:
                continue
            if case == "droplet_splash" and not (_ok(mps.get("error")) or _ok(other.get("error"))):
                continue  # the finest droplet run is the reference of the others
            rows.append((case, mps, other))
            break
    return rows


def _compare_sentence(case, mps, other, name="SMPS"):
    em, es = mps.get("error"), other.get("error")
    res = mps["resolution"]
    if not _ok(em) and not _ok(es):
        return f"- **{case}** ({res}): neither gives an error figure ({_failed_note(mps) or 'MPS ok'}; " \
               f"{_failed_note(other) or name + ' ok'})."
    if not _ok(es):
        return f"- **{case}** ({res}): MPS error {f(em)}; {name} gives none ({_failed_note(other)}). MPS is better here."
    if not _ok(em):
        return f"- **{case}** ({res}): {name} error {f(es)}; MPS gives none ({_failed_note(mps)}). {name} is better here."
    if em == 0 and es == 0:
        return f"- **{case}** ({res}): both exact to round-off."
    ratio = es / em if em > 0 else math.inf
    if max(em, es) < 1e-10:
        verdict = "both exact to round-off"
    elif ratio < 0.95:
        verdict = f"{name} is better: its error is {f(ratio, '.2f')} of MPS's"
    elif ratio > 1.05:
        verdict = f"{name} is worse: its error is {f(ratio, '.2f')} times MPS's"
    else:
        verdict = f"no difference beyond 5 % (ratio {f(ratio, '.2f')})"
    tr = other["wall_seconds"] / mps["wall_seconds"] if _ok(other["wall_seconds"]) and mps["wall_seconds"] else None
    return f"- **{case}** ({res}): MPS {f(em)}, {name} {f(es)}: {verdict}; {name} takes {f(tr, '.2f')} x MPS's wall time."


def _all_resolution_sentences(data, case, solver="PCG", name="SMPS"):
    out = []
    for s in _spacings(data, case):
        mps = _one(data, case=case, method="MPS", solver=solver, spacing=s)
        other = _one(data, case=case, method=name, solver=solver, spacing=s)
        if mps and other and (_ok(mps.get("error")) or _ok(other.get("error"))):
            em, es = mps.get("error"), other.get("error")
            if _ok(em) and _ok(es) and em > 0:
                out.append(f"{mps['resolution']}: {f(es / em, '.2f')}")
            elif _ok(em):
                out.append(f"{mps['resolution']}: {name} gives no error ({other['status']})")
            elif _ok(es):
                out.append(f"{mps['resolution']}: MPS gives no error ({mps['status']})")
    return out


def _trend_sentence(data, case):
    """Whether each method's error falls under refinement, from the PCG runs."""
    parts = []
    for m in METHODS:
        pts = sorted(((r["spacing"], r["error"]) for r in _runs(data, case, m, "PCG") if _ok(r.get("error"))),
                     reverse=True)
        if len(pts) < 2 or max(e for _, e in pts) < 1e-10:
            continue
        errs = [e for _, e in pts]
        if all(b < a for a, b in zip(errs, errs[1:])):
            parts.append(f"{m} falls")
        elif all(b > a for a, b in zip(errs, errs[1:])):
            parts.append(f"{m} grows")
        else:
            parts.append(f"{m} is not monotone")
    return ("Under refinement the error of " + ", ".join(parts) + ".") if parts else ""


def _run_table(data, case):
    extra = EXTRA_COLUMNS.get(case, [])
    lines = ["| resolution | method | solver | status | error | " + "".join(f"{h} | " for _, h, _ in extra) +
             "wall s | steps | µs/particle-step | PPE share | PPE iter. (mean/max) | peak MiB | min pair dist. (l0) |"
             " particles (fluid+wall) |",
             "| --- | --- | --- | --- | --- |" + " --- |" * len(extra) + " --- | --- | --- | --- | --- | --- | --- | --- |"]
    for s in _spacings(data, case):
        for m in METHODS:
            for sv in ("PCG", "CHOLMOD"):
                r = _one(data, case=case, method=m, solver=sv, spacing=s)
                if r is None:
                    continue
                status = r["status"] if r["status"] == "completed" else \
                    f"{r['status']} at t = {f(r.get('sim_time'))} s ({r.get('reason', '')})"
                lines.append(
                    f"| {r['resolution']} | {m} | {sv} | {status} | {f(r.get('error'))} | "
                    + "".join(f"{f(r.get(k), spec)} | " for k, _, spec in extra) + f"{f(r['wall_seconds'])} | "
                    f"{r['steps']} | {f(r['us_per_particle_step'])} | {f(r['ppe_share'], '.0%')} | "
                    f"{f(r['ppe_iterations_mean'], '.0f')}/{f(r['ppe_iterations_max'], '.0f')} | "
                    f"{f(r['peak_rss_mib'], '.0f')} | {f(r['min_pair_distance'], '.2f')} | {r['fluid']}+{r['wall']} |")
    return lines


# Cases whose order is also given against a second reference: (result key, row label).
ORDER_EXTRA = {"dam_break": ("error_interfoam", "dam_break against interFoam (no gate)")}


def _order_table(data):
    lines = ["| case | " + " | ".join(METHODS) + " |", "| --- |" + " --- |" * len(METHODS)]
    rows = []
    for case in _cases(data):
        rows.append((case, "error", case))
        if case in ORDER_EXTRA:
            rows.append((case,) + ORDER_EXTRA[case])
    for case, key, label in rows:
        cells = []
        for m in METHODS:
            pts = [(r["spacing"], r[key]) for r in _runs(data, case, m, "PCG") if _ok(r.get(key)) and r[key] > 0]
            if len(pts) >= 2 and max(e for _, e in pts) > 1e-10:
                h, e = zip(*pts)
                cells.append(f(ref.observed_order(h, e), ".2f") + f" ({len(pts)} pts)")
            else:
                cells.append("–")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines


def _solver_table(data):
    lines = ["| case | resolution | method | CHOLMOD wall s | PCG wall s | CHOLMOD / PCG | PCG iterations (mean) |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for case in _cases(data):
        for s in _spacings(data, case):
            for m in METHODS:
                c = _one(data, case=case, method=m, solver="CHOLMOD", spacing=s)
                p = _one(data, case=case, method=m, solver="PCG", spacing=s)
                if c and p:
                    ratio = c["wall_seconds"] / p["wall_seconds"] if _ok(c["wall_seconds"]) and p["wall_seconds"] else None
                    lines.append(f"| {case} | {p['resolution']} | {m} | {f(c['wall_seconds'])} | {f(p['wall_seconds'])} |"
                                 f" {f(ratio, '.2f')} | {f(p['ppe_iterations_mean'], '.0f')} |")
    return lines


def _ablation_table(data):
    """Each half of SMPS alone, at the finest resolution of each case, as error relative to MPS."""
    lines = ["| case | resolution | MPS error | " + " | ".join(f"{m} / MPS" for m in METHODS if m != "MPS") + " |",
             "| --- | --- | --- |" + " --- |" * (len(METHODS) - 1)]
    for case, mps, _ in headline(data):
        cells = []
        for m in METHODS:
            if m == "MPS":
                continue
            r = _one(data, case=case, method=m, solver="PCG", spacing=mps["spacing"])
            if r and _ok(r.get("error")) and _ok(mps.get("error")) and mps["error"] > 1e-12:
                cells.append(f(r["error"] / mps["error"], ".2f"))
            elif r and r["status"] != "completed":
                cells.append(r["status"])
            else:
                cells.append("–")
        lines.append(f"| {case} | {mps['resolution']} | {f(mps.get('error'))} | " + " | ".join(cells) + " |")
    return lines


def _reference_size_table(data):
    rows = data.get("reference_sizes", [])
    if not rows:
        return ["(not run: `--no-sizing` or `--quick`)"]
    lines = ["| scene | particles (all) | method | solver | threads | status | µs/particle-step (all particles) |"
             " µs/particle-step (fluid+wall) | PPE share | PCG iter. | MPS-Basic (2 threads) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        refd = r["reference"]
        share = f", PPE {refd['ppe_share']:.0%}" if refd.get("ppe_share") else ""
        lines.append(f"| {r['kind']} | {r['particles_all']} | {r['method']} | {r['solver']} | {r['threads']} | "
                     f"{r['status']} | {f(r['us_per_particle_step_all'])} | {f(r['us_per_particle_step'])} | "
                     f"{f(r['ppe_share'], '.0%')} | {f(r['ppe_iterations_mean'], '.0f')} | "
                     f"{refd['us']} µs at {refd['particles']} particles{share} |")
    return lines


def _scaling_table(data):
    rows = data.get("scaling", [])
    if not rows:
        return ["(not run)"]
    if "us_ppe_solve" not in rows[0]:  # results of an older benchmark
        return ["(results of an older benchmark without per-stage times: rerun with --scaling-only)"]
    lines = ["| dim | target | fluid + wall | method | solver | threads | runs | steps | µs/particle-step |"
             " neighbours | operators | PPE assembly | PPE solve | PPE iter. | setups / run | whole run µs |"
             " peak MiB | peak B/particle |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
             " --- |"]
    for r in sorted(rows, key=lambda r: r.get("dimension", 2)):
        lines.append(f"| {r.get('dimension', 2)}D | {r['target']:,} | {r['fluid'] + r['wall']:,} | {r['method']} | "
                     f"{r['solver']} | "
                     f"{r['threads']} | {r['completed']}/{r['repeats']} | {r['steps']} | "
                     f"{f(r['us_per_particle_step'])} | {f(r['us_neighbors'])} | {f(r['us_operators'])} | "
                     f"{f(r['us_ppe_assembly'])} | {f(r['us_ppe_solve'])} | {f(r['ppe_iterations'], '.0f')} | "
                     f"{f(r['ppe_setups'], '.0f')} | {f(r['us_per_particle_step_whole_run'])} | "
                     f"{f(r['peak_rss_mib'], '.0f')} | {f(r['peak_bytes_per_particle'], '.0f')} |")
    return lines


SPEED_AGAINST_JSON = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "results",
                                  "speed_against.json")


def speed_table(rows):
    L = ["| case | method | threads | baseline µs/particle-step | this build | this / baseline "
         "| baseline peak B/particle | this build | this / baseline |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        bb, tb = r.get("baseline_bytes", float("nan")), r.get("this_bytes", float("nan"))
        L.append(f"| {r['case']} | {r['method']} | {r.get('threads', 1)} | {r['baseline_us']:.3f} | {r['this_us']:.3f} "
                 f"| {r['ratio']:.3f} | {bb:.0f} | {tb:.0f} | {tb / bb:.3f} |")
    return L


def _speed_against():
    """bench/speed_against.py's last comparison with an earlier build, if there is one."""
    if not os.path.exists(SPEED_AGAINST_JSON):
        return []
    with open(SPEED_AGAINST_JSON) as fh:
        d = json.load(fh)
    L = ["### This build against an earlier one", "",
         f"`{d['command']}` ({d['date']}, source {d['commit']}; 1-minute load average {d['load_average']:.1f}): "
         f"the same 2D scenes run by both binaries in turn, medians of {d['rows'][0]['repeats']} runs "
         f"each of the settled µs per particle-step and of the peak resident set per particle (dummies included). "
         f"Baseline: {d.get('baseline_name') or d['baseline']}.", ""]
    return L + speed_table(d["rows"]) + [""]


def _scaling_row(rows, n, method, solver, threads, dimension=2):
    for r in rows:
        if (r["target"], r["method"], r["solver"], r["threads"]) == (n, method, solver, threads) and \
                r.get("dimension", 2) == dimension and r["status"] == "completed":
            return r
    return None


def _speed_up(one, two):
    """One thread's time over two threads': the median of the ratios of runs of the same round (they ran
    side by side, see sizing.run_scaling), or the ratio of the medians for rows without per-run times."""
    a, b = one.get("us_per_particle_step_runs"), two.get("us_per_particle_step_runs")
    if a and b and len(a) == len(b):
        ratios = [x / y for x, y in zip(a, b) if _ok(x) and _ok(y) and y > 0]
        if ratios:
            return statistics.median(ratios)
    return one["us_per_particle_step"] / two["us_per_particle_step"]


def _scaling_targets(data, solver="AMG_PCG"):
    """The issue's targets, each against the measured rows: met or not, with the number."""
    rows = [r for r in data.get("scaling", []) if r.get("dimension", 2) == 2]  # the issue's targets are 2D
    if not rows or "us_ppe_solve" not in rows[0]:
        return []
    L = ["| target | measured | met |", "| --- | --- | --- |"]

    def add(what, value, ok):
        L.append(f"| {what} | {value} | {'yes' if ok else 'no'} |")

    its = [r["ppe_iterations"] for r in rows if r["solver"] == solver and _ok(r.get("ppe_iterations"))]
    if its:
        add(f"{solver} iterations <= 30 at every size, flat in N", f"{min(its):.0f}-{max(its):.0f}",
            max(its) <= 30)
    for m in ("MPS", "SMPS"):
        big = _scaling_row(rows, 1_000_000, m, solver, 2)
        if big:
            add(f"{m}: <= 3 µs per particle-step at 10^6, 2 threads", f"{big['us_per_particle_step']:.2f} µs",
                big["us_per_particle_step"] <= 3.0)
            add(f"{m}: <= 1 KiB peak memory per particle at 10^6", f"{big['peak_bytes_per_particle']:.0f} B",
                big["peak_bytes_per_particle"] <= 1024)
            worst = [r for r in rows if r["method"] == m and r["solver"] == solver and r["threads"] == 2 and
                     r["target"] >= 10_000 and r["status"] == "completed"]
            if worst:
                w = max(worst, key=lambda r: r["us_per_particle_step"])
                add(f"{m}: within 2x of 3 µs (<= 6 µs) from 10^4 up, 2 threads",
                    f"worst {w['us_per_particle_step']:.2f} µs at {w['target']:,}", w["us_per_particle_step"] <= 6.0)
        for n in (100_000, 1_000_000):
            one, two = _scaling_row(rows, n, m, solver, 1), _scaling_row(rows, n, m, solver, 2)
            if one and two:
                sp = _speed_up(one, two)
                add(f"{m}: 2 threads >= 1.7x faster than 1 at {n:,}", f"{sp:.2f}x", sp >= 1.7)
    # At MPS-Basic's sizes the target is the step's, with whichever solver is fastest there.
    best = {}
    for r in data.get("reference_sizes", []):
        if r["threads"] == 1 and r["method"] in ("MPS", "SMPS") and _ok(r.get("us_per_particle_step")):
            key = (r["kind"], r["method"])
            if key not in best or r["us_per_particle_step"] < best[key]["us_per_particle_step"]:
                best[key] = r
    for (kind, method), r in sorted(best.items()):
        add(f"{method} {kind} ({r['particles_all']} particles): <= 0.6 µs per particle-step, 1 thread, fastest solver",
            f"{r['us_per_particle_step']:.2f} µs with {r['solver']} ({r['status']})", r["us_per_particle_step"] <= 0.6)
    return L


def _droplet_table(data):
    lines = ["| resolution | method | status | contact exponent | prefactor / 2 (1 = geometric, 1.41 = Wagner) |"
             " RMS vs 2 sqrt(t* - t*²) | D/D0 at the end | error vs finest |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for s in _spacings(data, "droplet_splash"):
        for m in METHODS:
            r = _one(data, case="droplet_splash", method=m, solver="PCG", spacing=s)
            if r is None:
                continue
            D = r["curves"].get("D_over_D0") or [None]
            lines.append(f"| {r['resolution']} | {m} | {r['status']} | {f(r.get('contact_exponent'), '.2f')} | "
                         f"{f(r.get('contact_prefactor_over_2'), '.2f')} | {f(r.get('contact_rms_vs_sqrt_law'), '.2f')} | "
                         f"{f(D[-1], '.2f')} | {f(r.get('error'))} |")
    return lines


CONTACT_T_STARS = (1.5, 2.0, 2.5, 3.0, 5.0, 7.5)


def _interfoam_mesh_sentence():
    """How interFoam's width and contact width move from D0/40 to D0/80 at the table's times after contact."""
    ts40, w40, c40 = ref.droplet_impact_interfoam_mesh(40)
    ts80, w80, c80 = ref.droplet_impact_interfoam_mesh(80)
    late = [t for t in CONTACT_T_STARS if t >= 2.0]
    dc = [np.interp(t, ts40, c40) - np.interp(t, ts80, c80) for t in late]
    dw = [np.interp(t, ts40, w40) - np.interp(t, ts80, w80) for t in late]
    return (f"from D0/40 to D0/80 its contact width falls by {min(dc):.3f}-{max(dc):.3f} D0 and its width by "
            f"{min(dw):.3f}-{max(dw):.3f} D0 at t* = {late[0]:g}-{late[-1]:g}")


def _contact_line_table(data):
    """Width, contact width and their difference (the rim's overhang) of the paper's drop at a few t*, for
    interFoam on its two meshes and each method's PCG runs: where the particle and grid solutions part."""
    head = " | ".join(f"t* = {t:g}" for t in CONTACT_T_STARS)
    lines = [f"| solution | {head} |", "| --- | " + " | ".join("---" for _ in CONTACT_T_STARS) + " |"]

    def row(name, ts, width, contact):
        cells = [f"{np.interp(t, ts, width):.3f} / {np.interp(t, ts, contact):.3f} / "
                 f"{np.interp(t, ts, width) - np.interp(t, ts, contact):.3f}" for t in CONTACT_T_STARS]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")

    for cells in (40, 80):
        row(f"interFoam D0/{cells}", *ref.droplet_impact_interfoam_mesh(cells))
    for m in ("MPS", "SMPS_PLUS"):
        for s in _spacings(data, "droplet_impact"):
            r = _one(data, case="droplet_impact", method=m, solver="PCG", spacing=s)
            c = r["curves"] if r is not None else {}
            if c.get("t_star") and c.get("D_over_D0") and c.get("contact_over_D0"):
                row(f"{m} {r['resolution']}", np.array(c["t_star"]), np.array(c["D_over_D0"]),
                    np.array(c["contact_over_D0"]))
    return lines


def _img(images, key, docs_dir, alt):
    p = images.get(key)
    return [f"![{alt}]({os.path.relpath(p, docs_dir)})", ""] if p else []


def write_benchmarks_md(data, images, path):
    docs_dir = os.path.dirname(os.path.abspath(path))
    meta = data["meta"]
    L = ["# Benchmarks: run time against error", "",
         "Generated by `bench/run_benchmarks.py`; do not edit by hand: rerun it. Every number below comes from "
         "one invocation of the benchmark, in which all methods ran side by side on the same machine.", "",
         f"- command: `{meta['command']}`; to reproduce, build smps-run (`cmake --build build --target smps-run`) "
         "and run `/usr/bin/python3 bench/run_benchmarks.py --full` from the repository root (it looks for "
         "`$SMPS_RUN`, then `build-bench/bin/smps-run`, then `build/bin/smps-run`)",
         f"- date {meta['date']}, source tree at run time {meta['commit']}, smps-run built {meta.get('binary_built', '?')}, {meta['cpu']}, {meta['cores']} cores, "
         f"{meta['threads']} OpenMP thread(s) per run in the matrix (OMP_WAIT_POLICY={meta['omp_wait_policy']}); "
         f"whole benchmark {meta['total_seconds'] / 60:.1f} min",
         "- wall time is smps-run's own `wall_seconds` (the time loop, without setup); µs/particle-step is "
         "`seconds_per_particle_step` (wall time over fluid + wall particles and steps); the PPE share is "
         "`ppe_seconds / wall_seconds`; PPE iterations are the mean and maximum of `ppe_iterations` over the "
         "outputs (CHOLMOD reports 1); peak memory is the maximum resident set size of the process "
         "(`/usr/bin/time -v`).",
         f"- the machine is shared: 1-minute load average {f(meta.get('load_average_before'), '.1f')} at the start, "
         f"{f(meta.get('load_average_after'), '.1f')} at the end (2 cores); single timings carry noise of 10-20 % "
         "and more under load; ratios below come from runs made minutes apart in the same invocation.", ""]
    if meta.get("rescored"):
        rs = meta["rescored"]
        L[-1:-1] = [f"- the error figures of {', '.join(rs['cases'])} were measured again from the same runs' "
                    f"folders on {rs['date']} (source {rs['commit']}, `bench/run_benchmarks.py --report-only "
                    f"--rescore {','.join(rs['cases'])}`), after a change to that case's norms or references"]
    L += ["Methods:", ""]
    for m, d in DESCRIPTIONS.items():
        L.append(f"- **{m}**: {d}")
    L += ["", "Both PPE solvers, CHOLMOD (direct) and PCG (Jacobi-preconditioned CG, relative residual 1e-9, "
          "warm-started), give the same pressure to the solver tolerance, so errors are compared on the PCG runs "
          "and the CHOLMOD runs measure cost.", ""]

    L += ["## Headline: finest resolution, PCG", "",
          "| case | resolution | MPS error | SMPS error | SMPS / MPS error | SMPS_PLUS error | SMPS_PLUS / MPS error |"
          " MPS wall s | SMPS / MPS wall time | SMPS_PLUS / MPS wall time |",
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    plus = {case: other for case, _m, other in headline(data, method="SMPS_PLUS")}

    def cell(r):
        return f"{f(r.get('error'))}{'' if r['status'] == 'completed' else ' (' + r['status'] + ')'}"

    def ratio(a, b, key):
        return a[key] / b[key] if a is not None and _ok(a.get(key)) and _ok(b.get(key)) and b[key] > 0 else None

    for case, mps, smps in headline(data):
        pl = plus.get(case) if plus.get(case) is not None and plus[case]["spacing"] == mps["spacing"] else None
        L.append(f"| {case} | {mps['resolution']} | {cell(mps)} | {cell(smps)} | {f(ratio(smps, mps, 'error'), '.2f')} | "
                 f"{cell(pl) if pl else 'not run'} | {f(ratio(pl, mps, 'error'), '.2f')} | {f(mps['wall_seconds'])} | "
                 f"{f(ratio(smps, mps, 'wall_seconds'), '.2f')} | {f(ratio(pl, mps, 'wall_seconds'), '.2f')} |")
    L += ["", "For the droplet the finest resolution is the reference of the convergence error, so the row is "
          "the next finer one.", ""]
    for name, title in (("SMPS", "### Where SMPS beats standard MPS, and where it does not"),
                        ("SMPS_PLUS", "### Where the recommended preset SMPS_PLUS beats standard MPS, and where it "
                                      "does not")):
        L += [title, ""]
        for case, mps, other in headline(data, method=name):
            L.append(_compare_sentence(case, mps, other, name))
            per = _all_resolution_sentences(data, case, name=name)
            if per:
                L.append(f"  {name} error / MPS error at each resolution: {', '.join(per)}.")
        L.append("")
    L += ["### Each half of SMPS alone (error relative to MPS at the finest resolution, PCG)", ""]
    L += _ablation_table(data)
    L += ["", "## Error norms", ""]
    for case, norm in meta["norms"].items():
        L.append(f"- **{case}**: {norm}")
    L += ["", "## Cost-accuracy frontier", "",
          "Error against wall time, one curve per method (solid PCG, dashed CHOLMOD), points labelled with the "
          "resolution. A curve further down and to the left is the better buy.", ""]
    for case in _cases(data):
        L += _img(images, f"frontier_{case}", docs_dir, f"{case} frontier")
    L += ["## Observed order of convergence", "", "Slope of log error against log l0 over the PCG runs "
          "(a negative error trend with refinement gives a positive order).", ""]
    L += _order_table(data) + [""]
    L += _img(images, "convergence", docs_dir, "convergence")
    for case in _cases(data):
        L += [f"## {CASE_TITLES.get(case, case)}", ""]
        if case in CASE_NOTES:
            L += [CASE_NOTES[case], ""]
        if case == "dam_break":
            L += [_dam_break_interfoam_note(), ""]
        trend = _trend_sentence(data, case)
        if trend:
            L += [trend, ""]
        if case == "elliptic_drop":
            L += _img(images, "ellipse", docs_dir, "elliptical drop semi-axis")
        if case == "dam_break":
            L += _img(images, "dam_front", docs_dir, "dam-break front")
        if case == "droplet_impact":
            L += _img(images, "paper_drop", docs_dir, "droplet impact width against interFoam")
            L += ["Where the particle and grid solutions part: the contact line. Each cell is width / contact width / "
                  "their difference (the rim standing out beyond the wetted strip), in D0. The plate is no-slip and "
                  "the scene has no contact-line model, the case as Fang et al. specify it. A contact line cannot "
                  "move on a no-slip wall in the continuum (Huh and Scriven 1971, J. Colloid Interface Sci. 35: the viscous dissipation diverges "
                  "at it); a discretisation lets it move by a slip of the order of its cell or spacing, so the "
                  "contact width depends on the resolution logarithmically (Cox 1986, J. Fluid Mech. 168) and has no grid-converged "
                  f"value. interFoam shows it: {_interfoam_mesh_sentence()}, while the rim's overhang grows, "
                  "towards that of the particle solutions.", ""]
            L += _contact_line_table(data) + [""]
        if case == "droplet_splash":
            L += _img(images, "droplet", docs_dir, "droplet width")
            L += ["Early contact: a cylinder of diameter D0 moving at V has, after sinking h = V t into the plane, "
                  "a chord of half-width r = sqrt(2 R h - h²) ≈ sqrt(2 R V t) = sqrt(D0 V t), so the contact width "
                  "is 2 r / D0 = 2 sqrt(t V / D0) = 2 sqrt(t*) (the exact chord 2 sqrt(t* - t*²) differs by under "
                  "5 % below t* = 0.1). That is the geometric lower bound: Wagner's 2D theory, which lets the "
                  "displaced fluid pile up, gives a half-width 2 sqrt(R V t), i.e. sqrt(2) times wider. The "
                  f"fit uses t* in [{0.02}, {0.2}] and `contact_over_D0` (fluid within 1.5 l0 of the plate, "
                  "extent plus l0), whose lattice offset at t = 0 is of the order of sqrt(l0 / D0).", ""]
            L += _droplet_table(data) + [""]
        L += _run_table(data, case) + [""]
    L += ["## PPE solvers: CHOLMOD against PCG", ""] + _solver_table(data) + [""]
    L += ["## Against MPS-Basic on scenes of its sizes", "",
          "MPS-Basic (a public C++ MPS code) measured on this kind of machine with 2 threads: 2.0 µs per "
          "particle-step on its 627-particle dam break (0.25 m x 0.5 m column, tank 1 m, l0 = 0.025 m, dt = 1 ms) "
          "and 5.3 µs on its 1,752-particle hydrostatic tank, ~60 % of it in the pressure solve. Ours: the same "
          "dam break (tank 0.7 m high: 616 particles with dummies) and the hydrostatic tank at l0 = 14 mm "
          "(1,691 particles), 0.5 s each with dt <= 1 ms. MPS-Basic divides by all its particles, so the first "
          "column does too.", ""]
    L += _reference_size_table(data) + [""]
    sc = meta.get("scaling")
    L += ["## Cost against size: 10^3 to 10^6 particles", "",
          "The hydrostatic tank (0.5 m x 0.5 m of water) at l0 = 0.5 m / sqrt(N), from rest, with the time step a "
          "run at that resolution takes, dt = 0.2 l0 / sqrt(g H) capped at 1 ms (1 ms at 10^6 particles is a "
          "Courant number of 4.4 on the long-wave speed and the tank blows up within 15 steps). Each "
          "run reports the medians over the second half of its steps (run.json `settled_step_seconds`: the "
          "first list, the first multigrid hierarchy and the first solves from p = 0 are past, and a rare step "
          "that rebuilds the list or the hierarchy does not move a median); each row is the median over "
          "repeated runs. Per-stage columns are µs per particle-step: neighbour search (list rebuilds, reorders), "
          "operators (number density, surface, viscosity, gradient, correction), PPE assembly "
          "(source and matrix), PPE solve. `whole run µs` is the run's wall time over all its steps, start-up "
          "and setups included. Peak memory is the process's maximum resident set; B/particle divides it by "
          "all particles, dummies included. Jacobi PCG runs up to 10^5 and CHOLMOD up to 10^4 particles, both on one "
          "thread; AMG_PCG on one and two.", ""]
    if sc and "--scaling-from-runs" in sc["command"]:
        L += [f"- rows rebuilt by `{sc['command'].split(' (')[0]}` from the run folders under bench/results/runs "
              "(each folder's command.txt names the binary and the overrides); to rerun them all: "
              "`/usr/bin/python3 bench/run_benchmarks.py --scaling-only`; rebuilt "
              f"{sc['date']}, source {sc['commit']}, {sc['cpu']}, {sc['cores']} cores; 1-minute load average "
              f"{sc['load_average_before']:.1f} then", ""]
    elif sc:
        L += [f"- command: `{sc['command']}` (reruns this section and the MPS-Basic-sized table into the last "
              f"full run's results); {sc['date']}, source {sc['commit']}, smps-run built {sc['binary_built']}, "
              f"{sc['cpu']}, {sc['cores']} cores; {sc['repeats']} runs per row; {sc['total_seconds'] / 60:.1f} min; "
              f"1-minute load average {sc['load_average_before']:.1f} before, {sc['load_average_after']:.1f} after", ""]
    sc3 = meta.get("scaling_3d")
    threads_3d = sorted({r["threads"] for r in data.get("scaling", []) if r.get("dimension", 2) == 3})
    L += ["The 3D rows (`dim` 3D) run scenes/hydrostatic_3d.pbtxt, a 0.2 m cube of water, at l0 = 0.2 m / N^(1/3) "
          "with the same Courant number on sqrt(g H), AMG_PCG, "
          f"{' and '.join(str(t) for t in threads_3d) or 'no'} thread(s). A 3D particle has about 2.7 times "
          "the neighbours of a 2D one within the same radius (32 against 12 on the lattice within 2.1 l0; about "
          "270 against 50 within SMPS's gradient support of 3.6 l0 and the 0.4 l0 skin), and the neighbour list "
          "holds every pair (4 B each) and the PPE matrix every pair within the Laplacian's support (12 B each): "
          "that, not the solve, is the 3D memory per particle."]
    if sc3:
        L += [f"- 3D command: `{sc3['command']}`; {sc3['date']}, source {sc3['commit']}, smps-run built "
              f"{sc3['binary_built']}, {sc3['repeats']} runs per row; {sc3['total_seconds'] / 60:.1f} min; "
              f"1-minute load average {sc3['load_average_before']:.1f} before, {sc3['load_average_after']:.1f} after"]
    L += [""] + _scaling_table(data) + [""]
    targets = _scaling_targets(data)
    if targets:
        L += ["### The targets of the pressure-solve issue", "",
              "Against the rows above (AMG_PCG unless the row says otherwise); `met` is the plain comparison. "
              "The machine was shared while they ran (see the load average): a single core's time per "
              "particle-step, and above all the 1-to-2-thread speed-up, carry that noise. The repeats run in "
              "rounds, each configuration of a size once a round, and the speed-up is the median over rounds of "
              "the one-thread over the two-thread time of the same round.", ""] + targets + [""]
    L += _img(images, "scaling", docs_dir, "scaling")
    L += _speed_against()
    prof = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "profile", "PROFILE.md")
    if os.path.exists(prof):
        with open(prof) as fh:
            L += [""] + fh.read().rstrip().splitlines()
    os.makedirs(docs_dir, exist_ok=True)
    with open(path, "w") as fh:
        fh.write("\n".join(L).rstrip() + "\n")
