"""A server database (PostgreSQL) keeps its connections across requests.

Reference: SQLAlchemy's QueuePool closes a connection returned beyond ``pool_size`` ("overflow").
With the default pool of 5, a process serving more requests at once than that opened a new
PostgreSQL connection (a backend fork and a login) for nearly every request under load: in
``benchmarks/load.py --stack redis`` new backends started every few milliseconds and reads p95
was 0.30 s, against 0.21 s with the pool sized to the API's concurrency.
"""

from __future__ import annotations

import threading

from sqlalchemy import text

from hullab.config import Settings
from hullab.db.session import Database

from tests.api.test_postgres_redis import running_postgres


def test_concurrent_sessions_reuse_their_postgresql_connections():
    """12 sessions at once (more than the API's 8 threads: a request's session outlives its thread
    while the answer is written), in 4 rounds: at most 12 distinct backends serve all 48, where the
    old pool of 5 (+10 overflow) starts 12 + 3 x 7 = 33. Tolerance: none (a count)."""
    at_once, rounds = max(12, Settings().api_threads + 4), 4
    with running_postgres() as url:
        database = Database(url)
        pids: list[int] = []
        barrier = threading.Barrier(at_once)

        def hold_a_session() -> None:
            with database.session(read_only=True) as session:
                pids.append(session.execute(text("select pg_backend_pid()")).scalar_one())
                barrier.wait(timeout=30)  # all sessions open at once

        try:
            for _ in range(rounds):
                threads = [threading.Thread(target=hold_a_session) for _ in range(at_once)]
                for t in threads:
                    t.start()
                for t in threads:
                    t.join()
        finally:
            database.dispose()
    assert len(pids) == at_once * rounds
    assert len(set(pids)) <= at_once, f"{len(set(pids))} backends started for {at_once} sessions at once"
