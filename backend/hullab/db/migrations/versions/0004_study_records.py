"""Multi-record validation studies (issue 10): studies.records.

Created 2026-12-19.
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision, down_revision = "0004_study_records", "0003_studies"  # alembic reads these two names


def upgrade() -> None:
    # Nullable: every existing study is a one-record study and keeps its conditions and measurement.
    op.add_column("studies", sa.Column("records", sa.JSON(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("studies") as batch:
        batch.drop_column("records")
