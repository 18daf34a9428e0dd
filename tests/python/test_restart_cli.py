"""smps-run's checkpoints as a user meets them: a run stopped (by
--stop-at-step, SIGTERM, or killed after a periodic checkpoint) and resumed
with --resume leaves the same output folder, byte for byte, as the run
straight through (diagnostics.csv, every frame, frames.pvd), for SMPS and MPS,
with a fixed and a moving piston; a checkpoint that is damaged or does not
match the scene is refused with a message naming the file, and changes
nothing."""

import json
import os
import signal
import subprocess
import time

import pytest
from google.protobuf import text_format

import scenes
from smps.v1 import scene_pb2
from conftest import binary


def piston_scene(tmp_path, method, moving, frame_format="VTU", end_time=0.06, name="scene.pbtxt"):
    """Water beside a piston; lists rebuilt and particles reordered often
    (reorder_interval 2), so that a resumed run must do both at the same
    steps as the straight one."""
    scene = scenes.tank_with_piston(spacing=0.01, depth=0.1, end_time=end_time, interval=0.01)
    scene.numerics.method = scene_pb2.Method.Value(method)
    scene.numerics.reorder_interval = 2
    scene.output.frame_format = scene_pb2.FrameFormat.Value(frame_format)
    if moving:
        scene.walls[1].velocity.x = 0.3
    path = tmp_path / name
    path.write_text(text_format.MessageToString(scene))
    return str(path)


