"""Fan-out of a job into part tasks (``JobKind.split`` / ``run_part`` / ``combine``).

Reference: the tests-only kind ``test_sum_squares`` (tests/fanout_kind_for_tests.py) sums the
squares of ``range(n)`` in parts; the exact answer is ``(n - 1) n (2n - 1) / 6`` (integers, so
compared exactly). The first tests drive :mod:`hullab.jobs.service` with an in-process queue
that records ``enqueue_part`` calls, so the order and duplication of part tasks are chosen by
the test; the last ones run real Celery worker processes on the embedded SQLite broker.
"""

from __future__ import annotations

import dataclasses
import os
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from benchmarks.fanout import TEST_KIND_APPS, time_fanout_job, worker_processes
from hullab.db.hulls import add_hull
from hullab.db.models import Job, JobPart
from hullab.db.session import Database
from hullab.jobs import service
from hullab.jobs.lease import stale_after_s
from hullab.jobs.queue import create_sender, enqueue_job
from hullab.jobs.registry import KINDS, JobKind, register

from tests import fanout_kind_for_tests as kind_module
from tests.conftest import box_hull
from tests.fanout_kind_for_tests import COMBINE_CALLS, expected_sum
from tests.worker.test_real_worker import embedded, poll_job  # noqa: F401  (fixture)

from tests.api.test_postgres_redis import postgres_url, redis_url  # noqa: F401  (fixtures)

KIND = "test_sum_squares"


@pytest.fixture(autouse=True)
def _fresh_counters():
    COMBINE_CALLS.clear()
    yield


@pytest.fixture
def counted(monkeypatch) -> dict[str, list]:
    """Replace the kind by one that records its split and run_part calls (same computation)."""
    kind: JobKind = KINDS[KIND]
    calls: dict[str, list] = {"split": [], "run_part": []}

    def split(params, ctx):
        calls["split"].append(params.parts)
        return kind.split(params, ctx)

    def run_part(params, part, ctx):
        calls["run_part"].append(part["index"])
        return kind.run_part(params, part, ctx)

    monkeypatch.setitem(KINDS, KIND, dataclasses.replace(kind, split=split, run_part=run_part))
    return calls


def submit(database: Database, **params) -> str:
    with database.session() as session:
        return service.submit(session, KIND, params, lambda _id: None).job.id


def job_row(database: Database, job_id: str) -> Job:
    with database.session() as session:
        return session.get(Job, job_id)


def part_rows(database: Database, job_id: str) -> list[JobPart]:
    with database.session() as session:
        return list(session.query(JobPart).filter_by(job_id=job_id).order_by(JobPart.index))


def fan_out(database: Database, job_id: str) -> list[int]:
    """``execute`` the job with a recording queue; returns the part indices it enqueued."""
    sent: list[tuple[str, int]] = []
    assert service.execute(job_id, database.sessionmaker, enqueue_part=lambda j, i: sent.append((j, i))) == "running"
    assert {j for j, _ in sent} == {job_id}
    return [i for _, i in sent]


