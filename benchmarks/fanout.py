"""Wall time of one fanned-out job on N embedded worker processes (``hullab serve`` set-up).

:func:`time_fanout_job` makes a temporary data dir (SQLite database brought to head the way the
app does on startup, SQLite broker), starts ``workers`` real Celery worker processes with the
command ``hullab serve`` / ``hullab worker`` use (concurrency 1 each, i.e. the solo pool), submits
the job through :func:`hullab.jobs.service.submit`, polls the job row until it finishes and
returns the seconds from submit to finish (worker start-up excluded). Other scripts import it::

    from fanout import time_fanout_job          # run from benchmarks/, like the other scripts
    time_fanout_job("roll_susceptibility", params, workers=2, hull=my_hull)

Run: .venv/bin/python benchmarks/fanout.py [--workers 1 2] [--parts 16] [--delay-s 0.2]
demonstrates it with the tests-only kind ``test_sum_squares`` (tests/fanout_kind_for_tests.py;
never registered in the product app): every part sleeps ``delay-s``, so the ideal time is
``parts * delay_s / workers``. Prints a table; nothing is asserted.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hullab.cli import stop_worker_process, worker_command
from hullab.config import Settings

if TYPE_CHECKING:
    from hullab.physics.hull.types import Hull

REPO_ROOT = Path(__file__).resolve().parents[1]
PRODUCT_WORKER_APP = "hullab_worker.celery_app"
#: Kinds that only exist in a worker started from this module (tests only).
TEST_KIND_APPS = {"test_sum_squares": "tests.fanout_worker_app_for_tests"}
POLL_INTERVAL_S = 0.05


def _register_test_kinds() -> None:
    """Make ``test_sum_squares`` known to this process too (``submit`` validates against it)."""
    if str(REPO_ROOT) not in sys.path:
        sys.path.insert(0, str(REPO_ROOT))
    import tests.fanout_kind_for_tests  # noqa: F401


def _tail(path: Path, chars: int = 3000) -> str:
    try:
        return path.read_text(errors="replace")[-chars:]
    except OSError:
        return "(no log)"


@contextmanager
def worker_processes(settings: Settings, workers: int, *, concurrency: int = 1,
                     app_module: str = PRODUCT_WORKER_APP, log_dir: Path | None = None,
                     ready_timeout_s: float = 60.0) -> Iterator[list[subprocess.Popen]]:
    """``workers`` Celery worker processes for ``settings`` (the command of ``hullab worker``,
    with ``-A app_module``), each logging to ``log_dir/worker-<i>.log``.

    Each is started once the previous one's heartbeat row is in the database, i.e. it consumes
    (starting them together would race to create the SQLite broker's tables). Stopped with
    SIGTERM (Celery's warm shutdown) afterwards.
    """
    from hullab.db.models import WorkerHeartbeat
    from hullab.db.session import Database

    command = worker_command(concurrency)
    command[command.index("-A") + 1] = app_module
    env = {**os.environ, **settings.as_env(),
           "PYTHONPATH": os.pathsep.join(p for p in [str(REPO_ROOT), os.environ.get("PYTHONPATH", "")] if p)}
    log_dir = Path(log_dir or settings.data_dir)
    log_dir.mkdir(parents=True, exist_ok=True)
    database = Database(settings.database_url)
    processes: list[subprocess.Popen] = []
    try:
        for i in range(workers):
            log_path = log_dir / f"worker-{i}.log"
            with open(log_path, "wb") as log:
                processes.append(subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT,
                                                  cwd=REPO_ROOT, start_new_session=True))
            deadline = time.monotonic() + ready_timeout_s
            while True:
                with database.session() as session:
                    if session.query(WorkerHeartbeat).count() > i:
                        break
                if processes[-1].poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError(f"worker {i} did not start:\n{_tail(log_path)}")
                time.sleep(0.1)
        yield processes
    finally:
        for process in processes:
            if process.poll() is None:
                process.terminate()
        for process in processes:
            stop_worker_process(process)
        database.dispose()


def time_fanout_job(kind_name: str, params: dict[str, Any], workers: int, hull: Hull | None = None, *,
                    app_module: str | None = None, timeout_s: float = 3600.0) -> dict[str, Any]:
    """Seconds from submit to finish of one ``kind_name`` job on ``workers`` fresh worker processes.

    ``hull``, if given, is stored first and its id put into ``params["hull_id"]``. Returns
    ``{"seconds", "parts", "result", "job_id"}``; ``parts`` is ``jobs.parts_total`` (1 if the job ran
    whole). Raises ``RuntimeError`` if the job fails or takes longer than ``timeout_s``.
    """
    from hullab.api.main import prepare_database
    from hullab.db.hulls import add_hull
    from hullab.db.models import Job
    from hullab.jobs import service
    from hullab.jobs.queue import create_sender, enqueue_job

    if app_module is None:
        app_module = TEST_KIND_APPS.get(kind_name, PRODUCT_WORKER_APP)
    if app_module != PRODUCT_WORKER_APP:
        _register_test_kinds()
    with tempfile.TemporaryDirectory(prefix="hullab-fanout-") as data_dir:
        settings = Settings(data_dir=Path(data_dir), seed_demo_hulls=False, database_url="", broker_url="")
        database = prepare_database(settings)  # data dir, schema at head: what the app does first
        sender = create_sender(settings)
        try:
            params = dict(params)
            if hull is not None:
                with database.session() as session:
                    params["hull_id"] = add_hull(session, hull, "benchmark").id
                    session.commit()
            with worker_processes(settings, workers, app_module=app_module, log_dir=Path(data_dir) / "logs"):
                started = time.perf_counter()
                with database.session() as session:
                    job_id = service.submit(session, kind_name, params, lambda i: enqueue_job(sender, i)).job.id
                deadline = time.monotonic() + timeout_s
                while True:
                    with database.session() as session:
                        job = session.get(Job, job_id)
                        if job.status in ("succeeded", "failed"):
                            break
                    if time.monotonic() > deadline:
                        raise RuntimeError(f"job {job_id} still {job.status} ({job.message}) after {timeout_s} s")
                    time.sleep(POLL_INTERVAL_S)
                seconds = time.perf_counter() - started
        finally:
            sender.close()
            database.dispose()
    if job.status != "succeeded":
        raise RuntimeError(f"{kind_name} job failed: {job.error}")
    return {"seconds": seconds, "parts": job.parts_total or 1, "result": job.result, "job_id": job_id}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--parts", type=int, default=16)
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--delay-s", type=float, default=0.2, help="sleep of every part")
    args = ap.parse_args()
    params = {"n": args.n, "parts": args.parts, "delay_s": args.delay_s}
    print(f"test_sum_squares: {args.parts} parts sleeping {args.delay_s} s each "
          f"(ideal {args.parts * args.delay_s:.1f} s / workers)")
    print(f"{'workers':>7s} {'parts':>5s} {'seconds':>8s} {'ideal s':>8s} {'pids':>5s}")
    for workers in args.workers:
        timing = time_fanout_job("test_sum_squares", params, workers)
        ideal = args.parts * args.delay_s / workers
        print(f"{workers:7d} {timing['parts']:5d} {timing['seconds']:8.2f} {ideal:8.2f} "
              f"{len(timing['result']['pids']):5d}")


if __name__ == "__main__":
    main()


_SPIN = "import time\nt = time.perf_counter()\ns = 0\nfor i in range(12_000_000): s += i * i % 7\nprint(time.perf_counter() - t)"


def parallel_ceiling() -> float:
    """The machine's own two-process speed-up: the same CPU-bound Python loop alone, then twice at
    once (throughput ratio). A fanned-out job cannot beat it; on a 2-vCPU VM it is often ~1.7."""
    alone = float(subprocess.run([sys.executable, "-c", _SPIN], capture_output=True, text=True, check=True).stdout)
    pair = [subprocess.Popen([sys.executable, "-c", _SPIN], stdout=subprocess.PIPE, text=True) for _ in range(2)]
    slowest = max(float(p.communicate()[0]) for p in pair)
    return 2 * alone / slowest
