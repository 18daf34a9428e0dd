"""Fixtures: each test starts its own smps-service on its own udpm port
(multicast on loopback, ttl=0) with a key of its own, a scene root (the
shipped scenes) and a record root in the test's folder, and checks at the end
that it is still alive and exits 0 on SIGTERM, whatever the test threw at it.
Traffic goes to this machine only."""

import itertools
import os
import signal
import subprocess
import sys
import time

import pytest

sys.path.insert(0, os.path.dirname(__file__))  # scenes.py

from smps import Client  # noqa: E402
from smps.auth import BusKey  # noqa: E402

SMPS_BIN = os.environ.get("SMPS_BIN", "")
SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

_port_counter = itertools.count()


def next_port() -> int:
    # Distinct per process and per test, so that tests running in parallel
    # (ctest -j) do not hear each other.
    return 20000 + (os.getpid() * 97 + next(_port_counter) * 13) % 30000


def url_for(port: int) -> str:
    return f"udpm://239.255.76.67:{port}?ttl=0"


def binary(name: str) -> str:
    path = os.path.join(SMPS_BIN, name)
    if not SMPS_BIN or not os.access(path, os.X_OK):
        pytest.fail(f"{name} not found: set SMPS_BIN to the build's bin folder (ctest does)")
    return path


def make_key(path) -> str:
    """A new private key file at `path`."""
    BusKey.load_or_create(str(path))
    return str(path)


class ServiceProcess:
    def __init__(self, args, folder, index, port=None, key_file=None, roots=True):
        self.port = port or next_port()
        self.url = url_for(self.port)
        self.log_path = folder / f"service-{index}.log"
        self.key_file = key_file or make_key(folder / f"service-{index}.key")
        self.record_root = folder / f"records-{index}"
        self.scene_root = os.path.join(SOURCE_DIR, "scenes")
        self._log = open(self.log_path, "w")
        # One OpenMP thread: the tests share two cores with other tests.
        command = [binary("smps-service"), "--lcm-url", self.url, "--threads", "1", "--key-file", self.key_file]
        if roots:
            command += ["--scene-root", self.scene_root, "--record-root", str(self.record_root)]
        self.process = subprocess.Popen(command + list(args), stdout=self._log, stderr=subprocess.STDOUT)
        self.clients = []
        self.exit_code = None  # once stopped

    def client(self, **kwargs) -> Client:
        kwargs.setdefault("key_file", self.key_file)
        client = Client(self.url, **kwargs)
        self.clients.append(client)
        return client

    def key(self) -> BusKey:
        return BusKey.load(self.key_file)

    def memory(self) -> dict:
        """VmRSS and VmHWM (the peak) of the service, in MB."""
        figures = {}
        with open(f"/proc/{self.process.pid}/status") as f:
            for line in f:
                name, _, value = line.partition(":")
                if name in ("VmRSS", "VmHWM"):
                    figures[name] = int(value.split()[0]) / 1024.0
        return figures

    def alive(self) -> bool:
        return self.process.poll() is None

    def wait_exit(self, timeout: float) -> int:
        """The exit code of a service that ends by itself (None if it did not)."""
        try:
            self.exit_code = self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            return None
        self._log.close()
        return self.exit_code

    def stop(self, sig=signal.SIGTERM, timeout=30.0) -> int:
        if self.exit_code is not None:
            return self.exit_code
        for client in self.clients:
            client.close()
        if self.alive():
            self.process.send_signal(sig)
        try:
            self.exit_code = self.process.wait(timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
            self.exit_code = -9
        self._log.close()
        return self.exit_code

    def log(self) -> str:
        with open(self.log_path) as f:
            return f.read()


@pytest.fixture
def start_service(tmp_path):
    """start_service(*args) -> a ServiceProcess answering pings."""
    started = []

    def start(*args, ping=True, **kwargs):
        service = ServiceProcess(list(args), tmp_path, len(started), **kwargs)
        started.append(service)
        if ping:
            with Client(service.url, frames=False, key_file=service.key_file) as probe:
                probe.ping(timeout=20)
        return service

    yield start
    for service in started:
        if service.exit_code is not None:  # ended by the test, which checked how
            continue
        assert service.alive(), f"smps-service died:\n{service.log()}"
        code = service.stop()
        assert code == 0, f"smps-service exited {code} on SIGTERM:\n{service.log()}"


@pytest.fixture
def service(start_service):
    return start_service()


def wait_until(predicate, timeout=10.0, interval=0.05):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(interval)
    return predicate()


def record_with_lcm_logger(service, path, start_run):
    """Records every channel of `service` with Debian's lcm-logger into `path` while `start_run(client)` starts a
    run, which is waited for; returns its start reply."""
    import shutil

    logger_binary = shutil.which("lcm-logger")
    if logger_binary is None:
        pytest.fail("lcm-logger not found (Debian package liblcm-bin, installed by scripts/setup)")
    logger = subprocess.Popen([logger_binary, "-q", "-f", f"--lcm-url={service.url}", str(path)])
    try:
        time.sleep(0.5)  # the logger subscribes before the run starts
        client = service.client(frames=False)
        reply = start_run(client)
        client.wait_until_finished(reply.run_id, timeout=60)
        time.sleep(0.5)  # the last messages reach the logger
    finally:
        logger.send_signal(signal.SIGINT)
        logger.wait(10)
    return reply