def test_parts_run_in_any_order_and_combine_in_split_order(db):
    """A 4-part job: execute stores 4 queued parts and enqueues each once; parts run out of order;
    progress is parts done / parts total with an "k of 4 parts done" message; the last part
    combines once, in split order. Fails if the result is wrong (a part lost or counted twice),
    if the part sums come in completion order, or if the job finishes before its last part."""
    n = 1000
    job_id = submit(db, n=n, parts=4)
    assert fan_out(db, job_id) == [0, 1, 2, 3]
    job = job_row(db, job_id)
    assert (job.status, job.parts_total, job.parts_done, job.progress, job.message) == \
        ("running", 4, 0, 0.0, "0 of 4 parts done")
    assert [p.status for p in part_rows(db, job_id)] == ["queued"] * 4
    assert [p.payload["start"] for p in part_rows(db, job_id)] == [0, 250, 500, 750]

    for done, index in enumerate([3, 1, 0], start=1):
        assert service.execute_part(job_id, index, db.sessionmaker) == "succeeded"
        job = job_row(db, job_id)
        assert (job.status, job.parts_done, job.progress, job.message) == \
            ("running", done, done / 4, f"{done} of 4 parts done")
    assert COMBINE_CALLS == []
    assert service.execute_part(job_id, 2, db.sessionmaker) == "succeeded"

    job = job_row(db, job_id)
    assert job.status == "succeeded", job.error
    assert (job.parts_done, job.progress, job.message) == (4, 1.0, "done")
    assert job.result["sum_squares"] == expected_sum(n)
    chunks = [range(0, 250), range(250, 500), range(500, 750), range(750, 1000)]
    assert job.result["part_sums"] == [sum(x * x for x in c) for c in chunks]
    assert COMBINE_CALLS == [4]
    assert [p.status for p in part_rows(db, job_id)] == ["succeeded"] * 4


def test_redelivered_part_is_neither_recomputed_nor_recounted(db, counted):
    """A part task delivered again (before and after the job finished) does not call run_part
    again, does not increment parts_done and does not combine again. Fails if the conditional
    UPDATE of the part row is missing (parts_done would reach 4 after 3 distinct parts and the job
    would combine with a missing result) or if a redelivery after the end re-runs combine."""
    job_id = submit(db, n=40, parts=4)
    fan_out(db, job_id)
    service.execute_part(job_id, 0, db.sessionmaker)
    first = part_rows(db, job_id)[0]
    for _ in range(3):
        assert service.execute_part(job_id, 0, db.sessionmaker) == "succeeded"
    assert counted["run_part"] == [0]
    assert job_row(db, job_id).parts_done == 1
    assert part_rows(db, job_id)[0].finished_at == first.finished_at

    for index in (1, 2, 3):
        service.execute_part(job_id, index, db.sessionmaker)
    finished = job_row(db, job_id)
    assert finished.status == "succeeded" and finished.result["sum_squares"] == expected_sum(40)
    for index in range(4):
        assert service.execute_part(job_id, index, db.sessionmaker) == "succeeded"
    again = job_row(db, job_id)
    assert (again.parts_done, again.finished_at, again.result) == (4, finished.finished_at, finished.result)
    assert counted["run_part"] == [0, 1, 2, 3] and COMBINE_CALLS == [4]


def test_failing_part_fails_the_job_naming_the_part_and_later_parts_are_skipped(db, counted):
    """Part 2 of 4 (index 1) raises: the job fails with "part 2 of 4: <error>", and the parts that
    run afterwards are marked skipped without calling run_part. Fails if the error does not name
    the part, if the job keeps running, or if later parts are still computed."""
    job_id = submit(db, n=100, parts=4, fail_part=1)
    fan_out(db, job_id)
    assert service.execute_part(job_id, 0, db.sessionmaker) == "succeeded"
    assert service.execute_part(job_id, 1, db.sessionmaker) == "failed"
    job = job_row(db, job_id)
    assert (job.status, job.message, job.error) == ("failed", "failed", "part 2 of 4: asked to fail at 25")
    assert job.finished_at is not None

    assert service.execute_part(job_id, 2, db.sessionmaker) == "skipped"
    assert service.execute_part(job_id, 3, db.sessionmaker) == "skipped"
    assert counted["run_part"] == [0, 1]
    parts = part_rows(db, job_id)
    assert [p.status for p in parts] == ["succeeded", "failed", "skipped", "skipped"]
    assert parts[1].error == "asked to fail at 25"
    assert job_row(db, job_id).error == job.error and COMBINE_CALLS == []
    assert service.execute(job_id, db.sessionmaker, enqueue_part=lambda *a: pytest.fail("re-enqueued")) == "failed"


