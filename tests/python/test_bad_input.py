"""Every bad input of the issue, answered without the service dying (the
fixture checks that it is alive and exits 0 after each test)."""

import signal
import time

import pytest

import scenes
from smps import ServiceError
from smps.lcm import Lcm
from smps.messages import Command, Reply, error_name, state_name


def raw_replies(service):
    """A bare LCM subscriber to the reply channel (no client ids)."""
    replies = []
    bus = Lcm(service.url)

    def keep(channel, data, utime):
        reply = Reply()
        reply.ParseFromString(data)
        replies.append(reply)

    bus.subscribe("SMPS_REPLY", keep)
    return bus, replies


def test_undecodable_bytes_are_answered_as_malformed(service):
    bus, replies = raw_replies(service)
    with bus:
        # Signed, so that they reach the parser (unsigned ones stop at the MAC).
        bus.publish("SMPS_COMMAND", service.key().sign("SMPS_COMMAND", b"\xff\xff\xff\xff not protobuf"))
        bus.handle_for(1.0)
    assert any(error_name(r.code) == "MALFORMED" for r in replies)
    service.client(frames=False).ping()


def test_an_unknown_action_is_refused_by_name(service):
    client = service.client(frames=False)
    command = Command()
    command.request_id = 77
    # Field 99 of Command: an action from a newer client.
    command.MergeFromString(b"\x9a\x06\x00")
    with pytest.raises(ServiceError) as error:
        client.request(command)
    assert error.value.code == "UNKNOWN_ACTION"


def test_an_invalid_scene_names_the_field_and_the_reason(service):
    client = service.client(frames=False)
    scene = scenes.falling_block()
    scene.spacing = -0.01
    with pytest.raises(ServiceError) as error:
        client.start(scene)
    assert error.value.code == "INVALID_SCENE"
    assert error.value.field == "spacing"
    with pytest.raises(ServiceError) as error:
        client.start(scenes.falling_block(), overrides=["numerics.courant=banana"])
    assert error.value.code == "INVALID_SCENE"
    assert "numerics.courant" in str(error.value)


def test_start_while_running_is_busy_unless_replace(service):
    client = service.client(frames=False)
    first = client.start(scenes.falling_block(end_time=1.0), lockstep=True)
    with pytest.raises(ServiceError) as error:
        client.start(scenes.falling_block())
    assert error.value.code == "BUSY"
    assert first.run_id in error.value.message
    second = client.start(scenes.falling_block(end_time=1.0), lockstep=True, replace=True)
    assert second.run_id != first.run_id
    assert client.step().step == 1  # the new run


def test_an_unstable_run_ends_as_failed_and_the_service_stays_up(service):
    client = service.client(frames=False)
    reply = client.start(scenes.escaping_block(speed=50.0))
    with pytest.raises(ServiceError) as error:
        client.wait_until_finished(reply.run_id, timeout=60)
    assert error.value.code == "FAILED"
    status = client.status()
    assert state_name(status.state) == "FAILED" and "domain" in status.reason
    # 0.1 m to the edge at 50 m/s: it fails at about 2 ms.
    assert status.time < 0.01
    again = client.start(scenes.falling_block(end_time=0.02))
    client.wait_until_finished(again.run_id, timeout=60)


def test_fluid_that_leaves_the_domain_is_counted_in_the_status(service):
    client = service.client(frames=False)
    scene = scenes.escaping_block(speed=5.0)  # 16 particles, 0.1 m from the domain's edge at 5 m/s
    scene.max_removed_fraction = 1.0  # take them all out rather than fail
    scene.output.end_time = 0.1
    reply = client.start(scene)
    client.wait_until_finished(reply.run_id, timeout=60)
    status = client.status()
    assert state_name(status.state) == "FINISHED"
    # The whole block crosses the edge by t = (0.1 + 0.04) / 5 = 0.028 s, long before the end.
    assert status.counts.removed == 16 and status.counts.fluid == 0


def test_a_scene_over_max_particles_is_refused(start_service):
    service = start_service("--max-particles", "50")
    client = service.client(frames=False)
    with pytest.raises(ServiceError) as error:
        client.start(scenes.falling_block(n=8))  # 64 particles
    assert error.value.code == "TOO_MANY_PARTICLES"
    assert "64" in error.value.message
    client.start(scenes.falling_block(n=7, end_time=0.01))  # 49 particles are fine


def test_a_repeated_request_id_is_answered_with_the_same_reply_once_executed(service):
    client = service.client(frames=False)
    client.start(scenes.falling_block(end_time=1.0), lockstep=True)
    bus, replies = raw_replies(service)
    command = Command()
    command.request_id = 4242
    command.client_id = "repeat-test"
    command.run_id = client.run_id
    command.sent_us = time.time_ns() // 1000
    command.step.steps = 2
    signed = service.key().sign("SMPS_COMMAND", command.SerializeToString())
    with bus:
        for _ in range(3):  # the very same bytes, as a lost reply makes a client send them
            bus.publish("SMPS_COMMAND", signed)
            bus.handle_for(0.3)
    mine = [r for r in replies if r.client_id == "repeat-test"]
    assert len(mine) == 3
    assert all(r.SerializeToString() == mine[0].SerializeToString() for r in mine)
    assert mine[0].result.step == 2
    assert client.status().step == 2


def test_commands_that_need_a_run_and_bad_arguments(service):
    client = service.client(frames=False)
    with pytest.raises(ServiceError) as error:
        client.pause(run_id="no-such-run")
    assert error.value.code == "NO_RUN"
    with pytest.raises(ValueError):
        client.pause()  # the client knows no run to name
    client.start(scenes.falling_block(end_time=1.0), lockstep=True)
    with pytest.raises(ServiceError) as error:
        client.step(steps=0)
    assert error.value.code == "INVALID_ARGUMENT" and error.value.field == "step.steps"
    with pytest.raises(ServiceError) as error:
        client.set(overrides=["spacing=0.02"])
    assert error.value.code == "INVALID_ARGUMENT" and error.value.field == "spacing"
    with pytest.raises(ServiceError) as error:
        client.set_wall_motion("no_such_group", (1.0, 0.0))
    assert error.value.code == "INVALID_ARGUMENT"


def test_sigint_stops_the_run_and_exits_zero(start_service, tmp_path):
    service = start_service("--record", str(tmp_path / "runs"))
    client = service.client(frames=False)
    reply = client.start(scenes.falling_block(end_time=1.0), lockstep=True)
    client.step(steps=5)
    client.close()
    assert service.stop(sig=signal.SIGINT) == 0
    run_json = (tmp_path / "runs" / reply.run_id / "run.json").read_text()
    assert '"stopped"' in run_json and '"steps": 5' in run_json
