#!/usr/bin/python3
"""A drop scene's width D/D0 against its interFoam solution (bench/reference/<scene>_interfoam.csv), per method:
the largest and the RMS relative difference |D - D_ref| / D_ref over the outputs, and for droplet_splash the
contact width against Wagner's 2D law sqrt(8 t*) for t* <= 0.1.

  bench/compare_width.py droplet_splash                      # MPS, SMPS, SMPS_PLUS at the scene's resolution
  bench/compare_width.py droplet_impact --methods SMPS --set spacing=0.0005

The width counts from `--from` (t*, default 0.05: before it the drop has not yet spread)."""

import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)

from smpsbench.references import _read_csv_rows  # noqa: E402
from smpsbench.runner import run_smps  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene", choices=["droplet_impact", "droplet_splash"])
    p.add_argument("--methods", default="MPS,SMPS,SMPS_PLUS")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="FIELD=VALUE")
    p.add_argument("--from", dest="t_from", type=float, default=0.05, help="first t* counted")
    p.add_argument("--out", default=os.path.join(HERE, "results", "runs", "compare_width"))
    p.add_argument("--binary", default=os.environ.get("SMPS_RUN", os.path.join(REPO, "build", "bin", "smps-run")))
    args = p.parse_args()
    header, ref = _read_csv_rows(os.path.join(REPO, "bench", "reference", f"{args.scene}_interfoam.csv"))
    rt, rD = ref[:, header.index("t_star")], ref[:, header.index("width_over_D0")]
    print(f"{args.scene} against interFoam ({args.scene}_interfoam.csv), t* >= {args.t_from:g}")
    for m in [x for x in args.methods.split(",") if x]:
        result = run_smps(args.binary, os.path.join(REPO, "scenes", f"{args.scene}.pbtxt"),
                          os.path.join(args.out, args.scene, m),
                          [f"numerics.method={m}", "output.frame_format=NONE"] + args.sets, threads=1, timeout=7200)
        t, D = np.array(result.column("t_star")), np.array(result.column("D_over_D0"))
        w = (t >= args.t_from) & (t <= rt[-1] + 1e-9)
        if result.status != "completed" or not w.any():
            print(f"  {m}: {result.status} {result.reason}")
            continue
        rel = np.abs(D[w] - np.interp(t[w], rt, rD)) / np.interp(t[w], rt, rD)
        line = (f"  {m}: width max {100 * rel.max():.1f} % (at t* = {t[w][np.argmax(rel)]:.2f}), "
                f"RMS {100 * math.sqrt(np.mean(rel ** 2)):.1f} %")
        c = np.array(result.column("contact_over_D0"))
        early = (t > 0) & (t <= 0.1 + 1e-9) & (c > 0)
        if args.scene == "droplet_splash" and early.any():
            wagner = np.sqrt(8 * t[early])
            line += (f"; contact against Wagner sqrt(8 t*) for t* <= 0.1: max "
                     f"{100 * np.max(np.abs(c[early] - wagner) / wagner):.0f} %")
        print(line, flush=True)


if __name__ == "__main__":
    main()
