"""docs/VALIDATION.md and its plots from stability.json: every verdict is computed from the data."""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import stress_cases  # noqa: E402
from .methods import COLORS, METHODS  # noqa: E402


def _ok(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def f(x, spec=".3g"):
    return format(x, spec) if _ok(x) else "–"


def _main_rows(data):
    return [r for r in data["runs"] if not r.get("sweep")]


def _cell(r):
    if r is None:
        return "not run"
    idle = f"; {r['note']}" if r.get("note") else ""
    if r["survived"]:
        return f"survived ({r['steps']} steps{idle})"
    t = r["failure_time"]
    extra = f", t* = {r['failure_t_star']:.2f}" if _ok(r.get("failure_t_star")) else ""
    then = ""
    last = r["events"][-1] if r.get("events") else None
    if last and last["what"] != r["failed_first"] and r["status"] == "failed":
        then = f"; smps-run stopped at {f(last['time'], '.4g')} s: {last['what']}"
    # A run still "running" in its record did not finish its step within the runner's 30 s after the stop
    # signal (a blown-up step's solve can take that long) and was killed before it wrote its final record.
    steps = "killed in its last step, steps not recorded" if r["status"] == "running" else f"{r['steps']} steps run"
    return f"{f(t, '.4g')} s{extra}: {r['failed_first']} ({steps}{idle}{then})"


def _closest_surviving(data):
    d = [r["min_pair_distance"] for r in data["runs"] if r["survived"] and _ok(r.get("min_pair_distance"))]
    return min(d) if d else None


def _survival_key(r):
    """Larger is more robust: survived beats any failure time."""
    return math.inf if r["survived"] else (r["failure_time"] or 0.0)


def _verdicts(data):
    lines = []
    main = _main_rows(data)
    for case in dict.fromkeys(r["case"] for r in main):
        by = {r["method"]: r for r in main if r["case"] == case}
        mps, smps = by.get("MPS"), by.get("SMPS")
        if not (mps and smps):
            continue
        km, ks = _survival_key(mps), _survival_key(smps)
        if km == ks == math.inf:
            v = "both survive"
        elif ks == km:
            v = "both fail at the same output"
        elif ks > km:
            v = "SMPS lasts longer" + ("" if ks == math.inf else f" ({f(ks, '.3g')} s against {f(km, '.3g')} s)")
            if ks != math.inf and km > 0 and ks / km < 1.1:
                v += ", by less than 10 %"
        else:
            v = "MPS lasts longer" + ("" if km == math.inf else f" ({f(km, '.3g')} s against {f(ks, '.3g')} s)")
            if km != math.inf and ks > 0 and km / ks < 1.1:
                v += ", by less than 10 %"
        lines.append(f"- **{case}**: {v}. MPS: {_cell(mps)}; SMPS: {_cell(smps)}.")
    return lines


def _compressible_stress(data):
    """The paper's claim on the compressed block: the same source and collision model for every method, so that
    the kernel and the gradient are all that differ; which halves of SMPS it takes is read off the runs."""
    by = {r["method"]: r for r in _main_rows(data) if r["case"] == "compressed_block"}
    if not ("MPS" in by and "SMPS" in by):
        return ["(the compressed block was not run with MPS and SMPS)"]
    L = ["The compressed block starts at 1.23 n0. A number-density source restores n0 within one step, which throws "
         "the block's edge out at about (e/d) L / dt (some 10 m/s at dt = 1 ms) and runs away as the Courant limit "
         "shrinks dt: no method survives it, and the scene therefore uses the mixed source with gamma = 0.01 "
         "(gamma = 0.05 still runs away within 7 ms) and the collision model, for every method alike "
         "(scenes/compressed_block.pbtxt). What then differs between the columns is the kernel and the gradient "
         "alone, the two halves of SMPS:", ""]
    names = {"MPS": "standard MPS (rational kernel, MPS gradient)",
             "SMPS": "SMPS (modified quintic kernel, symmetric gradient)",
             "MPS+kernel": "the SMPS kernel alone, inside the MPS gradient",
             "SMPS-gradient": "the symmetric gradient alone, with the rational kernel",
             "SMPS-own-ref": "SMPS with p_i as the gradient's reference",
             "SMPS_PLUS": "the recommended preset"}
    for m in METHODS:
        r = by.get(m)
        if r is not None:
            L.append(f"- {names.get(m, m)}: {_cell(r)}")
    mps, smps = by["MPS"], by["SMPS"]
    halves = [m for m in ("MPS+kernel", "SMPS-gradient") if m in by and by[m]["survived"]]
    L.append("")
    if smps["survived"] and not mps["survived"]:
        v = (f"Standard MPS fails at {f(mps['failure_time'], '.3g')} s ({mps['failed_first']}) where SMPS survives: "
             "the instability shows, and SMPS removes it, as the paper claims.")
        if len(halves) == 2:
            v += " Either half of SMPS alone removes it too."
        elif halves:
            v += f" Of its halves, {' and '.join(names[h] for h in halves)} is enough."
        else:
            v += " Neither half alone is enough: it takes both."
    elif smps["survived"] and mps["survived"]:
        v = "Both survive: the case does not show an instability of standard MPS that SMPS removes."
    else:
        v = "SMPS does not survive either: the claim is not reproduced here."
    return L + [v]


RESULTS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "results")
WALL_PRESSURE_JSON = os.path.join(RESULTS, "wall_pressure.json")
WALL_PRESSURE_3D_JSON = os.path.join(RESULTS, "wall_pressure_3d.json")
WIDTH_3D_JSON = os.path.join(RESULTS, "width_droplet_impact_3d.json")
WIDTH_SPLASH_JSON = os.path.join(RESULTS, "width_droplet_splash.json")
TANK_ENERGY_JSON = os.path.join(RESULTS, "tank_energy.json")


