#!/usr/bin/python3
"""Grid-solver reference for the drop-impact scenes, from OpenFOAM interFoam.

For each case and mesh this writes an interFoam case from the templates in
bench/openfoam/templates, meshes it with blockMesh, writes the drop into the
initial fields, runs interFoam serially (under nice), reads the liquid
fraction alpha.water of every output time and measures

  width    full width of the liquid body (the alpha = 0.5 contour), from
           the half domain by doubling (in the axisymmetric case: the
           spread diameter, twice the largest radius);
  contact  full wetted width: the same, in the two cell rows on the plate;
  height   top of the liquid body above the plate.

Spray is left out: only the connected liquid region (alpha >= 0.5, cells
joined through edges or corners) holding the most liquid is measured.

The 2D scenes (droplet_impact, droplet_splash) are planar: half of the plane,
one cell thick. droplet_impact_3d, the sphere of scenes/droplet_impact_3d.pbtxt,
is axisymmetric, the way OpenFOAM runs axisymmetric cases: the same half
plane (r, y) swept by extrudeMesh into a wedge of WEDGE_ANGLE degrees about
the drop's vertical axis (templates_axisymmetric/ overlays the planar
templates), the cells rings about the axis, every volume weighted by r.

It writes bench/reference/<case>_interfoam_d<N>.csv for each mesh (N cells
across D0) and bench/reference/<case>_interfoam.csv, the finest mesh, with the
grid difference between the two meshes in its header.

OpenFOAM is a bench tool, not a build or test dependency. On Debian:
    apt-get install -y openfoam        (as root; version 1912 on bookworm)

Usage:
    bench/openfoam/run_reference.py                     # every case, both meshes
    bench/openfoam/run_reference.py --case droplet_impact --mesh 40
    bench/openfoam/run_reference.py --case droplet_impact_3d   # axisymmetric
    bench/openfoam/run_reference.py --post-only         # re-measure existing runs
"""

import argparse
import datetime
import gzip
import os
import re
import resource
import shlex
import shutil
import subprocess
import sys
import time
from collections import deque
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
TEMPLATES = HERE / "templates"
# Files of the axisymmetric (wedge) cases that differ from the planar ones.
TEMPLATES_AXISYMMETRIC = HERE / "templates_axisymmetric"
WEDGE_ANGLE = 5  # degrees, half on each side of the x-y plane
REFERENCE = REPO / "bench" / "reference"

RHO_WATER = 1000.0
RHO_AIR = 1.0

# Lengths in m, times in s. 'center_y' is the drop centre's height above the
# plate at t = 0, 'velocity' its downward speed at t = 0, and also the speed
# in t* = t V / D0. Domains are half domains, x in [0, lx], y in [0, ly]; in
# an axisymmetric case x is the distance r from the drop's axis.
CASES = {
    "droplet_impact": dict(
        title="Viscous drop falling onto a plate (Re = 5, Fr = 2.26)",
        diameter=0.02,
        velocity=1.0,
        nu=4e-3,
        center_y=0.04,
        lx=0.045,
        ly=0.055,
        end_time=0.15,
        outer_correctors=5,
        write_interval=0.001,
        meshes=(40, 80),
    ),
    "droplet_splash": dict(
        title="Inertial drop impact from contact (Re = 200)",
        diameter=0.01,
        velocity=2.0,
        nu=1e-4,
        center_y=0.005,
        lx=0.04,
        ly=0.02,
        end_time=0.015,
        outer_correctors=1,
        write_interval=5e-5,
        meshes=(50, 100),
    ),
}
# The same drop as a sphere (scenes/droplet_impact_3d.pbtxt), axisymmetric.
# The spread is smaller than the planar drop's (the volume goes into a
# disc), so the planar case's domain leaves more room.
CASES["droplet_impact_3d"] = dict(
    CASES["droplet_impact"],
    title="Viscous sphere falling onto a plate, axisymmetric (Re = 5, Fr = 2.26)",
    axisymmetric=True,
    meshes=(20, 40),
)

MAX_CO = 0.25
MAX_ALPHA_CO = 0.25


def fail(message):
    sys.stderr.write("run_reference.py: " + message + "\n")
    sys.exit(1)


