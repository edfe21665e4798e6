"""Structured logs (issue 12, "Operations"): with HULLAB_LOG_FORMAT=json every line is one JSON
object, and a line logged while a job runs carries its id.

Reference: the format of hullab/jobs/log_context.py.
"""

from __future__ import annotations

import io
import json
import logging

from hullab.db.session import Database
from hullab.jobs import log_context, service
from tests import jobkinds_for_tests  # noqa: F401  (registers "sleep_test")


def test_a_failing_job_logs_one_json_line_with_its_id(tmp_path):
    database = Database(f"sqlite:///{tmp_path / 'jobs.sqlite'}")
    database.init_schema()
    with database.session() as session:
        job_id = service.submit(session, "sleep_test", {"steps": 1, "fail": True}, lambda _id: None).job.id
    stream = io.StringIO()
    logger = logging.getLogger("hullab.jobs.service")
    handler = logging.StreamHandler(stream)
    logger.addHandler(handler)
    try:
        log_context.configure("json", logger=logger)
        assert service.execute(job_id, database.sessionmaker) == "failed"
    finally:
        logger.removeHandler(handler)
        database.dispose()
    lines = [json.loads(line) for line in stream.getvalue().splitlines() if line.strip()]
    failed = [line for line in lines if "failed" in line["message"]]
    assert failed and failed[0]["job_id"] == job_id and failed[0]["level"] == "ERROR"
    assert "fail: asked to fail" in failed[0]["exception"]
    assert {"time", "logger"} <= set(failed[0])