def _read_json(path):
    import json
    with open(path) as fh:
        return json.load(fh)


def _wall_pressure(docs):
    """The section from bench/wall_pressure.py's last run, if there is one."""
    if not os.path.exists(WALL_PRESSURE_JSON):
        return ["(not run: `bench/wall_pressure.py`)"]
    w = _read_json(WALL_PRESSURE_JSON)
    from wall_pressure import PEAK_MEDIAN, PLATEAU, PLATEAU_MEDIAN  # noqa: E402 (bench/ is on the path)
    m = w["meta"]
    L = [f"`{m['command']}` ({m['date']}, source tree {m['commit']}): `scenes/dam_break_lobovsky.pbtxt` as shipped "
         "(H = 300 mm, l0 = H/40, collision model on) against `tests/data/dambreak_lobovsky_2014_h300_pressure.csv` "
         "(Lobovsky, Botia-Vera, Castellana, Mas-Soler and Souto-Iglesias 2014, J. Fluids Struct. 48, 407-434). "
         "p* = p / (rho g H), t* = t sqrt(g / H); the probe is the Shepard-normalised kernel interpolation of the "
         "pressure at the sensor's point on the wall (`PRESSURE_PROBE`). Arrival: the first t* with p* > 0.1 at "
         f"sensor 1 (measured: {f(w['measured_arrival'], '.2f')}). Plateau: mean ± standard deviation of p* at "
         f"sensor 2 over t* in [{PLATEAU[0]}, {PLATEAU[1]}], where the experiment's median is {PLATEAU_MEDIAN[0]} "
         f"({PLATEAU_MEDIAN[1]}-{PLATEAU_MEDIAN[2]} over 100 repetitions); the standard deviation is the noise "
         "around it. Peaks: the experiment's medians (2.5-97.5 %) over 100 repetitions.", "",
         ] + _pressure_table(w, PLATEAU_MEDIAN, PEAK_MEDIAN, removed=False)
    img = os.path.join(docs, "img", "wall_pressure.png")
    if os.path.exists(img):
        L += ["", f"![wall pressure]({os.path.relpath(img, docs)})"]
    return L


