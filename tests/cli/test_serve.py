"""``hullab serve``: one process tree (API + a real Celery worker) that prints its URL once
both answer, seeds the demo hulls, and stops completely on SIGTERM and on Ctrl-C (SIGINT)."""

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

import pytest


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stat(pid: int) -> tuple[str, int] | None:
    """(state, parent pid) from /proc (no dependency on procps being installed)."""
    try:
        text = open(f"/proc/{pid}/stat").read()
    except OSError:
        return None
    fields = text[text.rindex(")") + 2:].split()
    return fields[0], int(fields[1])


def _children(pid: int) -> list[int]:
    """All descendants of ``pid``."""
    table = {int(d): _stat(int(d)) for d in os.listdir("/proc") if d.isdigit()}
    found, frontier = [], [pid]
    while frontier:
        parent = frontier.pop()
        for child, st in table.items():
            if st is not None and st[1] == parent:
                found.append(child)
                frontier.append(child)
    return found


def _alive(pid: int) -> bool:
    st = _stat(pid)
    return st is not None and st[0] != "Z"  # a zombie has exited


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_serve_prints_url_seeds_demo_hulls_and_stops_cleanly(tmp_path, sig):
    """Reference: the issue's promise. The URL line appears only when health is ``ok`` (API and
    worker ready); the demo hulls are listed; after the signal the serve process and every
    child (the Celery worker) are gone within 30 s."""
    port = _free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith("HULLAB_")}
    proc = subprocess.Popen(
        [sys.executable, "-m", "hullab.cli", "serve", "--port", str(port), "--data-dir", str(tmp_path)],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, text=True,
    )
    try:
        deadline = time.monotonic() + 120
        line = ""
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            if "hullab running at" in line or not line:
                break
        assert f"http://127.0.0.1:{port}/" in line, line
        assert "no worker heartbeat" not in line
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/v1/health", timeout=5) as r:
            assert json.loads(r.read())["status"] == "ok"
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/v1/hulls", timeout=5) as r:
            names = [h["name"] for h in json.loads(r.read())["hulls"]]
        assert any("containership" in n for n in names) and len(names) >= 6
        children = _children(proc.pid)
        assert children, "expected a worker child process"
        proc.send_signal(sig)
        proc.wait(timeout=30)
        time.sleep(0.5)
        assert not [c for c in children if _alive(c)], "worker left running after serve exited"
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def _get(url: str) -> dict:
    try:
        with urllib.request.urlopen(url, timeout=5) as r:
            return json.loads(r.read())
    except urllib.error.HTTPError as exc:  # /health answers 503 while degraded
        return json.loads(exc.read())


def test_serve_restarts_a_worker_killed_with_sigkill(tmp_path):
    """Issue 12: SIGKILL of the worker left a zombie and a server saying 503 for ever. serve now
    reaps it (no zombie child), starts a new worker within the back-off, health is ``ok`` again
    and a job submitted afterwards succeeds (a KN table of the demo box barge)."""
    port = _free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith("HULLAB_")}
    proc = subprocess.Popen(
        [sys.executable, "-m", "hullab.cli", "serve", "--port", str(port), "--data-dir", str(tmp_path)],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, text=True,
    )
    base = f"http://127.0.0.1:{port}/api/v1"
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and "hullab running at" not in proc.stdout.readline():
            pass
        workers = [c for c in _children(proc.pid) if _stat(c)[1] == proc.pid]
        assert len(workers) == 1, workers
        os.kill(workers[0], signal.SIGKILL)
        deadline = time.monotonic() + 90
        replaced = []
        while time.monotonic() < deadline:
            replaced = [c for c in _children(proc.pid) if _stat(c) and _stat(c)[1] == proc.pid and c != workers[0]]
            if replaced and _get(f"{base}/health").get("worker") == "ok":
                break
            time.sleep(0.5)
        assert replaced, "no new worker was started"
        assert _stat(workers[0]) is None, "the killed worker was left as a zombie"
        assert _get(f"{base}/health")["status"] == "ok"

        hulls = _get(f"{base}/hulls")["hulls"]
        box = next(h for h in hulls if h["name"].startswith("Box barge"))
        body = json.dumps({"kind": "kn", "params": {"hull_id": box["id"], "drafts_m": [1.0, 1.5]}}).encode()
        request = urllib.request.Request(f"{base}/jobs", data=body, headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=10) as r:
            submitted = json.loads(r.read())
        assert submitted["worker"] == "ok" and "warning" not in submitted
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            job = _get(f"{base}/jobs/{submitted['job_id']}")
            if job["status"] in ("succeeded", "failed"):
                break
            time.sleep(0.3)
        assert job["status"] == "succeeded", job
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