def find_openfoam():
    """Returns the OpenFOAM bashrc to source, or stops with how to install it."""
    candidates = []
    if os.environ.get("WM_PROJECT_DIR"):
        candidates.append(Path(os.environ["WM_PROJECT_DIR"]) / "etc" / "bashrc")
    candidates += [Path("/usr/share/openfoam/etc/bashrc")]
    candidates += sorted(Path("/usr/lib").glob("openfoam/openfoam*/etc/bashrc"))
    candidates += sorted(Path("/opt").glob("openfoam*/etc/bashrc"))
    for bashrc in candidates:
        if bashrc.is_file():
            return bashrc
    fail(
        "OpenFOAM (interFoam) was not found. It is a bench tool, not a build "
        "dependency; on Debian install it as root with\n"
        "    apt-get install -y openfoam\n"
        "(Debian bookworm ships OpenFOAM v1912) and run this script again."
    )


def foam(bashrc, case_dir, command, log_name):
    """Runs an OpenFOAM command in case_dir with its environment; returns
    (wall seconds, CPU seconds of the child processes)."""
    script = "source {} >/dev/null 2>&1; cd {} && {} > {} 2>&1".format(
        shlex.quote(str(bashrc)), shlex.quote(str(case_dir)), command, log_name
    )
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.time()
    result = subprocess.run(["bash", "-c", script])
    wall = time.time() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if result.returncode != 0:
        log = Path(case_dir) / log_name
        tail = log.read_text(errors="replace").splitlines()[-30:] if log.exists() else []
        fail("'{}' failed in {}:\n{}".format(command, case_dir, "\n".join(tail)))
    return wall, cpu


def foam_version(bashrc):
    out = subprocess.run(
        ["bash", "-c", "source {} >/dev/null 2>&1; echo $WM_PROJECT_VERSION".format(
            shlex.quote(str(bashrc)))],
        capture_output=True, text=True,
    ).stdout.strip()
    package = subprocess.run(
        ["dpkg-query", "-W", "-f", "${Version}", "openfoam"],
        capture_output=True, text=True,
    )
    version = "OpenFOAM " + (out or "unknown")
    if package.returncode == 0 and package.stdout:
        version += " (Debian package openfoam " + package.stdout.strip() + ")"
    return version


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return "{} ({} cores)".format(line.split(":", 1)[1].strip(), os.cpu_count())
    except OSError:
        pass
    return os.uname().machine


# --------------------------------------------------------------------------
# Case set-up


def mesh_numbers(case, cells_per_d0):
    dx = case["diameter"] / cells_per_d0
    nx = int(round(case["lx"] / dx))
    ny = int(round(case["ly"] / dx))
    return dx, nx, ny


def render(template, values):
    text = template.read_text()
    for key, value in values.items():
        text = text.replace("@" + key + "@", str(value))
    left = re.findall(r"@[A-Z_]+@", text)
    if left:
        fail("unfilled {} in {}".format(", ".join(sorted(set(left))), template))
    return text


def case_templates(case, overlay=None):
    """{path relative to the case: template}: the planar templates, and an
    overlay's files (the axisymmetric case's by default for such a case) in
    their place or added."""
    files = {t.relative_to(TEMPLATES): t for t in sorted(TEMPLATES.rglob("*")) if t.is_file()}
    if overlay is None and case.get("axisymmetric"):
        overlay = TEMPLATES_AXISYMMETRIC
    if overlay is not None:
        for t in sorted(overlay.rglob("*")):
            if t.is_file():
                files[t.relative_to(overlay)] = t
    return files


def write_templates(files, values, case_dir):
    """Renders each template into a fresh case_dir (the velocity field's
    INTERNAL_FIELD as a zero vector, every other one as zero)."""
    if case_dir.exists():
        shutil.rmtree(case_dir)
    for relative, template in files.items():
        target = case_dir / relative
        target.parent.mkdir(parents=True, exist_ok=True)
        v = dict(values, INTERNAL_FIELD="uniform (0 0 0)" if template.name == "U" else "uniform 0")
        target.write_text(render(template, v))


def remove_cell_centres(case_dir):
    """The cell-centre fields that writeCellCentres left in 0/, read once."""
    for name in ("C", "Cx", "Cy", "Cz", "C.gz", "Cx.gz", "Cy.gz", "Cz.gz"):
        path = case_dir / "0" / name
        if path.exists():
            path.unlink()