def _pressure_table(w, plateau_median, peak_median, removed):
    """The wall-pressure table of bench/wall_pressure.py's results `w`: the experiment's row, then one a method."""
    L = ["| method | status | arrival t* | plateau p* (sensor 2) | peak sensor 1 | peak sensor 2 | peak sensor 3 | "
         "peak sensor 4 |" + (" removed particles |" if removed else ""),
         "| --- | --- | --- | --- | --- | --- | --- | --- |" + (" --- |" if removed else ""),
         "| experiment | | " + f(w["measured_arrival"], ".2f") + f" | {plateau_median[0]} "
         f"({plateau_median[1]}-{plateau_median[2]}) | " +
         " | ".join(f"{v[0]} ({v[1]}-{v[2]})" for _k, v in sorted(peak_median.items())) + " |" +
         (" |" if removed else "")]
    for r in w["runs"]:
        fg = r["figures"]
        plateau = (f"{f(fg['plateau_mean'], '.2f')} ± {f(fg['plateau_std'], '.2f')}"
                   if fg.get("plateau_mean") is not None else "–")
        peaks = " | ".join(f(fg["peaks"].get(str(k), fg["peaks"].get(k)), ".2f") for k in (1, 2, 3, 4))
        L.append(f"| {r['method']} | {r['status']} | {f(fg['arrival'], '.2f')} | {plateau} | {peaks} |" +
                 (f" {r.get('removed', '–')} |" if removed else ""))
    return L


def _minutes(seconds):
    return f"{seconds / 60:.1f} min" if _ok(seconds) else "–"


def _reference_grid(d):
    """The reference mesh and its grid difference, from the header of the interFoam CSV a width run used."""
    grid = ""
    ref_csv = os.path.join(os.path.dirname(RESULTS), "..", d["reference"])
    if os.path.exists(ref_csv):
        with open(ref_csv) as fh:
            head = [line[1:].strip() for line in fh if line.startswith("#")]
        mesh = next((h for h in head if h.startswith("mesh:")), "")
        diff = next((k for k, h in enumerate(head) if h.startswith("grid difference")), None)
        if mesh:
            grid += " The reference's mesh: " + mesh[len("mesh: "):].split(",")[0] + "."
        if diff is not None and diff + 1 < len(head):
            grid += (" " + head[diff].rstrip(":").replace("grid difference", "Its grid difference") + ": "
                     + head[diff + 1] + " (in D0).")
    return grid


def _width_table(d):
    """bench/compare_width.py's rows: the width against the grid solution, and where the run measured it, the
    early contact width against Wagner's law."""
    wagner = any(_ok(r.get("contact_wagner_max_rel")) for r in d["runs"])
    L = ["| method | status | run time | width max (at t*) | width RMS | D/D0 at the end (interFoam) |"
         + (" contact / sqrt(8 t*), t* <= 0.1: mean, largest difference |" if wagner else ""),
         "| --- | --- | --- | --- | --- | --- |" + (" --- |" if wagner else "")]
    for r in d["runs"]:
        mx = (f"{100 * r['max_rel']:.1f} % ({r['max_rel_at']:.2f})" if _ok(r.get("max_rel")) else "–")
        rms = f"{100 * r['rms_rel']:.1f} %" if _ok(r.get("rms_rel")) else "–"
        end = (f"{r['final']:.2f} ({r['final_ref']:.2f})" if _ok(r.get("final")) else "–")
        row = f"| {r['method']} | {r['status']} | {_minutes(r.get('wall_seconds'))} | {mx} | {rms} | {end} |"
        if wagner:
            row += (f" {r['contact_wagner_mean_ratio']:.2f}, {100 * r['contact_wagner_max_rel']:.0f} % |"
                    if _ok(r.get("contact_wagner_max_rel")) else " – |")
        L.append(row)
    return L


