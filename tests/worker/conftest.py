"""Fixtures of the job-engine tests: a fresh SQLite job database per test."""

from __future__ import annotations

import pytest

from hullab.db.session import Database


@pytest.fixture
def db(tmp_path):
    database = Database(f"sqlite:///{tmp_path / 'jobs.sqlite'}")
    database.init_schema()
    yield database
    database.dispose()
