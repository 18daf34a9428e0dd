"""The stress tests: scenes pushed past their comfortable settings, each with what counts as failure."""

import os
from dataclasses import dataclass, field

from .cases import SCENES

RHO, G = 1000.0, 9.81
FRAMES = ["output.frame_format=CSV", "output.fields=x,y,kind", "output.include_walls=false"]
NO_FRAMES = ["output.frame_format=NONE"]


@dataclass
class StressCase:
    name: str
    title: str
    scene: str
    l0: float
    overrides: list
    energy_limit: object = None     # ke0 -> allowance, or None where the case may gain kinetic energy
    energy_label: str = ""
    walls: list = field(default_factory=list)  # see instability.first_wall_crossing
    stop_early: bool = True
    sweep: str = ""                 # "courant" or "max_dt": the time-step sweep this case takes part in
    sweep_overrides: list = field(default_factory=list)  # replaces the end time etc. in the sweep
    t_star_scale: float = 0.0       # V / D0 for the droplets: failure time also given as t*

    def settings(self):
        return [f"spacing={self.l0:.10g}"] + self.overrides


def _gain(factor):
    return lambda ke0: factor * ke0


def _tank_walls(width, height):
    far = 10.0
    return [(0, 0.0, -1, (-far, height)), (0, width, +1, (-far, height)), (1, 0.0, -1, (-far, far))]


# --- rotating square patch: inviscid and without gravity, so kinetic energy is conserved exactly ---------
ROTATING = StressCase(
    name="rotating_patch", title="rotating square patch to t = 8 s (scene as shipped)",
    scene=os.path.join(SCENES, "rotating_patch.pbtxt"), l0=0.02,
    overrides=["output.end_time=8", "output.output_interval=0.05"] + NO_FRAMES,
    energy_limit=_gain(1.2), energy_label="KE > 1.2 KE(0)", sweep="courant",
)
ROTATING_TENSION = StressCase(
    name="rotating_patch_tension", title="rotating square patch to t = 8 s, negative pressure kept",
    scene=ROTATING.scene, l0=0.02,
    overrides=["output.end_time=8", "output.output_interval=0.01", "numerics.clip_negative_pressure=false"]
    + NO_FRAMES,
    energy_limit=_gain(1.2), energy_label="KE > 1.2 KE(0)",
)

# --- droplet impacts at multiples of the scene's 2 m/s, to t* = 3, D0 / l0 = 30 ---------------------------
DROP_D0, DROP_V = 0.01, 2.0
DROP_L0 = DROP_D0 / 30


def droplet(multiple, t_star_end=3.0, sweep="", collision=True):
    """collision=False switches off the scene's collision model: the paper's claim is that SMPS needs none."""
    v = DROP_V * multiple
    return StressCase(
        name=f"droplet_{multiple:g}x" + ("" if collision else "_no_collision"),
        title=f"droplet impact at {v:g} m/s ({multiple:g} x), to t* = {t_star_end:g}"
        + ("" if collision else ", collision model off"),
        scene=os.path.join(SCENES, "droplet_splash.pbtxt"), l0=DROP_L0,
        overrides=[f"fluid[0].velocity.uniform.y={-v:g}", f"output.diagnostics[0].reference_speed={v:g}",
                   f"numerics.collision={'true' if collision else 'false'}",
                   f"output.end_time={t_star_end * DROP_D0 / v:.6g}", f"output.output_interval={0.05 * DROP_D0 / v:.6g}"]
        + FRAMES,
        # Gravity can add at most g D0 / V^2 of KE(0) (2.5 % at 2 m/s); 20 % is beyond any physical gain.
        energy_limit=_gain(1.2), energy_label="KE > 1.2 KE(0)",
        walls=[(1, 0.0, -1, (-0.03, 0.03))], sweep=sweep,
        sweep_overrides=[f"output.end_time={DROP_D0 / v:.6g}"], t_star_scale=v / DROP_D0,
    )


# --- a block started compressed to 0.9 l0 in a tank of its rest width ----------------------------------
COMPRESSED = StressCase(
    name="compressed_block", title="block started compressed (0.9 l0) in a tank of its rest volume, to t = 1 s",
    scene=os.path.join(SCENES, "compressed_block.pbtxt"), l0=0.005,
    overrides=["output.end_time=1", "output.output_interval=0.002"] + FRAMES,
    walls=_tank_walls(0.2, 0.3), sweep="courant", sweep_overrides=["output.end_time=0.5"],
)

