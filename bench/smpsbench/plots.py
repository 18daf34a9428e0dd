"""The benchmark's PNG plots, drawn from results.json alone."""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import references as ref  # noqa: E402
from .methods import COLORS, METHODS  # noqa: E402

SOLVER_STYLE = {"PCG": "-", "CHOLMOD": "--", "AMG_PCG": ":"}
MARKERS = ["o", "s", "^", "D"]


def _ok(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def _runs(data, case, solver=None, method=None):
    return [r for r in data["runs"] if r["case"] == case and (solver is None or r["solver"] == solver)
            and (method is None or r["method"] == method)]


def _finest(data, case, solver="PCG"):
    rs = _runs(data, case, solver)
    return min(r["spacing"] for r in rs) if rs else None


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def frontier(data, case, outdir):
    rs = _runs(data, case)
    if not rs:
        return None
    fig, ax = plt.subplots(figsize=(6, 4.2))
    drawn = False
    for m in METHODS:
        for sv in ("PCG", "CHOLMOD"):
            pts = sorted((r["wall_seconds"], r["error"], r["resolution"]) for r in rs
                         if r["method"] == m and r["solver"] == sv and _ok(r.get("error")) and _ok(r["wall_seconds"])
                         and r["error"] > 0)
            if not pts:
                continue
            x, y, lab = zip(*pts)
            ax.plot(x, y, SOLVER_STYLE[sv], marker="o", color=COLORS[m], label=f"{m} ({sv})")
            for xi, yi, li in zip(x, y, lab):
                ax.annotate(li, (xi, yi), fontsize=6, xytext=(3, 3), textcoords="offset points")
            drawn = True
    if not drawn:
        plt.close(fig)
        return None
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time (s, 1 thread)")
    ax.set_ylabel("error")
    ax.set_title(f"{case}: error against run time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    return _save(fig, os.path.join(outdir, f"frontier_{case}.png"))


def convergence(data, outdir):
    cases = sorted({r["case"] for r in data["runs"]})
    # Errors at round-off (the free fall) have no order to show.
    cases = [c for c in cases if any(_ok(r.get("error")) and r["error"] > 1e-10 for r in _runs(data, c, "PCG"))]
    if not cases:
        return None
    n = len(cases)
    cols = min(n, 3)
    rows = int(math.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.3 * cols, 3.6 * rows), squeeze=False)
    for ax, case in zip(axes.flat, cases):
        for m in METHODS:
            pts = sorted((r["spacing"], r["error"]) for r in _runs(data, case, "PCG", m)
                         if _ok(r.get("error")) and r["error"] > 0)
            if not pts:
                continue
            h, e = map(np.array, zip(*pts))
            order = ref.observed_order(h, e)
            ax.loglog(h, e, "o-", color=COLORS[m], label=f"{m}: order {order:.2f}" if _ok(order) else m)
        ax.set_title(case, fontsize=9)
        ax.set_xlabel("l0 (m)")
        ax.set_ylabel("error")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle("Observed order of convergence (PCG runs; slope of log error against log l0)", fontsize=10)
    return _save(fig, os.path.join(outdir, "convergence.png"))


def paper_drop(data, outdir):
    """The paper's drop impact: width and contact width against the interFoam solution, every resolution."""
    case = "droplet_impact"
    if not _runs(data, case):
        return None
    rt, rD = ref.droplet_impact_interfoam()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    a1.plot(rt, rD, "k-", lw=2, label="interFoam D0/80")
    for m in METHODS:
        for k, r in enumerate(sorted(_runs(data, case, "PCG", m), key=lambda r: -r["spacing"])):
            c = r["curves"]
            if not c.get("time"):
                continue
            alpha = 0.4 + 0.3 * k
            lab = f"{m} {r['resolution']}" + ("" if r["status"] == "completed" else f" ({r['status']})")
            a1.plot(c["time"], c["D_over_D0"], style_of(m), color=COLORS[m], alpha=alpha, label=lab)
            t, D = np.array(c["time"]), np.array(c["D_over_D0"])
            w = t >= 0.005
            a2.plot(t[w], 100 * (D[w] - np.interp(t[w], rt, rD)) / np.interp(t[w], rt, rD), style_of(m),
                    color=COLORS[m], alpha=alpha, label=lab)
    a2.axhspan(-3, 3, color="0.85", zorder=0, label="3 % of the grid solution")
    a1.set_title("width of the liquid, spray left out")
    a1.set_xlabel("t (s)")
    a1.set_ylabel("D / D0")
    a2.set_title("difference to interFoam D0/80")
    a2.set_xlabel("t (s)")
    a2.set_ylabel("(D - D_ref) / D_ref (%)")
    for a in (a1, a2):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=6)
    return _save(fig, os.path.join(outdir, "droplet_impact_width.png"))


def style_of(method):
    return "-" if method in ("MPS", "SMPS", "SMPS_PLUS") else "--"


