"""Hull summaries stored at upload (issue 12): hulls.summary, so the library list reads a few
hundred bytes per hull instead of rebuilding every hull's geometry.

Created 2026-12-23. Existing rows keep summary NULL and get it the first time the list reads
them (hullab.db.hulls.stored_summary).
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision, down_revision = "0005_hull_summary", "0004_study_records"  # alembic reads these two names


def upgrade() -> None:
    op.add_column("hulls", sa.Column("summary", sa.JSON(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("hulls") as batch:
        batch.drop_column("summary")