def test_redelivered_parent_reenqueues_only_unfinished_parts(db, counted):
    """The job's own task delivered again after the fan-out (its worker died before acking):
    no second split, no new part rows, progress kept, and only the parts not yet succeeded are
    enqueued again; the job then completes normally. Fails if execute re-splits (parts_done
    would be reset, or duplicate rows would violate the primary key) or re-sends finished parts."""
    job_id = submit(db, n=60, parts=4)
    fan_out(db, job_id)
    service.execute_part(job_id, 0, db.sessionmaker)
    service.execute_part(job_id, 2, db.sessionmaker)

    assert fan_out(db, job_id) == [1, 3]
    assert counted["split"] == [4]
    job = job_row(db, job_id)
    assert (job.status, job.parts_total, job.parts_done, job.progress) == ("running", 4, 2, 0.5)
    assert len(part_rows(db, job_id)) == 4

    for index in (1, 3, 1):  # the old message for part 1 may still be in the queue too
        service.execute_part(job_id, index, db.sessionmaker)
    job = job_row(db, job_id)
    assert job.status == "succeeded" and job.result["sum_squares"] == expected_sum(60)
    assert COMBINE_CALLS == [4]


def test_redelivered_last_part_finishes_a_combine_its_worker_died_in(db):
    """The task of the part that completed the set claims the combine in the same transaction;
    if its worker dies during combine, that task comes back (late ack) and, once the part's
    lease is stale (its run stopped beating), must combine, while a redelivery of any other part
    must not. Simulated by making combine raise SystemExit once (like a dying worker: nothing
    stored). Fails if the claim blocks its own redelivery (job stuck "combining") or lets other
    parts combine too."""
    job_id = submit(db, n=30, parts=3)
    fan_out(db, job_id)
    service.execute_part(job_id, 0, db.sessionmaker)
    service.execute_part(job_id, 1, db.sessionmaker)
    kind = KINDS[KIND]

    def dying_combine(params, results, ctx):
        raise SystemExit("worker killed")

    KINDS[KIND] = dataclasses.replace(kind, combine=dying_combine)
    try:
        with pytest.raises(SystemExit):
            service.execute_part(job_id, 2, db.sessionmaker)
    finally:
        KINDS[KIND] = kind
    job = job_row(db, job_id)
    assert (job.status, job.parts_done, job.message) == \
        ("running", 3, "combining 3 part results (part 3 finished last)")

    assert service.execute_part(job_id, 0, db.sessionmaker) == "succeeded"  # not the claimant
    assert job_row(db, job_id).status == "running" and COMBINE_CALLS == []
    # A broker redelivers a dead worker's task only after it has gone (a lost connection, a
    # visibility timeout): its lease has then stopped beating, as set here.
    _age_part(db, job_id, 2, stale_after_s() + 1)
    assert service.execute_part(job_id, 2, db.sessionmaker) == "succeeded"  # the claimant again
    job = job_row(db, job_id)
    assert job.status == "succeeded" and job.result["sum_squares"] == expected_sum(30)
    assert COMBINE_CALLS == [3]


def _age_part(db, job_id, index, seconds):
    from datetime import timedelta

    from sqlalchemy import update

    with db.sessionmaker() as session:
        part = session.get(JobPart, (job_id, index))
        session.execute(update(JobPart).where(JobPart.job_id == job_id, JobPart.index == index)
                        .values(heartbeat_at=part.heartbeat_at - timedelta(seconds=seconds)))
        session.commit()


