#!/usr/bin/python3
"""Lockstep co-simulation: this process drives a piston that pushes on a
layer of water in a tank, and reads the force of the water on it back.

The service advances only when told to. Every control period this script
sets the piston's velocity from its own motion law (the "external model"),
asks for a step to the next control time, and gets back the time reached
and the force on each wall group, which it could feed into its own
dynamics. Here the piston moves sinusoidally, x(t) = A sin(2 pi f t).

    smps-service &
    clients/python/examples/piston_lockstep.py --out out/piston
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from smps import Client  # noqa: E402
from smps.v1 import scene_pb2  # noqa: E402


def piston_scene(spacing=0.01, depth=0.1, length=0.3):
    """Water `depth` deep and `length` long, between a vertical piston (wall
    group "piston", wet face +x at x = 0.1) and the far end of a tank."""
    scene = scene_pb2.Scene()
    scene.name = "piston_tank"
    scene.spacing = spacing
    scene.gravity.y = -9.81
    scene.material.kinematic_viscosity = 1e-6

    def box(target, x0, y0, x1, y1):
        target.min.x, target.min.y, target.max.x, target.max.y = x0, y0, x1, y1

    box(scene.fluid.add().box, 0.1, 0.0, 0.1 + length, depth)
    tank = scene.walls.add()
    tank.group = "tank"
    box(tank.tank, 0.0, 0.0, 0.1 + length, 3 * depth)
    piston = scene.walls.add()
    piston.group = "piston"
    box(piston.slab, 0.06, 0.0, 0.1, 2 * depth)
    piston.wet_face = scene_pb2.PLUS_X
    scene.output.end_time = 100.0  # the controller decides when to stop
    scene.output.output_interval = 0.01
    scene.output.frame_format = scene_pb2.NONE
    return scene


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lcm-url")
    parser.add_argument("--prefix", default="SMPS")
    parser.add_argument("--duration", type=float, default=1.0, help="simulated seconds (default 1)")
    parser.add_argument("--period", type=float, default=0.005, help="control period in s (default 0.005)")
    parser.add_argument("--amplitude", type=float, default=0.01, help="piston stroke amplitude A in m")
    parser.add_argument("--frequency", type=float, default=2.0, help="piston frequency f in Hz")
    parser.add_argument("--out", default="out/piston", help="folder for piston_force.csv and the PNG")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    omega = 2 * math.pi * args.frequency
    rows = []
    with Client(args.lcm_url, args.prefix, frames=False) as client:
        reply = client.start(piston_scene(), lockstep=True, publish={"frames": False})
        print(f"run {reply.run_id} in lockstep")
        t = 0.0
        steps = int(round(args.duration / args.period))
        for k in range(steps):
            # The external model: the piston's velocity over the next period.
            velocity = args.amplitude * omega * math.cos(omega * (t + 0.5 * args.period))
            client.set_wall_motion("piston", (velocity, 0.0))
            result = client.step(until_time=(k + 1) * args.period)
            t = result.time
            force = {f.group: f.force for f in result.wall_forces}["piston"]
            rows.append((t, args.amplitude * math.sin(omega * t), velocity, force.x, force.y))
            if k % max(1, steps // 10) == 0:
                print(f"t = {t:.3f} s  x = {rows[-1][1] * 1000:+.2f} mm  v = {velocity:+.4f} m/s  "
                      f"Fx = {force.x:+.2f} N/m  ({result.step} steps)")
        client.stop("controller done")

    csv_path = os.path.join(args.out, "piston_force.csv")
    with open(csv_path, "w") as f:
        f.write("time,piston_x,piston_u,force_x,force_y\n")
        for row in rows:
            f.write(",".join(f"{v:.9g}" for v in row) + "\n")
    print(f"wrote {csv_path}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5))
    top.plot([r[0] for r in rows], [1000 * r[1] for r in rows])
    top.set_ylabel("piston x (mm)")
    bottom.plot([r[0] for r in rows], [r[3] for r in rows])
    bottom.set_ylabel("force on piston $F_x$ (N/m)")
    bottom.set_xlabel("t (s)")
    for axes in (top, bottom):
        axes.grid(True, alpha=0.3)
    figure.tight_layout()
    png = os.path.join(args.out, "piston_force.png")
    figure.savefig(png, dpi=120)
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
