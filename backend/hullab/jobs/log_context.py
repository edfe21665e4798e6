"""Structured logs: one JSON object per line, carrying the id of the job (and part) being run.

``HULLAB_LOG_FORMAT=json`` (the compose default) selects it for ``hullab serve|api|worker``;
the default is plain text for a terminal. The job service sets :data:`job_id` while it runs a
job, so every line logged on the way (by hullab, Celery or a library) names the job.
"""

from __future__ import annotations

import json
import logging
from contextlib import contextmanager
from contextvars import ContextVar
from datetime import datetime, timezone

job_id: ContextVar[str | None] = ContextVar("hullab_job_id", default=None)

TEXT_FORMAT = "%(levelname)s %(name)s%(job)s: %(message)s"


@contextmanager
def running(job: str, index: int | None = None):
    """Log lines inside the block carry ``job_id`` (``<job>:<index>`` for a part)."""
    token = job_id.set(job if index is None else f"{job}:{index}")
    try:
        yield
    finally:
        job_id.reset(token)


class JobIdFilter(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        current = job_id.get()
        record.job_id = current
        record.job = f" [job {current}]" if current else ""
        return True


class JSONFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        out = {"time": datetime.fromtimestamp(record.created, timezone.utc).isoformat(timespec="milliseconds"),
               "level": record.levelname, "logger": record.name, "message": record.getMessage()}
        if getattr(record, "job_id", None):
            out["job_id"] = record.job_id
        if record.exc_info:
            out["exception"] = self.formatException(record.exc_info)
        return json.dumps(out, ensure_ascii=False)


def configure(log_format: str = "text", level: int = logging.INFO, logger: logging.Logger | None = None) -> None:
    """Put the job-id filter and the chosen formatter on every handler of ``logger`` (root)."""
    target = logger or logging.getLogger()
    if not target.handlers:
        target.addHandler(logging.StreamHandler())
    target.setLevel(level)
    formatter = JSONFormatter() if log_format == "json" else logging.Formatter(TEXT_FORMAT)
    for handler in target.handlers:
        handler.setFormatter(formatter)
        if not any(isinstance(f, JobIdFilter) for f in handler.filters):
            handler.addFilter(JobIdFilter())
