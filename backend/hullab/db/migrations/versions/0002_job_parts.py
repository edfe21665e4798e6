"""Job fan-out: a job_parts table and jobs.parts_total / jobs.parts_done.

Created 2026-12-20.
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision, down_revision = "0002_job_parts", "0001_initial"  # alembic reads these two names


def upgrade() -> None:
    # Existing jobs were all run whole: parts_total NULL, parts_done 0 (the server default).
    with op.batch_alter_table("jobs") as batch:
        batch.add_column(sa.Column("parts_total", sa.Integer(), nullable=True))
        batch.add_column(sa.Column("parts_done", sa.Integer(), nullable=False, server_default="0"))
    op.create_table(
        "job_parts",
        sa.Column("job_id", sa.String(36), sa.ForeignKey("jobs.id", ondelete="CASCADE"), nullable=False),
        sa.Column("index", sa.Integer(), nullable=False, autoincrement=False),
        sa.Column("payload", sa.JSON(), nullable=False),
        sa.Column("status", sa.String(16), nullable=False),
        sa.Column("result", sa.JSON(), nullable=True),
        sa.Column("error", sa.Text(), nullable=True),
        sa.Column("started_at", sa.DateTime(timezone=True), nullable=True),
        sa.Column("finished_at", sa.DateTime(timezone=True), nullable=True),
        sa.PrimaryKeyConstraint("job_id", "index"),
    )


def downgrade() -> None:
    op.drop_table("job_parts")
    with op.batch_alter_table("jobs") as batch:
        batch.drop_column("parts_done")
        batch.drop_column("parts_total")
