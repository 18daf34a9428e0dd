"""smps-ctl as a user runs it: exit codes and the service's messages."""

import json
import os
import subprocess
import time

from google.protobuf import text_format

import scenes
from conftest import binary, next_port, url_for
from smps import read_log


def ctl(service_url, *args, timeout=120):
    return subprocess.run([binary("smps-ctl"), "--lcm-url", service_url, "--timeout", "5", *args],
                          capture_output=True, text=True, timeout=timeout)


def scene_file(tmp_path, scene):
    path = tmp_path / "scene.pbtxt"
    path.write_text(text_format.MessageToString(scene))
    return str(path)


def test_ping_status_and_a_waited_run(service, tmp_path):
    assert ctl(service.url, "ping").returncode == 0
    path = scene_file(tmp_path, scenes.falling_block(end_time=0.03))
    record = tmp_path / "record"
    done = ctl(service.url, "start", path, "--wait", "--record-dir", str(record))
    assert done.returncode == 0, done.stderr
    assert "finished" in done.stdout
    status = ctl(service.url, "status", "--json")
    assert json.loads(status.stdout)["state"] == "FINISHED"
    png = tmp_path / "plot.png"
    plotted = ctl(service.url, "plot", str(record), "-x", "time", "-y", "kinetic_energy", "-o", str(png))
    assert plotted.returncode == 0, plotted.stderr
    assert png.stat().st_size > 1000


def test_a_refused_command_exits_1_with_the_service_message(service, tmp_path):
    path = scene_file(tmp_path, scenes.falling_block())
    refused = ctl(service.url, "start", path, "--set", "numerics.courant=banana")
    assert refused.returncode == 1
    assert "INVALID_SCENE" in refused.stderr and "numerics.courant" in refused.stderr
    assert ctl(service.url, "pause").returncode == 1  # no run


def test_a_failed_run_exits_1_with_the_reason(service, tmp_path):
    path = scene_file(tmp_path, scenes.escaping_block())
    failed = ctl(service.url, "start", path, "--wait")
    assert failed.returncode == 1
    assert "domain" in failed.stderr


def test_no_service_exits_3(tmp_path):
    nobody = url_for(next_port())
    result = subprocess.run([binary("smps-ctl"), "--lcm-url", nobody, "--timeout", "1", "ping"],
                            capture_output=True, text=True, timeout=30)
    assert result.returncode == 3
    assert "no reply" in result.stderr


def test_record_writes_a_log_the_client_reads(service, tmp_path):
    log = tmp_path / "ctl.lcm"
    recorder = subprocess.Popen([binary("smps-ctl"), "--lcm-url", service.url, "record", str(log),
                                 "--until-finished", "--duration", "60"], stdout=subprocess.PIPE, text=True)
    path = scene_file(tmp_path, scenes.falling_block(end_time=0.03))
    time.sleep(0.5)  # the recorder subscribes before the run starts
    assert ctl(service.url, "start", path, "--wait").returncode == 0
    out, _ = recorder.communicate(timeout=60)
    assert recorder.returncode == 0
    recording = read_log(str(log))
    assert len(recording.diagnostics_table()["time"]) == 4  # outputs at 0, 0.01, 0.02, 0.03
    assert os.path.getsize(log) > 0
