"""The real gyrocomp-server as a child process on a loopback port (tests only).

Python twin of tests/testutil/server_process.h: a fresh SQLite registry file
in a temporary directory, --port-file to learn the port, an optional tokens
file (mode 0600, as the server demands).
"""

import os
import subprocess
import tempfile
import time
import unittest
from typing import Optional, Sequence

import gyrocomp

ADMIN = "admin-token-0123456789abcdef"
STATION = "station-token-0123456789abc"
NAVIGATION = "nav-token-0123456789abcdefg"
TOKENS = (f"{ADMIN} admin calibration\n{STATION} station bench-py\n"
          f"{NAVIGATION} navigation ins-py\n")


def binary(name: str) -> str:
    """Path of a program under test, from $GYROCOMP_SERVER / $GYROCOMP_CLI."""
    path = os.environ.get(name, "")
    if not path or not os.access(path, os.X_OK):
        raise RuntimeError(f"${name} must name the built program (got {path!r})")
    return path


class ServerProcess:
    """Starts gyrocomp-server; stop() (or the context manager) ends it."""

    def __init__(self, tokens: Optional[str] = None, extra_args: Sequence[str] = ()) -> None:
        self._dir = tempfile.TemporaryDirectory(prefix="gyrocomp-py-")
        self.dir = self._dir.name
        self.registry = os.path.join(self.dir, "registry.db")
        port_file = os.path.join(self.dir, "port")
        self.log_path = os.path.join(self.dir, "server.log")
        args = [binary("GYROCOMP_SERVER"), "--listen", "127.0.0.1:0", "--registry",
                self.registry, "--port-file", port_file, "--log-level", "warn",
                "--shutdown-grace-s", "1"]
        if tokens is not None:
            path = os.path.join(self.dir, "tokens")
            with open(os.open(path, os.O_WRONLY | os.O_CREAT, 0o600), "w") as f:
                f.write(tokens)
            args += ["--tokens", path]
        args += list(extra_args)
        self._log = open(self.log_path, "w")
        self._process = subprocess.Popen(args, stdout=self._log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 60
        port = ""
        while time.monotonic() < deadline and self._process.poll() is None:
            if os.path.exists(port_file):
                with open(port_file) as f:
                    port = f.read().strip()
                if port:
                    break
            time.sleep(0.02)
        if not port:
            self.stop()
            with open(self.log_path) as f:
                raise RuntimeError("gyrocomp-server did not come up: " + f.read())
        self.address = f"127.0.0.1:{port}"

    def kill(self) -> None:
        """Ends the server with SIGKILL (a crash: no goodbye to its clients)."""
        if self._process.poll() is None:
            self._process.kill()
            self._process.wait()

    def stop(self) -> None:
        if self._process.poll() is None:
            self._process.terminate()
            try:
                self._process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait()
        self._log.close()
        self._dir.cleanup()

    def __enter__(self) -> "ServerProcess":
        return self

    def __exit__(self, *exc) -> None:
        self.stop()


def simulate(directory: str, serial: str, scenario: str, seed: int,
             duration_s: Optional[float] = None) -> str:
    """A simulated bench record written by `gyrocomp simulate`; returns its path."""
    path = os.path.join(directory, f"{serial}-{scenario}-{seed}.csv")
    args = [binary("GYROCOMP_CLI"), "simulate", "--serial", serial, "--scenario", scenario,
            "--seed", str(seed), "--out", path]
    if duration_s is not None:
        args += ["--duration-s", str(duration_s)]
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return path


class ServerTestCase(unittest.TestCase):
    """One server per test class (tokens file when `tokens` is set), a client
    of it without a token (`client`) and a scratch directory (`tmp`)."""

    tokens: Optional[str] = None

    @classmethod
    def setUpClass(cls) -> None:
        cls.server = ServerProcess(tokens=cls.tokens)
        cls.addClassCleanup(cls.server.stop)
        scratch = tempfile.TemporaryDirectory()
        cls.addClassCleanup(scratch.cleanup)
        cls.tmp = scratch.name
        cls.client = gyrocomp.Client(cls.server.address)
        cls.addClassCleanup(cls.client.close)