# --- hydrostatic tank held for 20,000 steps of 1 ms --------------------------------------------------------
HYDRO_H, HYDRO_W = 0.5, 0.5
HYDRO_EP = 0.5 * RHO * G * HYDRO_H**2 * HYDRO_W  # potential energy above the floor, J per metre of depth
HYDRO_STEPS = 20000
HYDRO = StressCase(
    name="hydrostatic_long", title=f"hydrostatic tank, H / l0 = 20, held for {HYDRO_STEPS:,} steps of 1 ms",
    scene=os.path.join(SCENES, "hydrostatic.pbtxt"), l0=0.025,
    overrides=["numerics.max_dt=0.001", f"output.end_time={HYDRO_STEPS * 0.001:g}", "output.output_interval=0.1"]
    + FRAMES,
    # It starts at rest, so a factor on KE(0) = 0 says nothing; the allowance is 1e-3 of the potential
    # energy, an RMS speed of sqrt(1e-3 g H) = 0.07 m/s (3 % of the wave speed sqrt(g H)).
    energy_limit=lambda ke0: 1e-3 * HYDRO_EP, energy_label="KE > 1e-3 of rho g H^2 W / 2",
    walls=_tank_walls(HYDRO_W, 0.6), stop_early=False, sweep="max_dt",
)

# --- the 3D tank (scenes/hydrostatic_3d.pbtxt, H / l0 = 15) held for 2,000 steps of 1 ms --------------------
HYDRO3_H, HYDRO3_W = 0.2, 0.2
HYDRO3_EP = 0.5 * RHO * G * HYDRO3_H**2 * HYDRO3_W**2  # potential energy above the floor, J
HYDRO3_STEPS = 2000
HYDRO_3D = StressCase(
    name="hydrostatic_3d_long", title=f"3D hydrostatic tank, H / l0 = 15, held for {HYDRO3_STEPS:,} steps of 1 ms",
    scene=os.path.join(SCENES, "hydrostatic_3d.pbtxt"), l0=HYDRO3_H / 15,
    overrides=["numerics.max_dt=0.001", f"output.end_time={HYDRO3_STEPS * 0.001:g}", "output.output_interval=0.05"]
    + NO_FRAMES,
    # The same allowance as the 2D tank: 1e-3 of the potential energy. Particles through a wall are not
    # looked for in frames here (first_wall_crossing reads 2D frames); one that leaves the domain is removed
    # and counted, and the run fails once the scene's removal limit is passed.
    energy_limit=lambda ke0: 1e-3 * HYDRO3_EP, energy_label="KE > 1e-3 of rho g H^2 W D / 2",
    stop_early=False,
)

MAIN = [ROTATING, ROTATING_TENSION, droplet(1), droplet(2), droplet(4), droplet(8),
        droplet(1, collision=False), droplet(8, collision=False), COMPRESSED, HYDRO, HYDRO_3D]

COURANT_VALUES = [0.2, 0.4, 0.5, 0.6, 0.8, 1.0]     # 0.2 is the default; 0.5 the target every case must survive
MAX_DT_VALUES = [0.001, 0.002, 0.004, 0.008, 0.016]  # s; 1 ms is the default
SWEEP_STEPS = 5000                                    # steps per run of the hydrostatic max_dt sweep


def sweep_runs(case):
    """(label, value, overrides) of the time-step sweep of a case."""
    runs = []
    if case.sweep == "courant":
        for c in COURANT_VALUES:
            # max_dt out of the way, so that the Courant limit sets the step.
            runs.append((f"C = {c:g}", c, [f"numerics.courant={c:g}", "numerics.max_dt=1"] + case.sweep_overrides))
    elif case.sweep == "max_dt":
        for dt in MAX_DT_VALUES:
            runs.append((f"dt = {dt * 1e3:g} ms", dt, [f"numerics.max_dt={dt:g}", f"output.end_time={SWEEP_STEPS * dt:g}",
                                                       f"output.output_interval={100 * dt:g}"]))
    return runs


SWEEP_CASES = [ROTATING, droplet(1, sweep="courant"), COMPRESSED, HYDRO]
