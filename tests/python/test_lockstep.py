"""Lockstep co-simulation: the run advances only on step commands, each
reply carries the time and the force on every wall group, and wall motion
applies from the next step on."""

import numpy as np
import pytest

import scenes

RHO, G = 1000.0, 9.81


def piston_x(frame):
    groups = frame.group_names
    piston = groups.index("piston")
    ids = frame["id"]
    mine = frame["group"] == piston
    order = np.argsort(ids[mine])
    return frame["x"][mine][order]


def snapshot(client, run_id):
    client.snapshot(fields=["x", "group", "id"])
    return next(f for f in client.frames(timeout=10, run_id=run_id) if f.snapshot)


def test_lockstep_waits_for_steps_and_moves_the_wall(service):
    client = service.client()
    reply = client.start(scenes.tank_with_piston(), lockstep=True, publish={"frames": False})
    status = client.wait_for_state("WAITING_FOR_STEP", run_id=reply.run_id)
    assert status.step == 0
    result = client.step(steps=3)
    assert result.step == 3
    assert [f.group for f in result.wall_forces] == ["tank", "piston"]
    assert client.status().step == 3  # nothing moves between commands

    before = piston_x(snapshot(client, reply.run_id))
    t0 = result.time
    client.set_wall_motion("piston", (0.05, 0.0))
    result = client.step(until_time=t0 + 0.02)
    assert abs(result.time - (t0 + 0.02)) < 1e-12
    after = piston_x(snapshot(client, reply.run_id))
    # A prescribed wall moves rigidly: 0.05 m/s for 0.02 s.
    np.testing.assert_allclose(after - before, 0.05 * 0.02, rtol=0, atol=1e-12)


def test_the_force_on_the_piston_approaches_hydrostatics(service):
    client = service.client(frames=False)
    client.start(scenes.tank_with_piston(depth=0.1), lockstep=True, publish={"frames": False})
    forces = []
    for k in range(1, 31):
        result = client.step(until_time=0.01 * k)
        forces.append({f.group: (f.force.x, f.force.y) for f in result.wall_forces})
    # Water at rest pushes the piston (wet face +x) towards -x with the
    # hydrostatic thrust rho g h^2 / 2 per unit depth. The MPS pressure
    # settles from zero within a few tenths of a second and oscillates about
    # hydrostatics; with 10 rows across the depth the wall quadrature is good
    # to about l0 / h = 10%. Averaged over the last 0.1 s, within 25%.
    thrust = RHO * G * 0.1 ** 2 / 2
    piston = np.mean([f["piston"][0] for f in forces[-10:]])
    assert piston < 0
    assert abs(-piston - thrust) < 0.25 * thrust, (piston, thrust)
    # At rest the walls carry the water's weight, rho g (0.3 m x 0.1 m).
    weight = RHO * G * 0.3 * 0.1
    carried = -np.mean([f["tank"][1] + f["piston"][1] for f in forces[-10:]])
    assert abs(carried - weight) < 0.25 * weight, (carried, weight)