def test_duplicate_of_the_claiming_part_waits_for_the_live_combine(db, monkeypatch):
    """The session-2 race: a duplicate delivery of the last part arriving while its first delivery
    is still combining must not combine again. It waits (polling) until the first one has
    finished the job, then returns. Simulated by calling the duplicate from inside combine.
    Fails if a redelivery takes the claim while the first run's lease is fresh (combine would
    run twice)."""
    job_id = submit(db, n=40, parts=2)
    fan_out(db, job_id)
    service.execute_part(job_id, 0, db.sessionmaker)
    kind = KINDS[KIND]
    seen, duplicates = [], []
    pool = ThreadPoolExecutor(1)

    def combine_with_duplicate(params, results, ctx):
        duplicates.append(pool.submit(service.execute_part, job_id, 1, db.sessionmaker))
        time.sleep(0.5)
        seen.append(duplicates[0].done())  # still waiting: the first combine has not finished
        return kind.combine(params, results, ctx)

    monkeypatch.setattr(service, "COMBINE_POLL_S", 0.05)
    KINDS[KIND] = dataclasses.replace(kind, combine=combine_with_duplicate)
    try:
        assert service.execute_part(job_id, 1, db.sessionmaker) == "succeeded"
    finally:
        KINDS[KIND] = kind
    assert duplicates[0].result(timeout=30) == "succeeded"
    pool.shutdown()
    assert seen == [False]
    assert COMBINE_CALLS == [2] and job_row(db, job_id).status == "succeeded"


@pytest.mark.parametrize("parts", [0, 1])
def test_zero_or_one_part_runs_whole(db, parts):
    """split returning 0 or 1 parts: no part rows, no part task, the kind's run computes the job
    in the job's own task. Fails if a single part is fanned out anyway (parts_total set)."""
    job_id = submit(db, n=50, parts=parts)
    sent = []
    assert service.execute(job_id, db.sessionmaker, enqueue_part=lambda *a: sent.append(a)) == "succeeded"
    job = job_row(db, job_id)
    assert sent == [] and job.parts_total is None and part_rows(db, job_id) == []
    assert job.result["sum_squares"] == expected_sum(50)


def test_without_a_part_queue_the_job_runs_whole(db):
    """execute() without enqueue_part (no worker pool, e.g. a script) computes the job through
    the kind's run, as for kinds without split. Fails if split is required to have a queue."""
    job_id = submit(db, n=70, parts=5)
    assert service.execute(job_id, db.sessionmaker) == "succeeded"
    job = job_row(db, job_id)
    assert job.parts_total is None and job.result["sum_squares"] == expected_sum(70)


def test_split_kind_needs_run_part_and_combine():
    """register() refuses a kind with split but no run_part or combine (it could never finish)."""
    with pytest.raises(ValueError, match="lacks run_part or combine"):
        register(dataclasses.replace(KINDS[KIND], name="broken_split", combine=None))
    assert "broken_split" not in KINDS


def _race_all_parts_twice(database: Database, parts: int) -> None:
    job_id = submit(database, n=10 * parts, parts=parts, tag=f"race-{parts}")
    indices = fan_out(database, job_id)
    with ThreadPoolExecutor(max_workers=8) as pool:
        statuses = list(pool.map(lambda i: service.execute_part(job_id, i, database.sessionmaker),
                                 [i for i in indices for _ in range(2)]))
    # a duplicate that finds the first delivery still running leaves the part to it
    assert set(statuses) <= {"succeeded", "running"} and statuses.count("succeeded") >= parts
    job = job_row(database, job_id)
    assert job.status == "succeeded", job.error
    assert job.parts_done == parts and job.result["sum_squares"] == expected_sum(10 * parts)
    assert COMBINE_CALLS == [parts], "the job must be combined exactly once"


def test_concurrent_duplicate_part_tasks_combine_exactly_once_sqlite(db):
    """Every part of a 24-part job delivered twice, run by 8 threads at once (SQLite, one
    connection each, like worker processes sharing the file): parts_done ends at exactly 24 and
    combine runs once. Fails if counting or the combine claim is a read-then-write race."""
    _race_all_parts_twice(db, 24)


def test_concurrent_duplicate_part_tasks_combine_exactly_once_postgres(request):
    """The same race on PostgreSQL (READ COMMITTED, row locks instead of SQLite's single writer)."""
    database = Database(request.getfixturevalue("postgres_url"))
    try:
        database.init_schema()
        _race_all_parts_twice(database, 24)
    finally:
        database.dispose()


