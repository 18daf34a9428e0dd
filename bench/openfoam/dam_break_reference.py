#!/usr/bin/python3
"""Grid-solver reference for the dam break (scenes/dam_break.pbtxt), from OpenFOAM interFoam.

The column of water L x 2L (L = 0.146 m) against the left wall of a tank 4L
wide, released at t = 0 without a gate, as the particle scene starts it. For
each mesh this writes an interFoam case (the drop cases' numerics from
bench/openfoam/templates, the tank's mesh and boundaries from
templates_dam_break/), runs it serially and measures the surge front: the
largest x of the alpha = 0.5 contour of the connected liquid body holding the
most liquid (spray left out, as the particle code's SURGE_FRONT leaves out
every particle outside its largest body), over L, against T = t sqrt(2 g / L).

It writes bench/reference/dam_break_interfoam_l<N>.csv for each mesh (N cells
across L) and bench/reference/dam_break_interfoam.csv, the finest, with the
grid difference and the distance to the two measured fronts (Koshizuka and Oka
1996, Martin and Moyce 1952: tests/data) in its header. Those experiments
opened a gate, which takes time to clear the column; a release without a gate
runs ahead of them, and this reference shows by how much for a solver that has
nothing in common with the particle methods.

OpenFOAM is a bench tool, not a build or test dependency (apt-get install -y openfoam).

Usage:
    bench/openfoam/dam_break_reference.py                # both meshes
    bench/openfoam/dam_break_reference.py --mesh 40
    bench/openfoam/dam_break_reference.py --post-only    # measure the existing runs again
"""

import argparse
import datetime
import shlex
import sys
from pathlib import Path

import numpy as np

import run_reference as rr

sys.path.insert(0, str(rr.REPO / "bench"))
from smpsbench import references as ref  # noqa: E402

TEMPLATES_DAM = rr.HERE / "templates_dam_break"
L = 0.146          # column width (m); the column is 2 L high
TANK_WIDTH = 4 * L
TANK_HEIGHT = 3 * L
G = 9.81
NU_WATER = 1e-6    # as scenes/dam_break.pbtxt
END_TIME = 0.3     # T = 3.5: past the front's arrival at the far wall (T ~ 2.9)
WRITE_INTERVAL = 0.0025
MESHES = (40, 80)  # cells across L


def t_scale():
    return np.sqrt(2.0 * G / L)


def mesh_numbers(cells_per_l):
    """(dx, nx, ny): uniform squares of L / cells_per_l over the tank, 4 L x 3 L."""
    return L / cells_per_l, 4 * cells_per_l, 3 * cells_per_l


def write_case(cells_per_l, case_dir):
    dx, nx, ny = mesh_numbers(cells_per_l)
    values = dict(LX=repr(TANK_WIDTH), LY=repr(TANK_HEIGHT), DZ=repr(dx), NX=nx, NY=ny,
                  END_TIME=repr(END_TIME), WRITE_INTERVAL=repr(WRITE_INTERVAL), DELTA_T=repr(1e-5),
                  MAX_CO=rr.MAX_CO, MAX_ALPHA_CO=rr.MAX_ALPHA_CO, MAX_DELTA_T=repr(WRITE_INTERVAL),
                  NU_WATER=repr(NU_WATER), N_OUTER=1)
    rr.write_templates(rr.case_templates({}, TEMPLATES_DAM), values, case_dir)
    return dx, nx, ny


def initialise_column(case_dir, dx, nx, ny):
    """alpha = 1 in the cells of the column (its edges fall on cell faces), 0 elsewhere."""
    index = np.load(case_dir / "cellIndex.npy")
    cells_l = int(round(L / dx))
    alpha = ((index[:, 0] < cells_l) & (index[:, 1] < 2 * cells_l)).astype(float)
    template = (TEMPLATES_DAM / "0" / "alpha.water").read_text()
    (case_dir / "0" / "alpha.water").write_text(rr.field_text(template, alpha, "scalar"))
    rr.remove_cell_centres(case_dir)


def measure_fronts(case_dir, dx, nx, ny):
    """(t, front / L, liquid volume / initial, spray share) at every output time."""
    index = np.load(case_dir / "cellIndex.npy")
    rows, volume0 = [], None
    for t, directory in rr.output_times(case_dir):
        if not ((directory / "alpha.water").exists() or (directory / "alpha.water.gz").exists()):
            continue
        alpha = rr.read_internal_field(directory / "alpha.water", nx * ny)
        grid = np.zeros((ny, nx))
        grid[index[:, 1], index[:, 0]] = alpha
        liquid = grid >= 0.5
        body = rr.main_body(liquid, grid)
        front = max((rr.edge_crossing(grid[j], body[j], dx) for j in np.nonzero(body.any(axis=1))[0]), default=0.0)
        volume = grid.sum()
        volume0 = volume0 or volume
        spray = (grid * (liquid & ~body)).sum() / volume
        rows.append((t, front / L, volume / volume0, spray))
    return rows