def smps_run(*args, timeout=240):
    return subprocess.run([binary("smps-run"), "--threads", "1", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def folder_files(folder):
    """Every file of an output folder but run.json (wall times), by relative path."""
    files = {}
    for root, _dirs, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            relative = os.path.relpath(path, folder)
            if relative != "run.json":
                with open(path, "rb") as f:
                    files[relative] = f.read()
    return files


def assert_same_folders(straight, resumed):
    a, b = folder_files(straight), folder_files(resumed)
    assert sorted(a) == sorted(b)
    for name in a:
        assert a[name] == b[name], f"{name} differs between the straight and the resumed run"
    ja = json.loads((straight / "run.json").read_text())
    jb = json.loads((resumed / "run.json").read_text())
    assert jb["status"] == "completed"
    for key in ("steps", "sim_time", "frames", "particles", "scene", "method", "ppe_setups"):
        assert ja[key] == jb[key], key


@pytest.mark.parametrize("method", ["SMPS", "MPS"])
@pytest.mark.parametrize("moving", [False, True], ids=["fixed", "moving"])
def test_stopped_and_resumed_is_the_straight_run(tmp_path, method, moving):
    scene = piston_scene(tmp_path, method, moving)
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    done = smps_run(scene, "--out", straight, "--quiet")
    assert done.returncode == 0, done.stderr
    steps = json.loads((straight / "run.json").read_text())["steps"]
    assert steps > 20

    stopped = smps_run(scene, "--out", resumed, "--stop-at-step", steps // 2 + 1, "--quiet")
    assert stopped.returncode == 130, stopped.stderr
    assert "continue with smps-run --resume" in stopped.stderr
    assert (resumed / "checkpoint.smps").is_file()
    record = json.loads((resumed / "run.json").read_text())
    assert record["status"] == "stopped" and record["steps"] == steps // 2 + 1

    again = smps_run("--resume", resumed)
    assert again.returncode == 0, again.stderr
    assert f"resuming at step {steps // 2 + 1}" in again.stderr
    assert not (resumed / "checkpoint.smps").exists(), "a completed run leaves no checkpoint"
    assert_same_folders(straight, resumed)


def test_a_3d_run_resumes_bit_for_bit_too(tmp_path):
    """The 3D tank (coarsened to 1,000 particles) through the same checkpoint path."""
    scene = os.path.join(os.path.dirname(__file__), "..", "..", "scenes", "hydrostatic_3d.pbtxt")
    sets = ["--set", "spacing=0.02", "--set", "output.end_time=0.02", "--set", "output.output_interval=0.01"]
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    assert smps_run(scene, *sets, "--out", straight, "--quiet").returncode == 0
    assert smps_run(scene, *sets, "--out", resumed, "--stop-at-step", 8, "--quiet").returncode == 130
    again = smps_run("--resume", resumed, "--quiet")
    assert again.returncode == 0, again.stderr
    assert_same_folders(straight, resumed)


def test_csv_frames_continue_too(tmp_path):
    scene = piston_scene(tmp_path, "SMPS", True, frame_format="CSV")
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    assert smps_run(scene, "--out", straight, "--quiet").returncode == 0
    assert smps_run(scene, "--out", resumed, "--stop-at-step", 17, "--quiet").returncode == 130
    # Resumed with the scene given again: it must be the checkpoint's.
    again = smps_run(scene, "--resume", resumed, "--quiet")
    assert again.returncode == 0, again.stderr
    assert_same_folders(straight, resumed)


# The runs that a signal or a kill interrupts last 1 s of simulated time (about 2 s of wall time), far
# longer than the interruption takes to arrive, so that it always lands mid-run; the piston stays put (moving
# at 0.3 m/s for 1 s it would reach the tank wall; moving pistons are resumed in the tests above).
LONG_RUN = 1.0


def start_in_background(scene, out, *extra):
    return subprocess.Popen([binary("smps-run"), "--threads", "1", scene, "--out", str(out), *map(str, extra)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for(predicate, timeout=120):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not predicate():
        time.sleep(0.01)


def test_sigterm_leaves_a_checkpoint_to_resume_from(tmp_path):
    scene = piston_scene(tmp_path, "SMPS", False, end_time=LONG_RUN)
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    assert smps_run(scene, "--out", straight, "--quiet").returncode == 0
    process = start_in_background(scene, resumed)
    diagnostics = resumed / "diagnostics.csv"
    wait_for(lambda: diagnostics.exists() and len(diagnostics.read_text().splitlines()) >= 6)
    process.send_signal(signal.SIGTERM)
    _out, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    assert "checkpoint at step" in err
    again = smps_run("--resume", resumed, "--quiet")
    assert again.returncode == 0, again.stderr
    assert_same_folders(straight, resumed)


def test_killed_run_resumes_from_its_last_periodic_checkpoint(tmp_path):
    """Frames and rows written after the checkpoint are cut and written again."""
    scene = piston_scene(tmp_path, "MPS", False, end_time=LONG_RUN)
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    assert smps_run(scene, "--out", straight, "--quiet").returncode == 0
    process = start_in_background(scene, resumed, "--checkpoint-every", 25)
    checkpoint = resumed / "checkpoint.smps"
    wait_for(checkpoint.exists)
    time.sleep(0.3)  # past the checkpoint: frames and rows it does not cover
    process.kill()   # no handler runs: a crash
    process.communicate(timeout=60)
    assert process.returncode == -signal.SIGKILL, "the run ended before it was killed"
    assert checkpoint.exists()
    again = smps_run("--resume", resumed, "--quiet")
    assert again.returncode == 0, again.stderr
    assert_same_folders(straight, resumed)


def test_a_checkpoint_left_half_written_is_cleared_on_resume(tmp_path):
    """A run killed while writing a checkpoint leaves its temporary beside the previous, whole one."""
    scene = piston_scene(tmp_path, "SMPS", True)
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    assert smps_run(scene, "--out", straight, "--quiet").returncode == 0
    assert smps_run(scene, "--out", resumed, "--stop-at-step", 17, "--quiet").returncode == 130
    (resumed / "checkpoint.smps.tmp").write_bytes(b"SMPSCKPT, cut short")
    again = smps_run("--resume", resumed)
    assert again.returncode == 0, again.stderr
    assert "did not finish writing" in again.stderr
    assert_same_folders(straight, resumed)


@pytest.fixture
def stopped_run(tmp_path):
    scene = piston_scene(tmp_path, "SMPS", False)
    out = tmp_path / "run"
    assert smps_run(scene, "--out", out, "--stop-at-step", 12, "--quiet").returncode == 130
    return scene, out


def snapshot(folder):
    return {name: data for name, data in folder_files(folder).items()} | {
        "run.json": (folder / "run.json").read_bytes()}


def _truncate(data):
    return data[: len(data) // 2], "truncated: {} bytes, the header announces {}".format(len(data) // 2, len(data))


def _flip_a_bit(data):
    damaged = bytearray(data)
    damaged[len(data) // 3] ^= 0x10
    return bytes(damaged), "damaged: the payload's CRC-32 is"


@pytest.mark.parametrize("damage", [_truncate, _flip_a_bit], ids=["truncated", "flipped"])
def test_a_damaged_checkpoint_is_refused_and_nothing_changes(stopped_run, damage):
    _scene, out = stopped_run
    checkpoint = out / "checkpoint.smps"
    data, expected = damage(checkpoint.read_bytes())
    checkpoint.write_bytes(data)
    before = snapshot(out)
    refused = smps_run("--resume", out)
    assert refused.returncode == 2
    assert f"{checkpoint}: {expected}" in refused.stderr
    assert snapshot(out) == before


def test_a_file_that_is_not_a_checkpoint_or_of_another_version_is_refused(stopped_run):
    _scene, out = stopped_run
    checkpoint = out / "checkpoint.smps"
    data = bytearray(checkpoint.read_bytes())
    checkpoint.write_bytes(b"name: \"not a checkpoint\"\n")
    refused = smps_run("--resume", out)
    assert refused.returncode == 2
    assert "not a checkpoint (its first bytes are not the magic number SMPSCKPT)" in refused.stderr
    data[8] = 7  # format version 7
    checkpoint.write_bytes(bytes(data))
    refused = smps_run("--resume", out)
    assert refused.returncode == 2
    assert f"{checkpoint}: checkpoint format version 7; this smps" in refused.stderr
    os.remove(checkpoint)
    refused = smps_run("--resume", out)
    assert refused.returncode == 2
    assert f"{checkpoint}: cannot read it" in refused.stderr


def test_another_scene_is_refused(stopped_run, tmp_path):
    scene, out = stopped_run
    refused = smps_run(scene, "--set", "gravity.y=-9.8", "--resume", out)
    assert refused.returncode == 2
    assert "was written for another scene" in refused.stderr
    refused = smps_run("--resume", out, "--out", tmp_path / "elsewhere")
    assert refused.returncode == 2
    assert "a resumed run continues in the folder of its checkpoint" in refused.stderr


def test_a_folder_that_lost_its_rows_is_refused(stopped_run):
    _scene, out = stopped_run
    diagnostics = out / "diagnostics.csv"
    lines = diagnostics.read_text().splitlines(keepends=True)
    diagnostics.write_text("".join(lines[:1]))
    before = snapshot(out)
    refused = smps_run("--resume", out)
    assert refused.returncode == 2
    assert f"{diagnostics}: has 0 rows, but the checkpoint was written after {len(lines) - 1}" in refused.stderr
    assert snapshot(out) == before