def write_case(case, cells_per_d0, case_dir):
    dx, nx, ny = mesh_numbers(case, cells_per_d0)
    values = dict(
        LX=repr(nx * dx),
        LY=repr(ny * dx),
        DZ=repr(dx),
        NX=nx,
        NY=ny,
        END_TIME=repr(case["end_time"]),
        WRITE_INTERVAL=repr(case["write_interval"]),
        DELTA_T=repr(1e-3 * dx / case["velocity"]),
        MAX_CO=MAX_CO,
        MAX_ALPHA_CO=MAX_ALPHA_CO,
        MAX_DELTA_T=repr(case["write_interval"]),
        NU_WATER=repr(case["nu"]),
        N_OUTER=case["outer_correctors"],
        WEDGE_ANGLE=WEDGE_ANGLE,
    )
    write_templates(case_templates(case), values, case_dir)
    return dx, nx, ny


def circle_fraction(xc, yc, dx, cx, cy, radius, samples=20):
    """Area fraction of the disc (cx, cy, radius) in square cells of side dx
    centred at (xc, yc), by sampling the cells that the circle cuts."""
    return _fraction(xc, yc, dx, cx, cy, radius, samples, axisymmetric=False)


def sphere_fraction(rc, yc, dx, cy, radius, samples=20):
    """Volume fraction of the sphere (centre on the axis at height cy) in the
    ring-shaped cells of an axisymmetric mesh, of square section dx at
    (rc, yc): the section's points sampled as in circle_fraction, each
    weighted by its distance r from the axis (a ring's volume is 2 pi r dA)."""
    return _fraction(rc, yc, dx, 0.0, cy, radius, samples, axisymmetric=True)


def _fraction(xc, yc, dx, cx, cy, radius, samples, axisymmetric):
    r = np.hypot(xc - cx, yc - cy)
    frac = np.where(r < radius, 1.0, 0.0)
    cut = np.abs(r - radius) < 0.75 * dx
    offsets = (np.arange(samples) + 0.5) / samples - 0.5
    ox, oy = np.meshgrid(offsets * dx, offsets * dx)
    ox, oy = ox.ravel(), oy.ravel()
    for k in np.nonzero(cut)[0]:
        xs = xc[k] + ox
        inside = np.hypot(xs - cx, yc[k] + oy - cy) < radius
        frac[k] = (inside * xs).sum() / xs.sum() if axisymmetric else inside.mean()
    return frac


def cell_weights(case, dx, nx, ny):
    """Volume of each grid cell (ny x nx) up to a common factor: dx^2 per unit
    depth in a planar case, 2 pi r dx^2 for the ring at r = (i + 1/2) dx in an
    axisymmetric one (the full ring, not the wedge)."""
    if not case.get("axisymmetric"):
        return np.full((ny, nx), dx * dx)
    r = (np.arange(nx) + 0.5) * dx
    return np.tile(2.0 * np.pi * r * dx * dx, (ny, 1))


def field_text(header_template, values, kind):
    if kind == "scalar":
        body = "\n".join("%.10g" % v for v in values)
        field = "nonuniform List<scalar>\n%d\n(\n%s\n)\n" % (len(values), body)
    else:
        body = "\n".join("(%.10g %.10g %.10g)" % tuple(v) for v in values)
        field = "nonuniform List<vector>\n%d\n(\n%s\n)\n" % (len(values), body)
    return header_template.replace("@INTERNAL_FIELD@", field)