def _tank_energy(docs):
    """The section from bench/tank_energy.py's last run, if there is one."""
    if not os.path.exists(TANK_ENERGY_JSON):
        return ["(not run: `bench/tank_energy.py`)"]
    d = _read_json(TANK_ENERGY_JSON)
    m = d["meta"]
    band = f"{d['band']:g} l0"
    names = d["regions"]
    L = [f"`{m['command']}` ({m['date']}, source tree {m['commit']}"
         + (f"; settings {', '.join(d['sets'])}" if d["sets"] else "") + "): the tank at rest, 1 ms steps, one "
         f"thread. Each fluid particle is counted in the region of the still tank that its position at the output "
         f"lies in: the contact line (within {band} of a side wall and of the free surface), the free surface "
         f"(within {band} of it, away from the side walls), the walls (within {band} of a side wall or the floor, "
         "below the surface band) and the interior. The bound is the issue's, 1e-4 of ρ g H² W / 2 (per metre "
         "in 2D; times the depth in 3D). Each cell gives the region's share of the kinetic energy and, in "
         "brackets, its share of the particles: a region with a larger share of the energy than of the particles "
         "is where the energy is made. The first, the middle and the last output of each run are shown; the json "
         "has every output.", "",
         "| tank | method | t (s) | KE | KE / bound | " + " | ".join(names) + " |",
         "| --- | --- | --- | --- | --- |" + " --- |" * len(names)]
    for r in d["runs"]:
        unit = "J/m" if r["tank"] == "2D" else "J"
        frames = r["frames"]
        for fr in [frames[k] for k in sorted({0, len(frames) // 2, len(frames) - 1})] if frames else []:
            cells = [f"{100 * e:.0f} % ({100 * n:.0f} %)" for e, n in zip(fr["energy_share"], fr["particle_share"])]
            L.append(f"| {r['tank']} | {r['method']} | {fr['time']:g} | {fr['ke']:.3g} {unit} | "
                     f"{fr['ke'] / r['bound']:.3g} | " + " | ".join(cells) + " |")
        if r["status"] != "completed":
            L.append(f"| {r['tank']} | {r['method']} | | {r['status']} | | " + " | ".join("" for _ in names) + " |")
    return L


def _splash(docs):
    """The fast 2D drop impact against its interFoam solution, from bench/compare_width.py droplet_splash."""
    if not os.path.exists(WIDTH_SPLASH_JSON):
        return ["(not run: `bench/compare_width.py droplet_splash`)"]
    d = _read_json(WIDTH_SPLASH_JSON)
    m = d["meta"]
    sets = f" with `--set {' '.join(d['sets'])}`" if d.get("sets") else ""
    L = [f"`{m['command']}` ({m['date']}, source tree {m['commit']}): `{d['scene']}`{sets} (D0 = 0.01 m at 2 m/s, "
         "Re = 200, from contact), against `" + d["reference"] + "`: OpenFOAM interFoam, 2D planar, half domain "
         "(`bench/openfoam/run_reference.py --case droplet_splash`; its header gives the mesh, the run time and the "
         "difference to the coarser mesh). D/D0: the extent of the largest connected body of fluid, spray left "
         "out, plus l0 (`DROPLET_WIDTH`), against the extent of the alpha = 0.5 contour of the largest liquid body. "
         f"Relative difference |D - D_ref| / D_ref over the outputs with t* in [{d['t_from']:g}, {d['t_to']:g}]; "
         "the issue's targets: the width within 5 % of the grid solution to t* = 3, and the contact width "
         "(`CONTACT_WIDTH`) for t* <= 0.1 against Wagner's 2D law sqrt(8 t*) (1 = Wagner; the geometric chord of "
         "the undeformed drop, 2 sqrt(t*), is 0.71 of it)." + _reference_grid(d), ""] + _width_table(d)
    # The grid solution's sheet stays joined to the drop; a particle sheet one or two spacings thick parts,
    # and the largest connected body then loses its tip: D/D0 drops below its running maximum.
    drops = []
    for r in d["runs"]:
        t, D = r.get("t_star") or [], r.get("D_over_D0") or []
        top = 0.0
        for k in range(len(t)):
            top = max(top, D[k])
            if D[k] < 0.9 * top:
                drops.append(f"{r['method']} at t* = {t[k]:.2f} ({top:.2f} to {D[k]:.2f})")
                break
    if drops:
        L += ["", "The width first falls by more than 10 % below its largest value so far, as the sheet's tip parts "
              "from the largest connected body (the grid solution's sheet stays joined): " + "; ".join(drops) + "."]
    img = os.path.join(docs, "img", "width_droplet_splash.png")
    if os.path.exists(img):
        L += ["", f"![drop splash width]({os.path.relpath(img, docs)})"]
    return L


def _three_d(docs):
    """The 3D scenes against their references, from bench/wall_pressure.py --dimension 3 and
    bench/compare_width.py droplet_impact_3d."""
    L = ["Both 3D scenes run through the same dimension-generic code as the 2D ones; in 3D the last axis, z, is "
         "vertical. Run times are wall times of one thread (`OMP_NUM_THREADS=1`) on the machine named at the top. "
         "The scenes' comments give the resolution each was chosen at and what was measured on the way; "
         "`tests/physics/dam_break_3d_test.cpp` runs the dam break coarse (l0 = H/10, to t* = 2.9) in ctest.", "",
         "### Dam break with wall pressure (Lobovsky et al. 2014), 3D", ""]
    if not os.path.exists(WALL_PRESSURE_3D_JSON):
        L.append("(not run: `bench/wall_pressure.py --dimension 3 --jobs 1`)")
    else:
        w = _read_json(WALL_PRESSURE_3D_JSON)
        from wall_pressure import PEAK_MEDIAN, PLATEAU, PLATEAU_MEDIAN  # noqa: E402 (bench/ is on the path)
        m = w["meta"]
        sets = f" with `--set {' '.join(w['sets'])}`" if w.get("sets") else ""
        l0 = next((r.get("spacing") for r in w["runs"] if r.get("spacing")), None)
        res = f", l0 = H/{0.3 / l0:.0f}" if l0 else ""
        L += [f"`{m['command']}` ({m['date']}, source tree {m['commit']}): `{w.get('scene')}`{sets}: the experiment's "
              "tank (1.61 m x 0.15 m x 0.6 m, open top) and column (0.6 m x 0.15 m x 0.3 m, H = 300 mm" + res + "), "
              "the probes on the downstream wall at mid-width (y = 0.075 m) at the sensors' heights. Figures as in "
              "the 2D section above.", "",
              "**Surge front.** The measured fronts in `tests/data` are for columns twice as high as wide (n² = 2: "
              "Koshizuka and Oka 1996, Nucl. Sci. Eng. 123, 421-434; Martin and Moyce 1952, Phil. Trans. R. Soc. A 244, "
              "312-324, two widths); this column is half as high as long "
              "(n² = H / L = 1/2). Two comparisons, neither like for like: (a) as the 2D dam break does, x / L "
              "against T = t sqrt(2 g / L), L = 0.6 m, which here equals t* = t sqrt(g / H); (b) in Martin and "
              "Moyce's variables, T = n t sqrt(g / L) = t sqrt(g H) / L, in which the shallow-water (Ritter) front "
              "of any column runs at dZ/dT = 2 (Ritter 1892, Z. Ver. Dtsch. Ing. 36, 947-954; for n² = 2 this is (a)). "
              "Measured points up to the far wall less "
              "one spacing; RMS and largest |Z_model - Z_measured|. Ritter: the largest lead of the model front "
              "over Ritter's ideal 1 + 2T in (b) (negative: behind it everywhere). The like-for-like figure is the "
              "flood's arrival at the downstream wall, measured by the pressure at sensor 1 (t* = "
              f"{f(w['measured_arrival'], '.2f')}): the model's front reaches the wall (x >= 1.61 m - l0) at the "
              "t* of the last column.", "",
              "| method | status | run time | (a) RMS, max | (b) RMS, max | points | lead over Ritter | front at the "
              "wall, t* |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for r in w["runs"]:
            fr = (r.get("figures") or {}).get("front") or {}
            lit, mm = fr.get("literal") or {}, fr.get("martin_moyce") or {}
            L.append(f"| {r['method']} | {r['status']} | {_minutes(r.get('wall_seconds'))} | "
                     f"{f(lit.get('rms'), '.3f')}, {f(lit.get('max_abs'), '.3f')} | "
                     f"{f(mm.get('rms'), '.3f')}, {f(mm.get('max_abs'), '.3f')} | {mm.get('points', '–')} | "
                     f"{f(fr.get('ritter_lead'), '.3f')} | {f(fr.get('t_star_wall'), '.2f')} |")
        L += ["", f"**Wall pressure.** Arrival: the first t* with p* > 0.1 at sensor 1; plateau: mean ± standard "
              f"deviation of p* at sensor 2 over t* in [{PLATEAU[0]}, {PLATEAU[1]}]; peaks: the largest p* at each "
              "sensor; removed: fluid particles that left the domain, through a wall (the scene's comment says "
              "how).", "",
              ] + _pressure_table(w, PLATEAU_MEDIAN, PEAK_MEDIAN, removed=True)
        img = os.path.join(docs, "img", "wall_pressure_3d.png")
        if os.path.exists(img):
            L += ["", f"![wall pressure, 3D]({os.path.relpath(img, docs)})"]
    L += ["", "### Drop impact (Fang et al. 2006), 3D", ""]
    if not os.path.exists(WIDTH_3D_JSON):
        L.append("(not run: `bench/compare_width.py droplet_impact_3d`)")
        return L
    d = _read_json(WIDTH_3D_JSON)
    m = d["meta"]
    grid = _reference_grid(d)
    L += [f"`{m['command']}` ({m['date']}, source tree {m['commit']}): `{d['scene']}`, the 2D scene's drop (Fang, "
          "Owens, Tacher and Parriaux 2006, J. Non-Newtonian Fluid Mech. 139, 68-84) as a sphere (D0 = 0.02 m, centre 0.04 m above a square plate, 1 m/s down, nu = 4e-3 m²/s, Re = 5, "
          "Fr = 2.26, to t* = t V / D0 = 7.5), against `" + d["reference"] + "`: OpenFOAM interFoam, axisymmetric "
          "(a 5° wedge about the drop's axis; `bench/openfoam/run_reference.py --case droplet_impact_3d`; its "
          "header gives the mesh, the run time and the difference to the coarser mesh). D/D0 is the width as in "
          "2D: the extent along x of the largest connected body of fluid, spray left out, plus l0 "
          "(`DROPLET_WIDTH`), against the interFoam spread diameter (the alpha = 0.5 contour's largest radius, "
          f"doubled). Relative difference |D - D_ref| / D_ref over the outputs with t* in [{d['t_from']:g}, "
          f"{d['t_to']:g}], as the 2D comparison (`bench/compare_width.py`)." + grid, "",
          ] + _width_table(d)
    # Where the largest connected body is narrower than the drop was at the start after it has spread: the liquid
    # has split into bodies further apart than the 1.5 l0 that links them (a viscous drop at Re = 5 does not).
    split = []
    for r in d["runs"]:
        t, D = r.get("t_star") or [], r.get("D_over_D0") or []
        spread = [k for k in range(len(t)) if D[k] > 1.2]
        if not spread:
            continue
        below = [t[k] for k in range(spread[0], len(t)) if D[k] < 1.0]
        if below:
            split.append(f"{r['method']} for t* in [{below[0]:.2f}, {below[-1]:.2f}] ({len(below)} outputs)")
    if split:
        L += ["", "After it has spread, the largest connected body is narrower than D0: the liquid has split into "
              "bodies more than the 1.5 l0 that links a body apart, and D/D0 measures one of them (the scene's "
              "comment says how the particles cluster): " + "; ".join(split) + "."]
    img = os.path.join(docs, "img", "width_droplet_impact_3d.png")
    if os.path.exists(img):
        L += ["", f"![drop width, 3D]({os.path.relpath(img, docs)})"]
    return L


def _sweep_table(data):
    rows = [r for r in data["runs"] if r.get("sweep")]
    if not rows:
        return ["(not run)"]
    L = ["| case | swept | " + " | ".join(METHODS) + " |", "| --- | --- |" + " --- |" * len(METHODS)]
    for case in dict.fromkeys(r["case"] for r in rows):
        cells = []
        kind = next(r["sweep"] for r in rows if r["case"] == case)
        for m in METHODS:
            rs = sorted((r for r in rows if r["case"] == case and r["method"] == m), key=lambda r: r["value"])
            if not rs:
                cells.append("–")
                continue
            # The largest step below which every step survived.
            ok = []
            for r in rs:
                if not r["survived"]:
                    break
                ok.append(r)
            best = f"**{ok[-1]['label']}**" if ok else "**none**"
            fails = [f"{r['label']}: {f(r['failure_time'], '.3g')} s ({r['failed_first']})" for r in rs if not r["survived"]]
            cells.append(best + ("; fails at " + ", ".join(fails) if fails else "; all survive"))
        what = "Courant number (max_dt = 1 s)" if kind == "courant" else "max_dt, 5,000 steps each"
        L.append(f"| {case} | {what} | " + " | ".join(cells) + " |")
    return L


def _noise_table(data):
    rows = [r for r in _main_rows(data) if r["case"] == "hydrostatic_long"]
    if not rows:
        return ["(not run)"]
    L = ["| method | verdict | pressure RMS error, mean | its std over time | max KE (J) | min pair distance (l0) |",
         "| --- | --- | --- | --- | --- | --- |"]
    for r in sorted(rows, key=lambda r: list(METHODS).index(r["method"])):
        L.append(f"| {r['method']} | {_cell(r)} | {f(r.get('pressure_rms_mean'))} | {f(r.get('pressure_rms_std'))} | "
                 f"{f(r.get('ke_max'))} | {f(r.get('min_pair_distance'), '.2f')} |")
    return L


def _plot_hydro(data, img):
    rows = [r for r in _main_rows(data) if r["case"] == "hydrostatic_long" and r.get("curves")]
    if not rows:
        return None
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4))
    for r in rows:
        c = r["curves"]
        a1.plot(c["time"], c["pressure_rms_error"], color=COLORS[r["method"]], label=r["method"], lw=1)
        ke = [max(k, 1e-12) for k in c["kinetic_energy"]]
        a2.semilogy(c["time"], ke, color=COLORS[r["method"]], label=r["method"], lw=1)
    a2.axhline(1e-3 * stress_cases.HYDRO_EP, color="k", ls="--", label="failure: 1e-3 of rho g H^2 W / 2")
    a1.set_xlabel("t (s)")
    a1.set_ylabel("RMS |p - rho g (H - y)| / (rho g H)")
    a2.set_xlabel("t (s)")
    a2.set_ylabel("kinetic energy (J per m)")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle("Hydrostatic tank held for 20,000 steps")
    fig.tight_layout()
    path = os.path.join(img, "stability_hydrostatic.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _plot_energy(data, img):
    rows = [r for r in _main_rows(data) if r["case"] in ("compressed_block", "rotating_patch", "rotating_patch_tension")
            and r.get("curves") and r["curves"].get("time")]
    if not rows:
        return None
    cases = list(dict.fromkeys(r["case"] for r in rows))
    fig, axes = plt.subplots(1, len(cases), figsize=(5 * len(cases), 4), squeeze=False)
    for ax, case in zip(axes[0], cases):
        for r in rows:
            if r["case"] == case:
                c = r["curves"]
                ax.semilogy(c["time"], [max(k, 1e-12) for k in c["kinetic_energy"]], color=COLORS[r["method"]],
                            label=r["method"], lw=1)
        ax.set_title(case, fontsize=9)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("kinetic energy (J per m)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(img, "stability_energy.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write(data, docs):
    img = os.path.join(docs, "img")
    os.makedirs(img, exist_ok=True)
    meta = data["meta"]
    main = _main_rows(data)
    L = ["# Validation: stability under stress", "",
         "Generated by `bench/stability.py`; do not edit by hand: rerun it. All methods ran side by side in one "
         "invocation.", "",
         f"- command: `{meta['command']}`; to reproduce: `/usr/bin/python3 bench/stability.py` from the repository "
         "root after building smps-run",
         f"- date {meta['date']}, source tree at run time {meta['commit']}, smps-run built {meta.get('binary_built', '?')}, {meta['cpu']}, {meta['cores']} cores, {meta['threads']} "
         f"thread(s), PPE solver {meta['solver']}; {meta['total_seconds'] / 60:.1f} min in all", ""]
    before = meta.get("merged_into")
    if before:
        # A case or a preset run alone (--merge): the other rows come from the earlier run named here.
        L += [f"- the rows of the cases and methods not named in that command come from `{before.get('command', '?')}`, "
              f"{before.get('date', '?')}, source {before.get('commit', '?')}; "
              f"{before.get('total_seconds', 0.0) / 60:.1f} min", ""]
    L += ["## What counts as unstable", "",
         "A run is unstable from the first output at which any of these holds (so the time to failure is known to "
         "one output interval; what smps-run detects itself is known to the step):", "",
         "1. **nan**: a non-finite position, velocity or pressure (smps-run stops: `status` `failed`), or a "
         "non-finite diagnostic.",
         f"2. **collapse**: two particles closer than {meta['pair_fraction']:g} l0 (`min_pair_distance`). At "
         "0.1 l0 the rational kernel re/r - 1 (re = 2.1 l0) is 20, while the whole lattice neighbourhood sums "
         "to n0 = 6.54: that one pair outweighs all other neighbours three times over, so the two particles "
         "act as one and the number-density PPE source at both is meaningless. It is also well clear of "
         f"ordinary close approach: the runs below that survive keep their closest pairs at "
         f"{f(_closest_surviving(data), '.2f')} l0 and above.",
         "3. **escape**: a particle out of the scene's domain (smps-run stops: `status` `failed`), or a fluid "
         "particle through a wall: its centre more than l0 / 2 beyond the wetted face, i.e. past the first row "
         "of wall particles (checked on CSV frames at every output).",
         "4. **energy**: kinetic energy above an allowance in a case that must not gain energy. The rotating "
         "patch is inviscid and without gravity, so its kinetic energy is conserved exactly: allowance 1.2 "
         "KE(0). A drop can gain at most g D0 / V² of KE(0) from gravity (2.5 % at 2 m/s, less when faster): "
         "allowance 1.2 KE(0). The hydrostatic tank starts at rest (KE(0) = 0, so a factor says nothing): "
         "allowance 10⁻³ of its potential energy ρ g H² W / 2, i.e. an RMS speed of sqrt(10⁻³ g H) = 0.07 m/s, "
         "3 % of the wave speed. The compressed block starts at rest with energy stored in its compression: "
         "no energy criterion.",
         "5. **blow-up**: smps-run stops because the step fell below `min_dt` (speeds without bound) or the "
         "pressure solve diverged.", "",
         "Runs stop at the first failure, except the 20,000-step hydrostatic tank, which runs to the end so that "
         "its pressure noise covers the whole period.", "",
         "## Time to failure", "",
         "| case | " + " | ".join(METHODS) + " |", "| --- |" + " --- |" * len(METHODS)]
    for case in dict.fromkeys(r["case"] for r in main):
        title = next(r["title"] for r in main if r["case"] == case)
        by = {r["method"]: r for r in main if r["case"] == case}
        L.append(f"| {title} | " + " | ".join(_cell(by.get(m)) for m in METHODS) + " |")
    L += ["", "### SMPS against standard MPS", ""] + _verdicts(data)
    L += ["", "## The compressed block: the compressible-stress instability", ""] + _compressible_stress(data)
    L += ["", "## Wall pressure against Lobovsky et al. 2014", ""] + _wall_pressure(docs)
    L += ["", "## Drop splash against interFoam, 2D", ""] + _splash(docs)
    L += ["", "## 3D", ""] + _three_d(docs)
    L += ["", "## Where the tank's kinetic energy is", ""] + _tank_energy(docs)
    L += ["", "## Hydrostatic tank held for 20,000 steps: pressure noise", "",
          f"Pressure error as in the benchmark (RMS over the fluid of |p - ρ g (H - y)| / (ρ g H)); mean and "
          f"standard deviation over the outputs from t = {meta['noise_from']:g} s (after the start-up from p = 0) "
          "to the end.", ""]
    L += _noise_table(data) + [""]
    p = _plot_hydro(data, img)
    if p:
        L += [f"![hydrostatic noise]({os.path.relpath(p, docs)})", ""]
    L += ["## Larger time steps", "",
          "Each case rerun with larger steps; the bold value is the largest with every smaller one surviving too, "
          "followed by the time to failure at each value that fails. The Courant sweeps lift "
          "`max_dt` to 1 s so that the Courant limit sets the step; the tank at rest has no velocity for a Courant "
          "limit to act on, so there `max_dt` itself is swept (5,000 steps per run). The droplet sweep runs to "
          "t* = 1, the compressed block to 0.5 s.", ""]
    L += _sweep_table(data) + [""]
    p = _plot_energy(data, img)
    if p:
        L += ["## Kinetic energy histories", "", f"![energy]({os.path.relpath(p, docs)})", ""]
    with open(os.path.join(docs, "VALIDATION.md"), "w") as fh:
        fh.write("\n".join(L).rstrip() + "\n")
