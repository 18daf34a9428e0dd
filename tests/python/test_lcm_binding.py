"""The ctypes binding of liblcm: publish/subscribe in-process (memq://) and
the event-log format that lcm-logger writes."""

import pytest

from smps.lcm import EventLog, Lcm, with_receive_buffer


def test_memq_delivers_published_bytes_to_subscribers():
    received = []
    with Lcm("memq://") as bus:
        bus.subscribe("A_CHANNEL", lambda channel, data, utime: received.append((channel, data)))
        bus.subscribe("OTHER", lambda channel, data, utime: received.append(("wrong", data)))
        payload = bytes(range(256)) * 10
        bus.publish("A_CHANNEL", payload)
        bus.publish("A_CHANNEL", b"")
        bus.handle_for(0.2)
    assert received == [("A_CHANNEL", payload), ("A_CHANNEL", b"")]


def test_a_handler_that_raises_does_not_stop_dispatch():
    received = []

    def broken(channel, data, utime):
        raise ValueError("bad handler")

    with Lcm("memq://") as bus:
        bus.subscribe("X", broken)
        bus.subscribe("X", lambda c, d, u: received.append(d))
        bus.publish("X", b"1")
        bus.handle_for(0.2)
        errors = bus.take_handler_errors()
    assert received == [b"1"]
    assert len(errors) == 1 and isinstance(errors[0], ValueError)


def test_event_log_round_trip(tmp_path):
    path = str(tmp_path / "log.lcm")
    events = [("SMPS_STATUS", b"\x01\x02"), ("SMPS_FRAME", b"x" * 100000), ("OTHER", b"")]
    with EventLog(path, "w") as log:
        for i, (channel, data) in enumerate(events):
            log.write(channel, data, timestamp_us=1000 + i)
    with EventLog(path) as log:
        read = [(e.channel, e.data, e.timestamp) for e in log]
    assert read == [(c, d, 1000 + i) for i, (c, d) in enumerate(events)]


def test_reading_a_missing_log_is_an_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        EventLog(str(tmp_path / "none.lcm"))


def test_receive_buffer_is_added_to_udpm_urls_only():
    assert with_receive_buffer("udpm://239.255.76.67:7667?ttl=0", 1000) == \
        "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=1000"
    assert with_receive_buffer("udpm://239.255.76.67:7667", 1000) == "udpm://239.255.76.67:7667?recv_buf_size=1000"
    assert with_receive_buffer("udpm://h:1?recv_buf_size=5", 1000) == "udpm://h:1?recv_buf_size=5"
    assert with_receive_buffer("memq://") == "memq://"