def initialise_drop(case, case_dir, dx):
    """Writes the drop into 0/alpha.water and 0/U, by the cell centres that
    OpenFOAM itself reports (axisymmetric: by the cells' (r, y) squares,
    whose centroids OpenFOAM puts off centre, weighted by r)."""
    centres = read_cell_centres(case_dir)
    xc, yc = centres[:, 0], centres[:, 1]
    radius = 0.5 * case["diameter"]
    if case.get("axisymmetric"):
        index = np.load(case_dir / "cellIndex.npy")
        alpha = sphere_fraction((index[:, 0] + 0.5) * dx, (index[:, 1] + 0.5) * dx, dx, case["center_y"], radius)
    else:
        alpha = circle_fraction(xc, yc, dx, 0.0, case["center_y"], radius)
    templates = case_templates(case)
    # Mass-weighted mixture velocity of the falling liquid, air at rest.
    liquid_mass = RHO_WATER * alpha
    speed = case["velocity"] * liquid_mass / (liquid_mass + RHO_AIR * (1.0 - alpha))
    velocity = np.zeros((len(alpha), 3))
    velocity[:, 1] = -speed
    (case_dir / "0" / "alpha.water").write_text(
        field_text(templates[Path("0", "alpha.water")].read_text(), alpha, "scalar"))
    (case_dir / "0" / "U").write_text(
        field_text(templates[Path("0", "U")].read_text(), velocity, "vector"))
    remove_cell_centres(case_dir)
    if case.get("axisymmetric"):
        return (alpha * 2.0 * np.pi * (index[:, 0] + 0.5) * dx).sum() * dx * dx
    return alpha.sum() * dx * dx


# --------------------------------------------------------------------------
# Reading OpenFOAM ASCII fields


def read_text(path):
    path = Path(path)
    if path.exists():
        return path.read_text()
    gz = path.with_name(path.name + ".gz")
    if gz.exists():
        with gzip.open(gz, "rt") as f:
            return f.read()
    raise FileNotFoundError(path)


def read_internal_field(path, n_cells, components=1):
    text = read_text(path)
    start = re.search(r"^internalField", text, flags=re.M)
    if not start:
        raise ValueError("no internalField in " + str(path))
    rest = text[start.end():]
    head = rest.lstrip()
    if head.startswith("uniform"):
        value = head[len("uniform"):].split(";")[0].strip().strip("()").split()
        values = np.array([float(v) for v in value])
        return np.tile(values, (n_cells, 1)) if components > 1 else np.full(n_cells, values[0])
    match = re.match(r"\s*nonuniform\s+List<\w+>\s*(\d+)\s*\(", rest)
    if not match:
        raise ValueError("cannot read internalField of " + str(path))
    count = int(match.group(1))
    body_start = match.end()
    body_end = rest.index("\n)", body_start)
    body = rest[body_start:body_end].replace("(", " ").replace(")", " ")
    data = np.array(body.split(), dtype=float)
    if components > 1:
        data = data.reshape(count, components)
    return data


def count_cells(case_dir):
    owner = read_text(case_dir / "constant" / "polyMesh" / "owner")
    match = re.search(r"nCells:\s*(\d+)", owner)
    return int(match.group(1))


def read_cell_centres(case_dir):
    n = count_cells(case_dir)
    return read_internal_field(case_dir / "0" / "C", n, components=3)


def output_times(case_dir):
    times = []
    for entry in case_dir.iterdir():
        if entry.is_dir():
            try:
                times.append((float(entry.name), entry))
            except ValueError:
                pass
    return sorted(times)


# --------------------------------------------------------------------------
# Measuring the liquid body


def main_body(liquid, alpha):
    """Mask of the connected liquid region (8-neighbour) holding the most
    liquid volume."""
    ny, nx = liquid.shape
    labels = np.zeros(liquid.shape, dtype=np.int32)
    best_label, best_volume = 0, -1.0
    current = 0
    for j0, i0 in zip(*np.nonzero(liquid)):
        if labels[j0, i0]:
            continue
        current += 1
        labels[j0, i0] = current
        queue = deque([(j0, i0)])
        volume = 0.0
        while queue:
            j, i = queue.popleft()
            volume += alpha[j, i]
            for dj in (-1, 0, 1):
                jj = j + dj
                if jj < 0 or jj >= ny:
                    continue
                for di in (-1, 0, 1):
                    ii = i + di
                    if 0 <= ii < nx and liquid[jj, ii] and not labels[jj, ii]:
                        labels[jj, ii] = current
                        queue.append((jj, ii))
        if volume > best_volume:
            best_label, best_volume = current, volume
    return labels == best_label if best_label else np.zeros_like(liquid)


def edge_crossing(values, body, spacing):
    """Position of the outermost alpha = 0.5 crossing of the body along a line
    of cells (values), measured from the line's start at cell edge 0; linear
    interpolation between the last body cell and the next one."""
    index = np.nonzero(body)[0]
    if len(index) == 0:
        return 0.0
    k = index[-1]
    centre = (k + 0.5) * spacing
    if k + 1 >= len(values):
        return centre + 0.5 * spacing
    a0, a1 = values[k], values[k + 1]
    if a0 <= a1:
        return centre
    return centre + spacing * min(1.0, (a0 - 0.5) / (a0 - a1))


