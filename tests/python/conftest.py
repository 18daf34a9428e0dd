"""Fixtures: each test starts its own smps-service on its own udpm port
(multicast on loopback, ttl=0), and checks at the end that it is still
alive and exits 0 on SIGTERM, whatever the test threw at it."""

import itertools
import os
import signal
import subprocess
import sys
import time

import pytest

sys.path.insert(0, os.path.dirname(__file__))  # scenes.py

from smps import Client  # noqa: E402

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


class ServiceProcess:
    def __init__(self, args, log_path):
        self.port = next_port()
        self.url = url_for(self.port)
        self.log_path = log_path
        self._log = open(log_path, "w")
        # One OpenMP thread: the tests share two cores with other tests.
        command = [binary("smps-service"), "--lcm-url", self.url, "--threads", "1", *args]
        self.process = subprocess.Popen(command, stdout=self._log, stderr=subprocess.STDOUT)
        self.clients = []
        self.exit_code = None  # once stopped

    def client(self, **kwargs) -> Client:
        client = Client(self.url, **kwargs)
        self.clients.append(client)
        return client

    def alive(self) -> bool:
        return self.process.poll() is None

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

    def start(*args):
        service = ServiceProcess(list(args), tmp_path / f"service-{len(started)}.log")
        started.append(service)
        with Client(service.url, frames=False) as probe:
            probe.ping(timeout=20)
        return service

    yield start
    for service in started:
        if service.exit_code is None:  # not stopped by the test itself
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
