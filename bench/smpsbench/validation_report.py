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
    return f"{f(t, '.4g')} s{extra}: {r['failed_first']} ({r['steps']} steps run{idle}{then})"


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


WALL_PRESSURE_JSON = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "results",
                                  "wall_pressure.json")


def _wall_pressure(docs):
    """The section from bench/wall_pressure.py's last run, if there is one."""
    if not os.path.exists(WALL_PRESSURE_JSON):
        return ["(not run: `bench/wall_pressure.py`)"]
    import json
    with open(WALL_PRESSURE_JSON) as fh:
        w = json.load(fh)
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
         "| method | status | arrival t* | plateau p* (sensor 2) | peak sensor 1 | peak sensor 2 | peak sensor 3 | "
         "peak sensor 4 |", "| --- | --- | --- | --- | --- | --- | --- | --- |",
         "| experiment | | " + f(w["measured_arrival"], ".2f") + f" | {PLATEAU_MEDIAN[0]} "
         f"({PLATEAU_MEDIAN[1]}-{PLATEAU_MEDIAN[2]}) | " +
         " | ".join(f"{v[0]} ({v[1]}-{v[2]})" for _k, v in sorted(PEAK_MEDIAN.items())) + " |"]
    for r in w["runs"]:
        fg = r["figures"]
        plateau = (f"{f(fg['plateau_mean'], '.2f')} ± {f(fg['plateau_std'], '.2f')}"
                   if fg.get("plateau_mean") is not None else "–")
        peaks = " | ".join(f(fg["peaks"].get(str(k), fg["peaks"].get(k)), ".2f") for k in (1, 2, 3, 4))
        L.append(f"| {r['method']} | {r['status']} | {f(fg['arrival'], '.2f')} | {plateau} | {peaks} |")
    img = os.path.join(docs, "img", "wall_pressure.png")
    if os.path.exists(img):
        L += ["", f"![wall pressure]({os.path.relpath(img, docs)})"]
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
         f"thread(s), PPE solver {meta['solver']}; {meta['total_seconds'] / 60:.1f} min in all", "",
         "## What counts as unstable", "",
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
