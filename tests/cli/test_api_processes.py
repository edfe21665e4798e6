"""``hullab api --processes N`` (issue 12, "Load"): one Python process serves about 150
requests/s, so the API runs as N processes on one port. Reference: the single-process API's
behaviour. Checks: the demo hulls are seeded once (each name once), every request answers 200
across fresh connections, a process killed with SIGKILL is replaced and the API keeps
answering, and SIGTERM stops the parent and every process it spawned within 30 s.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import urllib.request

from hullab.physics.hull.library import demo_hulls
from tests.cli.test_serve import _alive, _children, _free_port, _get


def _api_processes(parent: int) -> list[int]:
    out = []
    for pid in _children(parent):
        try:
            cmdline = open(f"/proc/{pid}/cmdline", "rb").read()
        except OSError:
            continue
        if b"spawn_main" in cmdline and _alive(pid):
            out.append(pid)
    return out


def _wait(predicate, timeout_s: float):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.3)
    return predicate()


def test_api_processes_share_the_port_and_are_supervised(tmp_path):
    port = _free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith("HULLAB_")}
    proc = subprocess.Popen([sys.executable, "-m", "hullab.cli", "api", "--port", str(port), "--processes", "2",
                             "--data-dir", str(tmp_path)], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, env=env)
    base = f"http://127.0.0.1:{port}/api/v1"

    def hull_names():
        try:
            return [h["name"] for h in _get(f"{base}/hulls")["hulls"]]
        except OSError:
            return None

    try:
        names = _wait(hull_names, 120)
        assert sorted(names) == sorted(h.name for h in demo_hulls())  # seeded once, not per process
        first = _wait(lambda: len(_api_processes(proc.pid)) == 2 and _api_processes(proc.pid), 60)
        assert first and len(first) == 2, _children(proc.pid)
        for _ in range(20):  # a new connection each: the kernel spreads them over the processes
            with urllib.request.urlopen(f"{base}/hulls/1", timeout=10) as r:
                assert r.status == 200

        os.kill(first[0], signal.SIGKILL)
        replaced = _wait(lambda: [p for p in _api_processes(proc.pid) if p not in first], 60)
        assert replaced, "the killed API process was not replaced"
        assert _wait(lambda: hull_names() == names, 30)

        everyone = _children(proc.pid)
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=30)
        time.sleep(0.5)
        assert not [p for p in everyone if _alive(p)], "API processes left running"
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
