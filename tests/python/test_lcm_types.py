"""The status, diagnostics and log channels as lcm-gen types: a run recorded by
Debian's lcm-logger decodes with lcm-gen's own Python classes (what lcm-spy
does with the Java ones, without a display), and says the same as the
protobuf messages published beside them."""

import shutil
import zipfile
from pathlib import Path

import pytest

import scenes
from conftest import binary, record_with_lcm_logger
from smps import EventLog, read_log
from smps.messages import state_name

smpslcm = pytest.importorskip("smpslcm", reason="lcm-gen Python types are built into the build tree")


def record(service, tmp_path):
    path = tmp_path / "run.lcm"
    reply = record_with_lcm_logger(service, path, lambda client: client.start(
        scenes.falling_block(n=6, end_time=0.05), publish={"frames": False}))
    return path, reply.run_id


def lcm_events(path, channel):
    with EventLog(str(path), "r") as log:
        return [event.data for event in log if event.channel == channel]


def test_a_recording_decodes_with_the_lcm_gen_types_and_matches_the_protobuf(service, tmp_path):
    path, run_id = record(service, tmp_path)
    protobuf = read_log(str(path))
    prefix = "SMPS"

    statuses = [smpslcm.status_t.decode(d) for d in lcm_events(path, prefix + "_STATUS_LCM")]
    assert statuses, "no status_t on " + prefix + "_STATUS_LCM"
    by_sequence = {s.sequence: s for s in protobuf.statuses}
    matched = 0
    for s in statuses:
        p = by_sequence.get(s.sequence)
        if p is None:
            continue
        matched += 1
        assert s.state == state_name(p.state)
        assert s.run_id == p.run_id
        assert s.step == p.step
        assert s.time == p.time
    assert matched >= len(statuses) // 2
    assert statuses[-1].state == "FINISHED" and statuses[-1].run_id == run_id

    rows = [smpslcm.diagnostics_t.decode(d) for d in lcm_events(path, prefix + "_DIAG_LCM")]
    table = protobuf.diagnostics_table(run_id)
    assert [r.frame for r in rows if r.run_id == run_id] == list(range(len(table["time"])))
    for r in rows:
        assert r.count == len(r.names) == len(r.values)
        proto = [d for d in protobuf.diagnostics if d.run_id == r.run_id and d.frame == r.frame]
        assert proto and list(proto[0].names) == list(r.names) and list(proto[0].values) == list(r.values)

    logs = [smpslcm.log_t.decode(d) for d in lcm_events(path, prefix + "_LOG_LCM")]
    assert {(l.level, l.message) for l in logs} == {(l.level, l.message) for l in protobuf.logs}


def test_the_java_types_for_lcm_spy_are_built():
    if shutil.which("javac") is None:
        pytest.fail("no JDK, so no jar for lcm-spy: scripts/setup installs default-jdk-headless")
    jar = Path(binary("smps-run")).parent.parent / "share" / "java" / "smps-lcm-types.jar"
    assert jar.exists(), f"{jar} not built"
    names = set(zipfile.ZipFile(jar).namelist())
    for t in ("status_t", "diagnostics_t", "log_t"):
        assert f"smpslcm/{t}.class" in names
