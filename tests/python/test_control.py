"""Pause and resume, and parameters set on a run taking effect."""

import time

import numpy as np

import scenes
from conftest import wait_until

G = 9.81


def test_pause_holds_the_run_and_resume_continues_it(service):
    client = service.client(frames=False)
    reply = client.start(scenes.tank_with_piston(end_time=30.0))
    wait_until(lambda: client.status().step > 5, timeout=20)
    assert client.pause().state == client_state("PAUSED")
    held = client.wait_for_state("PAUSED", run_id=reply.run_id).step
    time.sleep(0.6)
    assert client.status().step == held
    client.resume()
    assert wait_until(lambda: client.status().step > held, timeout=20)
    client.stop("test over")
    status = client.wait_for_state("STOPPED", run_id=reply.run_id)
    assert status.reason == "test over"


def test_gravity_and_max_dt_set_between_steps_take_effect(service):
    client = service.client()
    reply = client.start(scenes.falling_block(n=4, end_time=1.0), lockstep=True,
                         publish={"precision": "FLOAT64", "fields": ["v"], "frames": False})
    t1 = client.step(until_time=0.02).time
    client.set(gravity=(0.0, 0.0))
    t2 = client.step(until_time=0.04).time
    client.set(gravity=(0.0, -2 * G), max_dt=2e-4)
    result = client.step(steps=10)
    assert result.dt <= 2e-4 * (1 + 1e-12)
    client.snapshot(fields=["v"])
    frame = next(f for f in client.frames(timeout=10, run_id=reply.run_id) if f.snapshot)
    # Free fall: v = -g t1, unchanged without gravity, then -2 g per second.
    expected = -G * t1 - 2 * G * (result.time - t2)
    np.testing.assert_allclose(frame["v"], expected, rtol=0, atol=1e-9)


def client_state(name):
    from smps.v1 import service_pb2

    return service_pb2.State.Value(name)
