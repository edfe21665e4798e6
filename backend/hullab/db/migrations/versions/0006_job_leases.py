"""Job and part leases (issue 12): claim, heartbeat_at, attempts on jobs and job_parts, so a
job left running by a dead worker is requeued (or failed with a reason) and a stale run cannot
store its result over a newer one.

Created 2026-12-23. Existing rows get claim and heartbeat_at NULL and attempts 0: a job found
running without a heartbeat counts as orphaned.
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision, down_revision = "0006_job_leases", "0005_hull_summary"  # alembic reads these two names

TABLES = ("jobs", "job_parts")


def upgrade() -> None:
    for table in TABLES:
        op.add_column(table, sa.Column("claim", sa.String(36), nullable=True))
        op.add_column(table, sa.Column("heartbeat_at", sa.DateTime(timezone=True), nullable=True))
        op.add_column(table, sa.Column("attempts", sa.Integer(), nullable=False, server_default="0"))
    op.create_index("ix_jobs_status", "jobs", ["status"])  # recovery runs with every heartbeat


def downgrade() -> None:
    op.drop_index("ix_jobs_status", "jobs")
    for table in TABLES:
        with op.batch_alter_table(table) as batch:
            for column in ("attempts", "heartbeat_at", "claim"):
                batch.drop_column(column)