def measure(alpha_grid, dx, weights=None):
    """Width, contact width, height and the spray's share of the liquid;
    weights: each cell's volume (default: equal), by which the bodies and
    the spray are weighed."""
    if weights is None:
        weights = np.ones_like(alpha_grid)
    liquid = alpha_grid >= 0.5
    if not liquid.any():
        return 0.0, 0.0, 0.0, 1.0
    body = main_body(liquid, alpha_grid * weights)
    half_width = 0.0
    for j in np.nonzero(body.any(axis=1))[0]:
        half_width = max(half_width, edge_crossing(alpha_grid[j], body[j], dx))
    # The two cell rows on the plate: under a viscous drop a film of air and
    # liquid about one cell thick stays on the plate (alpha < 0.5 in the
    # first row), and the liquid resting on it is in the second.
    half_contact = max(edge_crossing(alpha_grid[j], body[j], dx) for j in (0, 1))
    height = 0.0
    for i in np.nonzero(body.any(axis=0))[0]:
        height = max(height, edge_crossing(alpha_grid[:, i], body[:, i], dx))
    volume = alpha_grid * weights
    spray_fraction = (volume * (liquid & ~body)).sum() / volume.sum()
    return 2.0 * half_width, 2.0 * half_contact, height, spray_fraction


def post_process(case, case_dir, dx, nx, ny):
    n = nx * ny
    centres_file = case_dir / "cellIndex.npy"
    index = np.load(centres_file)
    weights = cell_weights(case, dx, nx, ny)
    rows = []
    volume0 = None
    for t, directory in output_times(case_dir):
        if not ((directory / "alpha.water").exists() or (directory / "alpha.water.gz").exists()):
            continue
        alpha = read_internal_field(directory / "alpha.water", n)
        grid = np.zeros((ny, nx))
        grid[index[:, 1], index[:, 0]] = alpha
        width, contact, height, spray_fraction = measure(grid, dx, weights)
        volume = (grid * weights).sum()
        if volume0 is None:
            volume0 = volume
        rows.append((t, width, contact, height, volume / volume0, spray_fraction))
    return rows


def cell_index(case_dir, dx, nx, ny):
    """Maps OpenFOAM's cell order to (i, j) on the uniform grid."""
    centres = read_cell_centres(case_dir)
    i = np.rint(centres[:, 0] / dx - 0.5).astype(int)
    j = np.rint(centres[:, 1] / dx - 0.5).astype(int)
    if i.min() < 0 or j.min() < 0 or i.max() >= nx or j.max() >= ny:
        fail("cell centres do not fit the %d x %d grid" % (nx, ny))
    index = np.stack([i, j], axis=1)
    np.save(case_dir / "cellIndex.npy", index)
    return index


def prune(case_dir, keep_fields):
    """Keeps alpha.water of every output time (enough to measure again) and
    all fields of the first and last ones."""
    if keep_fields:
        return
    times = output_times(case_dir)
    for t, directory in times[1:-1]:
        for entry in directory.iterdir():
            if entry.name.startswith("alpha.water"):
                continue
            if entry.is_dir():
                shutil.rmtree(entry)
            else:
                entry.unlink()


def last_times(log):
    """Solver CPU and wall time from interFoam's last 'ExecutionTime' line."""
    text = log.read_text(errors="replace")
    found = re.findall(r"ExecutionTime = ([\d.eE+-]+) s\s+ClockTime = ([\d.eE+-]+) s", text)
    steps = len(re.findall(r"^Time = ", text, flags=re.M))
    if not found:
        return None, None, steps
    cpu, wall = found[-1]
    return float(cpu), float(wall), steps


# --------------------------------------------------------------------------
# Output


def write_csv(path, case_name, case, rows, header_lines):
    d0, v = case["diameter"], case["velocity"]
    with open(path, "w") as f:
        for line in header_lines:
            f.write("# " + line + "\n" if line else "#\n")
        f.write("time,t_star,width_over_D0,contact_over_D0,height_over_D0\n")
        for t, width, contact, height, _, _ in rows:
            f.write("%.6g,%.6g,%.6f,%.6f,%.6f\n" % (t, t * v / d0, width / d0, contact / d0, height / d0))


