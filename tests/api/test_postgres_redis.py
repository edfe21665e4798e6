"""The deployment stack without Docker: PostgreSQL + Redis on loopback, a worker subprocess.

Needs the Debian ``postgresql`` and ``redis-server`` binaries (``.ci/run`` installs them); without
them the fixtures fail, saying what to install. Each server gets a temporary directory and a free
port and is stopped afterwards.
"""

from __future__ import annotations

import os
import pwd
import shutil
import socket
import subprocess
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from hullab.api.main import create_app
from hullab.config import Settings

from tests.conftest import wait_for_job, worker_subprocess

pytestmark = pytest.mark.worker


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_for_port(port: int, timeout_s: float = 30.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
            return
        except OSError:
            time.sleep(0.1)
    raise AssertionError(f"nothing listening on port {port}")


def pg_bin(name: str) -> str | None:
    """A PostgreSQL server binary: Debian's newest /usr/lib/postgresql/N/bin, else on PATH."""
    found = sorted(Path("/usr/lib/postgresql").glob(f"*/bin/{name}"))
    return str(found[-1]) if found else shutil.which(name)


INITDB, PG_CTL, REDIS = pg_bin("initdb"), pg_bin("pg_ctl"), shutil.which("redis-server")


def _need(binary: str | None, what: str) -> str:
    if binary is None:
        pytest.fail(f"{what} is not installed: apt-get install postgresql redis-server (.ci/run does)", pytrace=False)
    return binary


@contextmanager
def running_postgres():
    """A throw-away cluster (its URL). PostgreSQL refuses to run as root, so as root use the
    postgres user. Also used by benchmarks/load.py."""
    _need(INITDB and PG_CTL, "PostgreSQL (initdb, pg_ctl)")
    as_root = os.geteuid() == 0
    run_as = ["runuser", "-u", "postgres", "--"] if as_root else []
    # Not under tmp_path: pytest's root-owned 0700 tmp dirs are not traversable by "postgres".
    data_dir = Path(tempfile.mkdtemp(prefix="hullab-pg-"))
    if as_root:
        user = pwd.getpwnam("postgres")
        os.chown(data_dir, user.pw_uid, user.pw_gid)
    port = _free_port()
    subprocess.run([*run_as, INITDB, "-D", str(data_dir / "db"), "-U", "hullab", "--auth=trust",
                    "-E", "UTF8"], check=True, capture_output=True)
    subprocess.run([*run_as, PG_CTL, "-D", str(data_dir / "db"), "-l", str(data_dir / "log"), "-w",
                    "-o", f"-p {port} -k {data_dir} -c listen_addresses=127.0.0.1", "start"],
                   check=True, capture_output=True)
    try:
        yield f"postgresql+psycopg://hullab@127.0.0.1:{port}/postgres"
    finally:
        subprocess.run([*run_as, PG_CTL, "-D", str(data_dir / "db"), "-m", "fast", "-w", "stop"],
                       capture_output=True)
        shutil.rmtree(data_dir, ignore_errors=True)


@contextmanager
def running_redis(directory: Path):
    """A throw-away Redis (its URL) keeping its files in ``directory``."""
    _need(REDIS, "redis-server")
    port = _free_port()
    process = subprocess.Popen([REDIS, "--port", str(port), "--bind", "127.0.0.1", "--save", "",
                                "--appendonly", "no", "--dir", str(directory)],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        _wait_for_port(port)
        yield f"redis://127.0.0.1:{port}/0"
    finally:
        process.terminate()
        process.wait(10)


@pytest.fixture
def postgres_url():
    with running_postgres() as url:
        yield url


@pytest.fixture
def redis_url(tmp_path):
    with running_redis(tmp_path) as url:
        yield url


def test_job_end_to_end_on_postgres_and_redis(postgres_url, redis_url, tmp_path):
    settings = Settings(data_dir=tmp_path / "data", database_url=postgres_url, broker_url=redis_url,
                        seed_demo_hulls=False)
    client = TestClient(create_app(settings))  # real Redis sender, schema via alembic
    with worker_subprocess(settings, tmp_path / "worker.log"):
        assert client.get("/api/v1/health").json()["status"] == "ok"
        r = client.post("/api/v1/jobs", json={"kind": "sleep_test", "params": {"steps": 5, "delay_s": 0.1}})
        assert r.status_code == 202, r.text
        job = wait_for_job(client, r.json()["job_id"], timeout_s=60)
        assert job["status"] == "succeeded", job
        assert job["result"]["square"] == [0.0, 1.0, 4.0, 9.0, 16.0]
        again = client.post("/api/v1/jobs", json={"kind": "sleep_test",
                                                  "params": {"steps": 5, "delay_s": 0.1}}).json()
        assert again["reused"] is True
    client.app.state.database.dispose()
