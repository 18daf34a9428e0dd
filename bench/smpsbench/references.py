"""Reference solutions: exact curves and the measured dam-break front."""

import math
import os

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(REPO, "tests", "data")


def _ellipse_states(times, R, A0, h):
    """Monaghan's elliptical drop: (a, A) at each time, from
    dA/dt = A^2 (a^4 - R^4) / (a^4 + R^4), da/dt = -a A, a(0) = R, A(0) = A0,
    integrated by RK4 with steps of at most h (A h <= 2e-4: the RK4 error is far below round-off in b)."""
    R4 = R**4

    def f(a, A):
        a4 = a**4
        return -a * A, A * A * (a4 - R4) / (a4 + R4)

    times = np.asarray(times, dtype=float)
    a_out, A_out = np.empty_like(times), np.empty_like(times)
    a, A, t = R, A0, 0.0
    for k in np.argsort(times, kind="stable"):
        target = times[k]
        n = int(math.ceil((target - t) / h - 1e-9))
        dt = (target - t) / n if n > 0 else 0.0
        for _ in range(n):
            k1a, k1A = f(a, A)
            k2a, k2A = f(a + 0.5 * dt * k1a, A + 0.5 * dt * k1A)
            k3a, k3A = f(a + 0.5 * dt * k2a, A + 0.5 * dt * k2A)
            k4a, k4A = f(a + dt * k3a, A + dt * k3A)
            a += dt / 6.0 * (k1a + 2 * k2a + 2 * k3a + k4a)
            A += dt / 6.0 * (k1A + 2 * k2A + 2 * k3A + k4A)
        t = max(t, target)
        a_out[k], A_out[k] = a, A
    return a_out, A_out


def ellipse_semi_axis_b(times, R=1.0, A0=100.0, h=1e-6):
    """Monaghan's elliptical drop: b(t) = R^2 / a(t)."""
    a, _ = _ellipse_states(times, R, A0, h)
    return R * R / a


def ellipse_centre_pressure(times, rho=1000.0, R=1.0, A0=100.0, h=1e-6):
    """Monaghan's elliptical drop: the pressure at its centre, rho a^2 (A^2 - dA/dt) / 2."""
    a, A = _ellipse_states(times, R, A0, h)
    dA = A * A * (a**4 - R**4) / (a**4 + R**4)
    return 0.5 * rho * a * a * (A * A - dA)


def _read_csv_rows(path):
    rows = []
    header = None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if header is None:
                header = line.split(",")
                continue
            rows.append([float(v) for v in line.split(",")])
    return header, np.array(rows)


REFERENCE = os.path.join(REPO, "bench", "reference")


def droplet_impact_interfoam():
    """(t, D/D0): the width of the paper's drop impact from OpenFOAM interFoam on the finest mesh (D0/80); the
    file's header gives the solver, mesh, time-step control and the grid difference to D0/40."""
    header, a = _read_csv_rows(os.path.join(REFERENCE, "droplet_impact_interfoam.csv"))
    return a[:, header.index("time")], a[:, header.index("width_over_D0")]


def droplet_impact_interfoam_mesh(cells_per_d0):
    """(t*, width, contact) in D0 of the paper's drop from interFoam on the mesh of D0/cells_per_d0 (40 or 80)."""
    header, a = _read_csv_rows(os.path.join(REFERENCE, f"droplet_impact_interfoam_d{cells_per_d0}.csv"))
    return a[:, header.index("t_star")], a[:, header.index("width_over_D0")], a[:, header.index("contact_over_D0")]


def dambreak_interfoam():
    """(T, Z): the dam break's surge front z/L against T = t sqrt(2 g / L) from OpenFOAM interFoam on the finest
    mesh (bench/openfoam/dam_break_reference.py), released without a gate as the scene is; the file's header
    gives the solver, mesh and the grid difference."""
    header, a = _read_csv_rows(os.path.join(REFERENCE, "dam_break_interfoam.csv"))
    return a[:, header.index("T")], a[:, header.index("front_over_L")]