def droplet(data, outdir):
    case = "droplet_splash"
    fine = _finest(data, case)
    if fine is None:
        return None
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(14, 4.2))
    for m in METHODS:
        for r in _runs(data, case, "PCG", m):
            c = r["curves"]
            if r["spacing"] == fine and c.get("t_star"):
                a1.plot(c["t_star"], c["D_over_D0"], color=COLORS[m], label=f"{m} {r['resolution']}"
                        + ("" if r["status"] == "completed" else f" ({r['status']})"))
                a2.plot(c["t_star"], c["contact_over_D0"], color=COLORS[m], label=m)
    t = np.linspace(0, 1, 200)
    a2.plot(t, ref.contact_width_early(t), "k--", label="geometric chord 2 sqrt(t* - t*^2)")
    a2.plot(t, 2 * math.sqrt(2) * np.sqrt(t), "k:", label="Wagner (2D): 2 sqrt(2 t*)")
    for k, r in enumerate(sorted(_runs(data, case, "PCG", "SMPS"), key=lambda r: -r["spacing"])):
        c = r["curves"]
        if c.get("t_star"):
            a3.plot(c["t_star"], c["D_over_D0"], color=COLORS["SMPS"], alpha=0.35 + 0.3 * k, label=f"SMPS {r['resolution']}")
    for k, r in enumerate(sorted(_runs(data, case, "PCG", "MPS"), key=lambda r: -r["spacing"])):
        c = r["curves"]
        if c.get("t_star"):
            a3.plot(c["t_star"], c["D_over_D0"], "--", color=COLORS["MPS"], alpha=0.35 + 0.3 * k, label=f"MPS {r['resolution']}")
    a1.set_title("spreading width, finest resolution")
    a1.set_xlabel("t V / D0")
    a1.set_ylabel("D / D0")
    a2.set_title("contact width against the early-time laws")
    a2.set_xlabel("t V / D0")
    a2.set_ylabel("contact width / D0")
    a2.set_xlim(0, 0.5)
    a2.set_ylim(0, 3)
    a3.set_title("refinement")
    a3.set_xlabel("t V / D0")
    a3.set_ylabel("D / D0")
    for a in (a1, a2, a3):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=6)
    return _save(fig, os.path.join(outdir, "droplet_width.png"))


def dam_front(data, outdir):
    case = "dam_break"
    fine = _finest(data, case)
    if fine is None:
        return None
    fig, ax = plt.subplots(figsize=(6, 4.2))
    T, Z = ref.dambreak_koshizuka_oka()
    ax.plot(T, Z, "ks", label="Koshizuka & Oka 1996 (exp.)")
    for k, (w, (Tm, Zm)) in enumerate(ref.dambreak_martin_moyce().items()):
        keep = Zm < 4.5
        ax.plot(Tm[keep], Zm[keep], "k" + ["^", "v"][k % 2], mfc="none", label=f"Martin & Moyce 1952, a = {w:g} in")
    Tf, Zf = ref.dambreak_interfoam()
    ax.plot(Tf, Zf, "k--", lw=1.2, label="interFoam, no gate (bench/reference)")
    for m in METHODS:
        for r in _runs(data, case, "PCG", m):
            c = r["curves"]
            if r["spacing"] == fine and c.get("T_front"):
                ax.plot(c["T_front"], c["front_over_L"], color=COLORS[m],
                        label=f"{m} {r['resolution']}" + ("" if r["status"] == "completed" else f" ({r['status']})"))
    ax.set_xlabel("T = t sqrt(2 g / L)")
    ax.set_ylabel("z / L")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(0.8, 4.2)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Dam break: surge front")
    return _save(fig, os.path.join(outdir, "dam_break_front.png"))


def ellipse(data, outdir):
    case = "elliptic_drop"
    fine = _finest(data, case)
    if fine is None:
        return None
    fig, ax = plt.subplots(figsize=(6, 4.2))
    t = np.linspace(0, 0.0076, 100)
    ax.plot(t * 1e3, ref.ellipse_semi_axis_b(t), "k-", lw=2, label="exact (ODE)")
    for m in METHODS:
        for r in _runs(data, case, "PCG", m):
            c = r["curves"]
            if r["spacing"] == fine and c.get("time"):
                ax.plot(np.array(c["time"]) * 1e3, c["semi_axis_y"], "o--", ms=3, color=COLORS[m],
                        label=f"{m} {r['resolution']}")
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("semi-axis b (m)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Elliptical drop: semi-axis along y")
    return _save(fig, os.path.join(outdir, "elliptic_drop_axis.png"))


def scaling(data, outdir):
    rows = [r for r in data.get("scaling", []) if _ok(r.get("us_per_particle_step")) and r["status"] == "completed"]
    if not rows:
        return None
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for dim in (2, 3):
        for m in ("MPS", "SMPS"):
            for sv in ("AMG_PCG", "PCG", "CHOLMOD"):
                for threads, marker in ((1, "o"), (2, "s")):
                    pts = sorted((r["fluid"] + r["wall"], r["us_per_particle_step"]) for r in rows
                                 if r["method"] == m and r["solver"] == sv and r.get("threads", 1) == threads
                                 and r.get("dimension", 2) == dim)
                    if pts:
                        x, y = zip(*pts)
                        # 3D: open markers
                        ax.loglog(x, y, SOLVER_STYLE[sv], marker=marker, color=COLORS[m],
                                  markerfacecolor=COLORS[m] if dim == 2 else "none",
                                  label=f"{dim}D {m} ({sv}, {threads} thread{'s' if threads > 1 else ''})")
    ax.set_xlabel("fluid + wall particles")
    ax.set_ylabel("us per particle-step")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Hydrostatic tank: cost per particle-step against size")
    return _save(fig, os.path.join(outdir, "scaling.png"))


def make_all(data, outdir):
    os.makedirs(outdir, exist_ok=True)
    images = {}
    for case in sorted({r["case"] for r in data["runs"]}):
        p = frontier(data, case, outdir)
        if p:
            images[f"frontier_{case}"] = p
    for name, fn in (("convergence", convergence), ("paper_drop", paper_drop), ("droplet", droplet),
                     ("dam_front", dam_front),
                     ("ellipse", ellipse), ("scaling", scaling)):
        p = fn(data, outdir)
        if p:
            images[name] = p
    return images
