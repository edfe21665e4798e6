"""Leases: how a run of a job (or of one part) proves it is still alive, and fences a stale one.

A run claims its row with a fresh token (``claim``) and renews ``heartbeat_at`` every
:data:`BEAT_S` seconds from a thread of the process doing the work, so the beats stop when
that process dies (SIGKILL, out of memory, a pool child lost). A row still ``running`` whose
beat is older than :func:`stale_after_s` belongs to a dead run: :mod:`.recovery` requeues it
(or fails it with a reason after :data:`MAX_ATTEMPTS` runs). Results, failures and the part
count are written only ``WHERE claim = token``, so a run that was given up on (its row
requeued, or the job cancelled) can never store anything; it notices at its next beat and
stops at its next progress report.
"""

from __future__ import annotations

import logging
import threading
import uuid
from datetime import datetime, timedelta

from sqlalchemy import update
from sqlalchemy.orm import sessionmaker

from hullab.config import seconds_from_env
from hullab.db.base import utcnow
from hullab.db.models import Job, JobPart

log = logging.getLogger(__name__)

#: Seconds between beats of a running job or part.
BEAT_S = 2.0
#: A run of a job is given up on after this many starts (each ended by a dead worker).
MAX_ATTEMPTS = 3
#: Environment variable for the seconds without a beat after which a run counts as dead.
STALE_ENV = "HULLAB_JOB_LEASE_S"
DEFAULT_STALE_S = 20.0


def stale_after_s() -> float:
    """Seconds without a beat before a run counts as dead (``HULLAB_JOB_LEASE_S``, default 20;
    never under 2.5 beats, so one late beat is not a death)."""
    return max(seconds_from_env(STALE_ENV, DEFAULT_STALE_S), 2.5 * BEAT_S)


def stale_before() -> datetime:
    """Beats older than this are a dead run's."""
    return utcnow() - timedelta(seconds=stale_after_s())


def new_token() -> str:
    return str(uuid.uuid4())


class Superseded(Exception):
    """Raised into a run whose lease was taken away (requeued after a missed beat, or cancelled)."""


class Lease:
    """Renews the claim of ``row`` (a job id, or a (job id, index) part) while the block runs.

    ``lost`` is set once a renewal finds the claim gone; :meth:`check` raises :class:`Superseded`
    then, and the job context calls it at every progress report.
    """

    def __init__(self, sessions: sessionmaker, token: str, job_id: str, index: int | None = None):
        self._sessions, self.token, self._job_id, self._index = sessions, token, job_id, index
        self.lost = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._beat, name=f"hullab-lease-{job_id}", daemon=True)

    def _renew(self) -> bool:
        if self._index is None:
            statement = update(Job).where(Job.id == self._job_id, Job.claim == self.token)
        else:
            statement = update(JobPart).where(JobPart.job_id == self._job_id, JobPart.index == self._index,
                                              JobPart.claim == self.token)
        with self._sessions() as session:
            renewed = session.execute(statement.values(heartbeat_at=utcnow())
                                      .execution_options(synchronize_session=False)).rowcount
            session.commit()
        return renewed == 1

    def _beat(self) -> None:
        while not self._stop.wait(BEAT_S):
            try:
                if not self._renew():
                    self.lost.set()
                    return
            except Exception:  # a missed beat is retried; only a lost claim stops the run
                log.warning("lease renewal of job %s failed", self._job_id, exc_info=True)

    def check(self) -> None:
        if self.lost.is_set():
            raise Superseded(f"job {self._job_id}: this run's lease was taken over")

    def __enter__(self) -> "Lease":
        self._thread.start()
        return self

    def __exit__(self, *_exc) -> None:
        self._stop.set()
        self._thread.join(timeout=BEAT_S + 5)