def dambreak_koshizuka_oka():
    """(T, Z): surge front z/L against T = t sqrt(2 g / L), Koshizuka and Oka (1996)."""
    header, a = _read_csv_rows(os.path.join(DATA, "dambreak_koshizuka_oka_1996_front.csv"))
    return a[:, header.index("T")], a[:, header.index("Z")]


def dambreak_martin_moyce():
    """{a_in: (T, Z)} for each column width of Martin and Moyce (1952), n^2 = 2."""
    header, a = _read_csv_rows(os.path.join(DATA, "dambreak_martin_moyce_1952.csv"))
    series = {}
    for width in sorted(set(a[:, 0])):
        m = a[:, 0] == width
        series[width] = (a[m, header.index("T")], a[m, header.index("Z")])
    return series


def dambreak_band_excess(T, Z, t_max=3.0):
    """How far a computed front (T, Z) lies outside the band that the measured fronts (Koshizuka-Oka and both
    Martin-Moyce columns, each below the far wall, z/L < 3.9) span, for T <= t_max where a measured front
    exists: at each T, (Z / top - 1) above the band, (1 - Z / bottom) below it, 0 inside. Returns (largest,
    the T where it is largest)."""
    sets = [dambreak_koshizuka_oka()] + list(dambreak_martin_moyce().values())
    grid = np.linspace(0.0, t_max, 301)
    band = np.array([np.interp(grid, Tm[Zm < 3.9], Zm[Zm < 3.9], left=np.nan, right=np.nan) for Tm, Zm in sets])
    covered = ~np.all(np.isnan(band), axis=0)
    grid, band = grid[covered], band[:, covered]
    lo, hi = np.nanmin(band, axis=0), np.nanmax(band, axis=0)
    z = np.interp(grid, T, Z)
    excess = np.where(z > hi, z / hi - 1.0, np.where(z < lo, 1.0 - z / lo, 0.0))
    k = int(np.argmax(excess))
    return float(excess[k]), float(grid[k])


def contact_width_early(t_star):
    """Early-time contact width of a cylinder (2D drop) touching a plane.

    A circle of radius R = D0/2 moving down at V has, after a time t, sunk
    h = V t into the plane; the chord it cuts there has half-width
    r = sqrt(2 R h - h^2) ~ sqrt(2 R V t) = sqrt(D0 V t) for h << R.
    Contact width / D0 = 2 r / D0 = 2 sqrt(t V / D0) = 2 sqrt(t*)
    (the full chord, 2 sqrt(t* - t*^2), is what is plotted; the two differ
    by under 5 % for t* < 0.1)."""
    t_star = np.asarray(t_star, dtype=float)
    return 2.0 * np.sqrt(np.clip(t_star - t_star**2, 0.0, None))


def free_fall_velocity(t, g=9.81):
    """A block falling freely in uniform gravity: every particle has v = -g t, and p = 0."""
    return -g * np.asarray(t, dtype=float)


def hydrostatic_pressure(y, H, rho=1000.0, g=9.81):
    return rho * g * (H - np.asarray(y, dtype=float))


def observed_order(h, e):
    """Least-squares slope of log e against log h over the finite positive errors."""
    h = np.asarray(h, dtype=float)
    e = np.asarray(e, dtype=float)
    m = np.isfinite(e) & (e > 0) & np.isfinite(h)
    if m.sum() < 2:
        return float("nan")
    return float(np.polyfit(np.log(h[m]), np.log(e[m]), 1)[0])


def mps_basic_figures():
    """MPS-Basic (public C++ MPS code), 2 threads, on this kind of machine."""
    return {
        "dam_break": {"particles": 627, "us_per_particle_step": 2.0, "ppe_share": None},
        "hydrostatic": {"particles": 1752, "us_per_particle_step": 5.3, "ppe_share": 0.60},
    }