# --- real worker processes on the embedded SQLite broker ------------------------------------

@pytest.mark.worker
def test_fanned_out_job_on_a_prefork_worker_with_concurrency_2(embedded, tmp_path):  # noqa: F811
    """A real ``celery worker --pool=prefork --concurrency=2`` process (what ``hullab serve
    --workers-concurrency 2`` starts): the job's task fans out from one pool child, the 8 part
    tasks (0.3 s each) run in both children, each reads the hull, and the last one combines.
    Fails if part tasks are not registered or not published from a child, if both children
    do not take parts, or if the combined sum is wrong."""
    settings, database = embedded
    with database.session() as session:
        hull_id = add_hull(session, box_hull(), "test:box").id
        session.commit()
    sender = create_sender(settings)
    params = {"n": 2000, "parts": 8, "delay_s": 0.3, "hull_id": hull_id}
    with worker_processes(settings, 1, concurrency=2, app_module=TEST_KIND_APPS[KIND], log_dir=tmp_path) as [worker]:
        with database.session() as session:
            job_id = service.submit(session, KIND, params, lambda i: enqueue_job(sender, i)).job.id
        job, seen = poll_job(database, job_id)
        log = (tmp_path / "worker-0.log").read_text()
    sender.close()
    assert job.status == "succeeded", f"{job.error}\n{log[-3000:]}"
    assert job.parts_total == 8 and job.parts_done == 8
    assert job.result["sum_squares"] == expected_sum(2000)
    assert job.result["hull_length_m"] == 10.0
    pids = job.result["pids"]
    assert len(pids) == 2 and worker.pid not in pids and os.getpid() not in pids, pids
    assert any(0.0 < p < 1.0 for p in seen), f"no intermediate progress in {sorted(set(seen))}"
    assert "hullab.run_part" in log


@pytest.mark.worker
def test_fanned_out_job_on_postgres_and_redis(request, tmp_path):
    """The deployment stack: job rows in PostgreSQL, messages in Redis, a prefork worker with
    concurrency 2. Fails if fan-out depends on the SQLite broker or on SQLite's locking."""
    from hullab.config import Settings

    settings = Settings(data_dir=tmp_path / "data", database_url=request.getfixturevalue("postgres_url"),
                        broker_url=request.getfixturevalue("redis_url"), seed_demo_hulls=False)
    database = Database(settings.database_url)
    database.init_schema()
    sender = create_sender(settings)
    try:
        with worker_processes(settings, 1, concurrency=2, app_module=TEST_KIND_APPS[KIND], log_dir=tmp_path):
            with database.session() as session:
                job_id = service.submit(session, KIND, {"n": 3000, "parts": 6, "delay_s": 0.2},
                                        lambda i: enqueue_job(sender, i)).job.id
            job, _ = poll_job(database, job_id)
        assert job.status == "succeeded", f"{job.error}\n{(tmp_path / 'worker-0.log').read_text()[-3000:]}"
        assert (job.parts_total, job.parts_done) == (6, 6)
        assert job.result["sum_squares"] == expected_sum(3000) and len(job.result["pids"]) == 2
    finally:
        sender.close()
        database.dispose()


@pytest.mark.worker
def test_time_fanout_job_on_two_worker_processes():
    """benchmarks/fanout.py's helper: temp database and broker, two solo worker processes, the
    job submitted through service.submit. Fails if the helper cannot run a fanned-out job, or if
    only one of the two workers took parts."""
    timing = time_fanout_job(KIND, {"n": 500, "parts": 8, "delay_s": 0.3}, workers=2, hull=box_hull())
    assert timing["parts"] == 8 and timing["seconds"] > 0
    assert timing["result"]["sum_squares"] == expected_sum(500)
    assert timing["result"]["hull_length_m"] == 10.0
    assert len(timing["result"]["pids"]) == 2
    assert kind_module.SUM_SQUARES.name == KIND
