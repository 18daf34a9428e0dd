"""A run recorded by Debian's lcm-logger, read back by the client."""

import numpy as np

import scenes
from conftest import record_with_lcm_logger
from smps import read_log
from smps.messages import state_name

G = 9.81


def test_lcm_logger_records_a_run_that_the_client_reads_back(service, tmp_path):
    path = tmp_path / "run.lcm"
    reply = record_with_lcm_logger(service, path, lambda client: client.start(
        scenes.falling_block(n=6, end_time=0.05), publish={"precision": "FLOAT64"}))

    recording = read_log(str(path))
    assert recording.undecodable == 0
    assert reply.run_id in recording.run_ids()
    table = recording.diagnostics_table(reply.run_id)
    # Outputs every 0.01 s up to 0.05 s: rows 0..5, in time order.
    np.testing.assert_allclose(table["time"], [0.0, 0.01, 0.02, 0.03, 0.04, 0.05], atol=1e-12)
    frames = recording.frames_of(reply.run_id)
    assert frames and frames[-1].frame == 5
    for frame in frames:
        assert frame.count == 36
        np.testing.assert_allclose(frame["v"], -G * frame.time, atol=1e-9)
    states = [state_name(s.state) for s in recording.statuses if s.run_id == reply.run_id]
    assert states[-1] == "FINISHED"
    assert any(r.run_id == reply.run_id and r.request_id == reply.request_id for r in recording.replies)
    assert any(c.WhichOneof("action") == "start" for c in recording.commands)
