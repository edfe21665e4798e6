"""`hullab serve` (API + a real Celery worker on SQLite) in a subprocess, for the tests that
drive the running app from outside: the browser tests and the README's commands."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STARTUP_TIMEOUT_S = 120.0


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def get_json(url: str, timeout: float = 3.0):
    with urllib.request.urlopen(url, timeout=timeout) as response:
        return json.loads(response.read())


class Server:
    """`hullab serve` in a subprocess on a free port with its own data directory."""

    def __init__(self, data_dir: Path, log_path: Path, env: dict[str, str] | None = None):
        self.extra_env = dict(env or {})
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.data_dir = data_dir
        self.log_path = log_path
        self.process: subprocess.Popen | None = None
        self._log = None

    def start(self) -> None:
        # Our own data dir only: settings from the caller's environment must not leak in.
        env = {k: v for k, v in os.environ.items() if not k.startswith("HULLAB_")}
        env["PYTHONUNBUFFERED"] = "1"
        env.update(self.extra_env)
        self._log = open(self.log_path, "wb")
        self.process = subprocess.Popen(
            [sys.executable, "-m", "hullab.cli", "serve", "--host", "127.0.0.1",
             "--port", str(self.port), "--data-dir", str(self.data_dir)],
            stdout=self._log, stderr=subprocess.STDOUT, env=env, cwd=str(ROOT),
        )
        deadline = time.monotonic() + STARTUP_TIMEOUT_S
        last = None
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"`hullab serve` exited with {self.process.returncode}:\n{self.log_tail()}")
            try:
                last = get_json(f"{self.url}/api/v1/health")  # public also when auth is required
                # "ok" once the worker has reported in: jobs can then run.
                if last.get("status") == "ok":
                    return
            except (urllib.error.URLError, ConnectionError, TimeoutError, json.JSONDecodeError, OSError):
                pass
            time.sleep(0.3)
        self.stop()
        raise RuntimeError(f"`hullab serve` not healthy after {STARTUP_TIMEOUT_S:.0f} s "
                           f"(last health: {last}):\n{self.log_tail()}")

    def log_tail(self, n: int = 60) -> str:
        try:
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return "(no log)"

    def stop(self) -> None:
        p = self.process
        if p is not None and p.poll() is None:
            p.send_signal(signal.SIGTERM)  # serve stops its worker warmly, then exits
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=10)
        if self._log:
            self._log.close()
            self._log = None
