"""Shared fixtures: settings in a tmp dir, an app with an in-thread Celery worker, hulls.

The in-thread worker (``celery.contrib.testing.worker.start_worker``, solo pool, memory
broker) runs the real task code path: serialised message, ``hullab.run_job``, job service,
progress rows. ``task_always_eager`` is never used.
"""

from __future__ import annotations

import os
import time
from collections.abc import Iterator

import numpy as np
import pytest
from celery.contrib.testing.worker import start_worker
from fastapi.testclient import TestClient

from hullab.api.main import create_app
from hullab.config import Settings
from hullab.db.hulls import add_hull, hull_count
from hullab.db.session import Database
from hullab.jobs.queue import enqueue_job
from hullab.physics.hull.types import Hull, Section
from hullab_worker.celery_app import create_worker_app

from tests import jobkinds_for_tests  # noqa: F401  (registers the "sleep_test" kind)

TEST_UPLOAD_LIMIT = 64 * 1024

# Starlette's TestClient sends "Host: testserver"; the product answers only to the names it is
# configured with (DNS-rebinding guard), so the in-process tests add that one.
os.environ.setdefault("HULLAB_ALLOWED_HOSTS", "localhost,127.0.0.1,::1,testserver")


def box_hull(name: str = "box", length: float = 10.0, half_breadth: float = 1.0,
             depth: float = 1.0, n: int = 11) -> Hull:
    """A box barge as stations (keel corner, bilge corner, deck edge)."""
    sections = [Section(x, np.array([0.0, half_breadth, half_breadth]), np.array([0.0, 0.0, depth]))
                for x in np.linspace(0.0, length, n)]
    return Hull(name, tuple(sections), {"draft_m": 0.5, "KG_m": 0.5})


@pytest.fixture
def settings(tmp_path) -> Settings:
    return Settings(data_dir=tmp_path / "data", broker_url="memory://", seed_demo_hulls=False,
                    max_upload_bytes=TEST_UPLOAD_LIMIT)


@pytest.fixture(scope="session")
def celery_worker_app():
    """One worker app and in-thread worker for the whole session (starting one takes ~1 s)."""
    return create_worker_app(Settings(broker_url="memory://", data_dir="/nonexistent"))


@pytest.fixture(scope="session")
def _session_worker(celery_worker_app) -> Iterator[None]:
    with start_worker(celery_worker_app, pool="solo", perform_ping_check=False,
                      shutdown_timeout=10):
        yield


@pytest.fixture
def app(settings, celery_worker_app):
    return create_app(settings, enqueue=lambda job_id: enqueue_job(celery_worker_app, job_id))


@pytest.fixture
def database(app) -> Database:
    return app.state.database


@pytest.fixture
def worker(settings, celery_worker_app, _session_worker) -> Iterator[None]:
    """The in-thread worker, pointed at this test's database (the task reads it per call)."""
    celery_worker_app.conf["hullab_database_url"] = settings.database_url
    yield


@pytest.fixture
def client(app, worker) -> Iterator[TestClient]:
    """API client whose jobs are executed by the in-thread worker."""
    with TestClient(app) as test_client:
        yield test_client


@pytest.fixture
def client_without_worker(app) -> Iterator[TestClient]:
    with TestClient(app) as test_client:
        yield test_client


def store_hull(database: Database, hull: Hull, source: str) -> int:
    """Add ``hull`` to the test database (committed); returns its id."""
    with database.session() as session:
        record = add_hull(session, hull, source=source)
        session.commit()
        return record.id


@pytest.fixture
def stored_hull_id(database) -> int:
    return store_hull(database, box_hull(), "test:box")


@pytest.fixture
def count_hulls(database):
    def count() -> int:
        with database.session() as session:
            return hull_count(session)
    return count


def wait_for_job(client: TestClient, job_id: str, timeout_s: float = 20.0) -> dict:
    """Poll ``GET /jobs/{id}`` until the job finishes; returns the last job document."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job = client.get(f"/api/v1/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed"):
            return job
        time.sleep(0.02)
    raise AssertionError(f"job {job_id} did not finish in {timeout_s} s: {job}")


REPO_ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]


@__import__("contextlib").contextmanager
def worker_subprocess(settings: Settings, log_path, ready_timeout_s: float = 60.0):
    """A real ``python -m celery ... worker`` process (with the test job kind) for ``settings``.

    Waits until the worker's heartbeat row appears, i.e. it is consuming; stops it with
    SIGTERM (warm shutdown) afterwards and fails the test if it had to be killed.
    """
    import os
    import subprocess
    import sys

    from hullab.db.models import WorkerHeartbeat

    env = {**os.environ, **settings.as_env(),
           "PYTHONPATH": os.pathsep.join([str(REPO_ROOT), os.environ.get("PYTHONPATH", "")])}
    command = [sys.executable, "-m", "celery", "-A", "tests.worker_app_for_tests", "worker",
               "--pool=solo", "--without-gossip", "--without-mingle", "--loglevel=info"]
    log = open(log_path, "wb")
    process = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT,
                               cwd=REPO_ROOT, start_new_session=True)
    database = Database(settings.database_url)
    try:
        deadline = time.monotonic() + ready_timeout_s
        while True:
            with database.session() as session:
                if session.query(WorkerHeartbeat).count():
                    break
            if process.poll() is not None or time.monotonic() > deadline:
                raise AssertionError(f"worker did not start:\n{open(log_path).read()[-3000:]}")
            time.sleep(0.1)
        yield process
    finally:
        process.terminate()
        try:
            process.wait(20)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
            raise AssertionError("worker ignored SIGTERM for 20 s")
        finally:
            log.close()
            database.dispose()
