"""One smps-run invocation with its measurements: run.json, diagnostics.csv, wall/CPU time, peak memory."""

import csv
import json
import os
import re
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass, field

TIME_BIN = "/usr/bin/time"


@dataclass
class RunResult:
    out_dir: str
    exit_code: int
    status: str                      # completed, failed, timeout, bad_input
    reason: str
    run_json: dict
    diagnostics: dict                # column name -> list of floats
    elapsed_seconds: float           # measured around the process
    cpu_seconds: float               # user + system of the process
    peak_rss_kib: int
    stderr_tail: str = ""
    extra: dict = field(default_factory=dict)

    def column(self, name):
        return self.diagnostics.get(name, [])


def read_diagnostics(path):
    cols = {}
    if not os.path.exists(path):
        return cols
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            return cols
        for name in header:
            cols[name] = []
        for row in reader:
            if len(row) != len(header):
                continue  # a row cut short by a crash
            for name, value in zip(header, row):
                try:
                    cols[name].append(float(value))
                except ValueError:
                    cols[name].append(float("nan"))
    return cols


def _parse_time_v(text):
    """Peak RSS (KiB) and user+system seconds from GNU time -v output."""
    rss = re.search(r"Maximum resident set size \(kbytes\):\s*(\d+)", text)
    user = re.search(r"User time \(seconds\):\s*([\d.]+)", text)
    system = re.search(r"System time \(seconds\):\s*([\d.]+)", text)
    cpu = (float(user.group(1)) if user else float("nan")) + (float(system.group(1)) if system else 0.0)
    return (int(rss.group(1)) if rss else -1), cpu


def _wait(pid, deadline, watch=None, out_dir=None):
    """os.wait4 with a deadline: (0, 0, None) if the process is still running then, or once watch(out_dir)
    returns True (checked every half second)."""
    next_watch = time.monotonic() + 0.5
    while True:
        got, status, usage = os.wait4(pid, os.WNOHANG)
        if got:
            return got, status, usage
        now = time.monotonic()
        if now > deadline:
            return 0, 0, None
        if watch is not None and now > next_watch:
            if watch(out_dir):
                return 0, 0, None
            next_watch = now + 0.5
        time.sleep(0.02)


def run_smps(binary, scene, out_dir, overrides, threads=1, timeout=900, env=None, watch=None):
    """Run smps-run once into out_dir (emptied first). overrides: list of "field=value".
    watch(out_dir) -> bool, if given, is polled while it runs; True stops the run (status "stopped")."""
    if os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    os.makedirs(out_dir)
    cmd = [binary, scene, "--out", out_dir, "--quiet", "--threads", str(threads)]
    for o in overrides:
        cmd += ["--set", o]
    use_time = os.access(TIME_BIN, os.X_OK)
    time_log = os.path.join(out_dir, "time.txt")
    if use_time:
        cmd = [TIME_BIN, "-v", "-o", time_log] + cmd
    run_env = dict(os.environ if env is None else env)
    # Idle OpenMP threads sleep instead of spinning: on a shared 2-core
    # machine a spinning thread steals the core the other one needs.
    run_env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    with open(os.path.join(out_dir, "command.txt"), "w") as f:
        f.write(" ".join(cmd) + "\n")
    t0 = time.monotonic()
    timed_out = False
    with open(os.path.join(out_dir, "stderr.txt"), "w") as err:
        # Own session, so that a timeout stops smps-run and not only /usr/bin/time.
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, env=run_env, start_new_session=True)
        pid, status, usage = _wait(proc.pid, t0 + timeout, watch, out_dir)
        if not pid:
            timed_out = time.monotonic() > t0 + timeout
            os.killpg(proc.pid, signal.SIGTERM)  # smps-run then writes status "stopped"
            pid, status, usage = _wait(proc.pid, time.monotonic() + 30)
            if not pid:
                os.killpg(proc.pid, signal.SIGKILL)
                pid, status, usage = os.wait4(proc.pid, 0)
    elapsed = time.monotonic() - t0
    code = os.waitstatus_to_exitcode(status)
    if use_time and os.path.exists(time_log):
        with open(time_log) as f:
            rss, cpu = _parse_time_v(f.read())
    elif usage is not None:
        rss, cpu = usage.ru_maxrss, usage.ru_utime + usage.ru_stime
    else:
        rss, cpu = -1, float("nan")
    run_json = {}
    rj = os.path.join(out_dir, "run.json")
    if os.path.exists(rj):
        try:
            with open(rj) as f:
                run_json = json.load(f)
        except json.JSONDecodeError:
            run_json = {}
    with open(os.path.join(out_dir, "stderr.txt")) as f:
        stderr_tail = f.read()[-2000:]
    if timed_out:
        status_text, reason = "timeout", f"stopped after {timeout} s"
    elif code == 130 and watch is not None:
        status_text, reason = "stopped", "stopped at the first instability"
    elif code == 2:
        status_text, reason = "bad_input", stderr_tail.strip().splitlines()[-1] if stderr_tail.strip() else ""
    else:
        status_text = run_json.get("status", "failed" if code else "completed")
        reason = run_json.get("reason", "")
    return RunResult(out_dir=out_dir, exit_code=code, status=status_text, reason=reason, run_json=run_json,
                     diagnostics=read_diagnostics(os.path.join(out_dir, "diagnostics.csv")),
                     elapsed_seconds=elapsed, cpu_seconds=cpu, peak_rss_kib=rss, stderr_tail=stderr_tail)