def write_csv(path, rows, header):
    with open(path, "w") as f:
        for line in header:
            f.write("# " + line + "\n")
        f.write("time,T,front_over_L\n")
        for t, front, _, _ in rows:
            f.write("%.6g,%.6g,%.6f\n" % (t, t * t_scale(), front))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--mesh", type=int, action="append", help="cells across L (repeatable); default 40 and 80")
    parser.add_argument("--workdir", type=Path, default=rr.HERE / "run")
    parser.add_argument("--post-only", action="store_true", help="measure the existing runs again")
    parser.add_argument("--no-csv", action="store_true", help="do not write bench/reference")
    args = parser.parse_args()

    bashrc = rr.find_openfoam()
    version = rr.foam_version(bashrc)
    command = " ".join(["bench/openfoam/dam_break_reference.py"] + [shlex.quote(a) for a in sys.argv[1:]])
    meshes = tuple(args.mesh) if args.mesh else MESHES
    results = {}
    for mesh in meshes:
        case_dir = args.workdir / "dam_break_l{}".format(mesh)
        dx, nx, ny = mesh_numbers(mesh)
        info_file = case_dir / "run_info.txt"
        if not args.post_only:
            print("== dam_break L/{}: {} x {} cells".format(mesh, nx, ny), flush=True)
            write_case(mesh, case_dir)
            rr.foam(bashrc, case_dir, "blockMesh", "log.blockMesh")
            rr.foam(bashrc, case_dir, "postProcess -func writeCellCentres -time 0", "log.writeCellCentres")
            rr.cell_index(case_dir, dx, nx, ny)
            initialise_column(case_dir, dx, nx, ny)
            wall, cpu = rr.foam(bashrc, case_dir, "nice -n 10 interFoam", "log.interFoam")
            solver_cpu, solver_wall, steps = rr.last_times(case_dir / "log.interFoam")
            info_file.write_text("cpu {}\nwall {}\nsteps {}\nhost {}\ndate {}\ncommand {}\n".format(
                solver_cpu or cpu, solver_wall or wall, steps, rr.cpu_model(), datetime.date.today().isoformat(),
                command))
            rr.prune(case_dir, False)
        if not info_file.exists():
            sys.exit("no run in {}; run without --post-only first".format(case_dir))
        info = dict(line.partition(" ")[::2] for line in info_file.read_text().splitlines())
        rows = measure_fronts(case_dir, dx, nx, ny)
        T = np.array([r[0] for r in rows]) * t_scale()
        Z = np.array([r[1] for r in rows])
        excess, at = ref.dambreak_band_excess(T, Z)
        results[mesh] = (rows, info, excess, at)
        print("   {} outputs, {} steps, {} s CPU; volume within {:.1e}; spray at most {:.1e}; outside the "
              "measured fronts by at most {:.1%} (T = {:.2f})".format(
                  len(rows), info["steps"], info["cpu"], max(abs(r[2] - 1) for r in rows),
                  max(r[3] for r in rows), excess, at), flush=True)

    finest = max(results)
    summary = []
    if len(results) >= 2:
        coarse = sorted(results)[-2]
        a, b = results[coarse][0], results[finest][0]
        n = min(len(a), len(b))
        d = np.array([abs(a[k][1] - b[k][1]) for k in range(n) if a[k][1] < 3.9 and b[k][1] < 3.9])
        summary.append("grid difference L/{} vs L/{} of front/L before the far wall: max {:.4f}, RMS {:.4f}".format(
            coarse, finest, d.max(), np.sqrt((d ** 2).mean())))
        print("   " + summary[-1])
    if args.no_csv:
        return
    for mesh, (rows, info, excess, at) in sorted(results.items()):
        header = [
            "dam_break: water column L x 2L (L = {} m) against the left wall of a tank 4L wide, released at t = 0"
            " without a gate".format(L),
            "Reference from OpenFOAM interFoam (two-phase VOF, water and air), 2D planar.",
            "solver: " + version,
            "water rho = 1000 kg/m^3, nu = {} m^2/s; air rho = 1 kg/m^3, nu = 1.48e-5 m^2/s; g = {} m/s^2;"
            " no surface tension".format(NU_WATER, G),
            "mesh: uniform squares of L/{} ({:.6g} m), {} x {} cells over the tank's {:.6g} m x {:.6g} m;".format(
                mesh, *mesh_numbers(mesh), TANK_WIDTH, TANK_HEIGHT),
            "  no-slip floor and side walls, open top (totalPressure). maxCo = {}, maxAlphaCo = {}; MULES,"
            " cAlpha = 1; PIMPLE 1 outer x 3 correctors".format(rr.MAX_CO, rr.MAX_ALPHA_CO),
            "run: {} time steps, {} s CPU, serial under nice on a shared {}; {}".format(
                info["steps"], info["cpu"], info["host"], info["date"]),
            "front: largest x of the alpha = 0.5 contour of the connected liquid body holding the most liquid"
            " (spray left out), over L; T = t sqrt(2 g / L)",
            "outside the band of the measured fronts (Koshizuka-Oka, Martin-Moyce a = 1.125 and 2.25 in) by at"
            " most {:.1%} of the band's nearer edge (at T = {:.2f})".format(excess, at),
            "command: " + info.get("command", command),
        ]
        write_csv(rr.REFERENCE / "dam_break_interfoam_l{}.csv".format(mesh), rows, header)
        if mesh == finest:
            write_csv(rr.REFERENCE / "dam_break_interfoam.csv", rows,
                      header + ["finest mesh of the run; each mesh also in dam_break_interfoam_l<N>.csv"] + summary)


if __name__ == "__main__":
    main()