def grid_difference(coarse, fine, d0):
    """Max and RMS over the common output times of |width_fine - width_coarse| / D0."""
    a = {round(r[0], 9): r for r in coarse}
    diffs = {"width": [], "contact": [], "height": []}
    for r in fine:
        key = round(r[0], 9)
        if key in a:
            for k, name in enumerate(("width", "contact", "height"), start=1):
                diffs[name].append(abs(r[k] - a[key][k]) / d0)
    out = {}
    for name, values in diffs.items():
        values = np.array(values)
        out[name] = (values.max(), np.sqrt((values ** 2).mean())) if len(values) else (np.nan, np.nan)
    return out


def provenance(case_name, case, mesh, info, version, command):
    dx, nx, ny = mesh_numbers(case, mesh)
    d0 = case["diameter"]
    lines = [
        "{}: {}".format(case_name, case["title"]),
        ("Reference from OpenFOAM interFoam (two-phase VOF, water and air), axisymmetric: a wedge of {} degrees "
         "about the drop's axis.".format(WEDGE_ANGLE) if case.get("axisymmetric") else
         "Reference from OpenFOAM interFoam (two-phase VOF, water and air), 2D planar, half domain."),
        "solver: " + version,
        "drop: D0 = {} m, centre {} m above the plate at t = 0, moving down at {} m/s;".format(
            d0, case["center_y"], case["velocity"]),
        "  liquid rho = 1000 kg/m^3, nu = {} m^2/s; air rho = 1 kg/m^3, nu = 1.48e-5 m^2/s;".format(case["nu"]),
        "  gravity 9.81 m/s^2 down, no surface tension. t_star = t V / D0 with V = {} m/s.".format(
            case["velocity"]),
        "mesh: uniform squares of D0/{} ({} m), {} x {} = {} cells, {} {} m x {} m;".format(
            mesh, dx, nx, ny, nx * ny, "(r, y) half plane" if case.get("axisymmetric") else "half domain",
            nx * dx, ny * dx),
        ("  axis at r = 0 (wedge front and back), no-slip plate at y = 0, open top and side (totalPressure)."
         if case.get("axisymmetric") else
         "  symmetryPlane at x = 0, no-slip plate at y = 0, open top and side (totalPressure)."),
        "time step: adaptive, maxCo = {}, maxAlphaCo = {}; MULES, cAlpha = 1, nAlphaCorr = 2;".format(
            MAX_CO, MAX_ALPHA_CO),
        "  PIMPLE with momentum predictor, {} outer x 3 pressure correctors per step;".format(
            case["outer_correctors"]),
        "  {} time steps; output every {} s.".format(info.get("steps", "?"), case["write_interval"]),
        "run time: interFoam {:.0f} s CPU ({:.0f} s wall), serial under nice on a shared {}; {}.".format(
            info.get("cpu", float("nan")), info.get("wall", float("nan")), info.get("host", "?"),
            info.get("date", "?")),
        "liquid volume: within {:.1e} of the initial one; spray (liquid outside the measured".format(
            max(abs(info["volume_min"] - 1.0), abs(info["volume_max"] - 1.0))),
        "  body): at most {:.1e} of it.".format(info["spray_max"]),
        "widths: extent of the alpha.water = 0.5 contour of the connected liquid body holding the",
        "  most liquid (spray left out), doubled from the half domain; contact = the same in the",
        "  two cell rows on the plate (y < 2 dx); height = top of that body above the plate.",
    ]
    if case.get("axisymmetric"):
        lines += ["  Axisymmetric: the width is the spread diameter, twice the largest radius; the bodies,",
                  "  the spray and the liquid volume weigh each cell by its distance r from the axis."]
    lines += [
        "command: " + command,
    ]
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--case", choices=sorted(CASES) + ["all"], default="all")
    parser.add_argument("--mesh", type=int, action="append",
                        help="cells across D0 (repeatable); default: the case's two meshes")
    parser.add_argument("--workdir", type=Path, default=HERE / "run",
                        help="where the OpenFOAM cases are run (default bench/openfoam/run)")
    parser.add_argument("--post-only", action="store_true",
                        help="measure the existing runs again, without running interFoam")
    parser.add_argument("--keep-fields", action="store_true",
                        help="keep every field of every output time (default: alpha.water only)")
    parser.add_argument("--no-csv", action="store_true", help="do not write bench/reference")
    parser.add_argument("--end-time", type=float,
                        help="stop earlier than the case's end time (to try the set-up; implies --no-csv)")
    args = parser.parse_args()

    bashrc = find_openfoam()
    version = foam_version(bashrc)
    names = sorted(CASES) if args.case == "all" else [args.case]
    command = " ".join(["bench/openfoam/run_reference.py"] + [shlex.quote(a) for a in sys.argv[1:]])
    REFERENCE.mkdir(parents=True, exist_ok=True)

    for name in names:
        case = dict(CASES[name])
        if args.end_time:
            case["end_time"] = args.end_time
            args.no_csv = True
        meshes = tuple(args.mesh) if args.mesh else case["meshes"]
        results = {}
        for mesh in meshes:
            case_dir = args.workdir / "{}_d{}".format(name, mesh)
            dx, nx, ny = mesh_numbers(case, mesh)
            info_file = case_dir / "run_info.txt"
            if not args.post_only:
                print("== {} D0/{}: {} x {} cells".format(name, mesh, nx, ny), flush=True)
                write_case(case, mesh, case_dir)
                foam(bashrc, case_dir, "blockMesh", "log.blockMesh")
                if case.get("axisymmetric"):
                    foam(bashrc, case_dir, "extrudeMesh", "log.extrudeMesh")
                foam(bashrc, case_dir, "postProcess -func writeCellCentres -time 0", "log.writeCellCentres")
                cell_index(case_dir, dx, nx, ny)
                initialise_drop(case, case_dir, dx)
                print("   interFoam ...", flush=True)
                wall, cpu = foam(bashrc, case_dir, "nice -n 10 interFoam", "log.interFoam")
                solver_cpu, solver_wall, steps = last_times(case_dir / "log.interFoam")
                info_file.write_text(
                    "cpu {}\nwall {}\nsteps {}\nhost {}\ndate {}\ncommand {}\n".format(
                        solver_cpu if solver_cpu is not None else cpu,
                        solver_wall if solver_wall is not None else wall,
                        steps, cpu_model(),
                        datetime.date.today().isoformat(), command))
                prune(case_dir, args.keep_fields)
            if not info_file.exists():
                fail("no run in {}; run without --post-only first".format(case_dir))
            info = {}
            for line in info_file.read_text().splitlines():
                key, _, value = line.partition(" ")
                info[key] = float(value) if key in ("cpu", "wall", "steps") else value
            info["steps"] = int(info["steps"])
            rows = post_process(case, case_dir, dx, nx, ny)
            info["volume_min"] = min(r[4] for r in rows)
            info["volume_max"] = max(r[4] for r in rows)
            info["spray_max"] = max(r[5] for r in rows)
            results[mesh] = (rows, info)
            print("   {} outputs, interFoam {:.0f} s CPU, {} steps".format(
                len(rows), info["cpu"], info["steps"]), flush=True)

        finest = max(results)
        summary = []
        if len(results) >= 2:
            coarse = sorted(results)[-2]
            diff = grid_difference(results[coarse][0], results[finest][0], case["diameter"])
            summary = [
                "grid difference D0/{} vs D0/{} over the common output times (max, RMS of |delta|/D0):".format(
                    coarse, finest),
                "  width {:.4f}, {:.4f}; contact {:.4f}, {:.4f}; height {:.4f}, {:.4f}".format(
                    *diff["width"], *diff["contact"], *diff["height"]),
            ]
            for line in summary:
                print("   " + line)
        if args.no_csv:
            continue
        for mesh, (rows, info) in sorted(results.items()):
            header = provenance(name, case, mesh, info, version, info.get("command", command))
            write_csv(REFERENCE / "{}_interfoam_d{}.csv".format(name, mesh), name, case, rows, header)
        rows, info = results[finest]
        header = provenance(name, case, finest, info, version, info.get("command", command))
        header += ["finest mesh of the run; each mesh also in {}_interfoam_d<N>.csv.".format(name)] + summary
        write_csv(REFERENCE / "{}_interfoam.csv".format(name), name, case, rows, header)


if __name__ == "__main__":
    main()
