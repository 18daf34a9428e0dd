"""Thousands of corrupted and truncated commands, thrown at a real service:
it keeps answering (every ping among them gets its reply) and stays up."""

import random
import time

import scenes
from smps.lcm import Lcm
from smps.messages import Command, Reply


def valid_commands():
    """Commands of every kind; each is given a fresh request id before it is
    corrupted (a repeated id would be answered from the cache unexecuted)."""
    commands = []
    for action in ("ping", "pause", "resume", "snapshot"):
        c = Command(request_id=1, client_id="fuzz")
        getattr(c, action).SetInParent()
        commands.append(c)
    c = Command(request_id=2, client_id="fuzz")
    c.start.scene.CopyFrom(scenes.falling_block(n=4, end_time=0.02))
    c.start.lockstep = True
    commands.append(c)
    c = Command(request_id=3, client_id="fuzz")
    c.step.steps = 2
    commands.append(c)
    c = Command(request_id=4, client_id="fuzz")
    c.set.courant = 0.1
    c.set.overrides.append("numerics.surface_beta=0.95")
    commands.append(c)
    c = Command(request_id=5, client_id="fuzz")
    c.set_wall_motion.group = "wall"
    c.set_wall_motion.velocity.x = 1.0
    commands.append(c)
    return commands


def corrupt(data: bytes, rng: random.Random) -> bytes:
    choice = rng.randrange(4)
    if choice == 0:  # truncated
        return data[: rng.randrange(len(data) + 1)]
    if choice == 1:  # bits flipped
        out = bytearray(data)
        for _ in range(rng.randint(1, 6)):
            out[rng.randrange(len(out))] ^= 1 << rng.randrange(8)
        return bytes(out)
    if choice == 2:  # random bytes
        return bytes(rng.randrange(256) for _ in range(rng.randrange(1, 200)))
    # spliced from two commands
    return data[: rng.randrange(len(data) + 1)] + bytes(rng.randrange(256) for _ in range(rng.randrange(20)))


def test_corrupted_commands_never_stop_the_service(start_service):
    # A low particle limit: a flipped spacing must not make a slow scene.
    service = start_service("--max-particles", "400")
    rng = random.Random(20240601)
    originals = valid_commands()
    replies = []
    bus = Lcm(service.url + "&recv_buf_size=4194304")

    def keep(channel, data, utime):
        reply = Reply()
        reply.ParseFromString(data)
        replies.append(reply)

    bus.subscribe("SMPS_REPLY", keep, queue_capacity=100000)
    client = service.client(frames=False)
    sent = 0
    with bus:
        for batch in range(30):
            for _ in range(100):
                command = rng.choice(originals)
                command.request_id = 1000 + sent
                bus.publish("SMPS_COMMAND", corrupt(command.SerializeToString(), rng))
                sent += 1
                bus.handle_timeout(0)
            # Between batches the service must still answer.
            client.ping(timeout=20)
            bus.handle_for(0.02)
        bus.handle_for(1.0)
    assert sent == 3000
    assert service.alive()
    # Nearly every corrupted command got a reply (UDP may lose a few).
    assert len(replies) >= 0.9 * sent, (len(replies), sent)
    status = client.status(timeout=5)
    assert time.time() * 1e6 - status.timestamp_us < 5e6  # the heartbeat is current
