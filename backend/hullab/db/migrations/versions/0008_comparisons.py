"""Design comparisons (issue 13): a name, the hulls and conditions (its job's params), the
designer's weights, the job that computes it, and the published case it reproduces (``seed002``).

Created 2026-12-24.
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision, down_revision = "0008_comparisons", "0007_workspaces"  # alembic reads these two names


def upgrade() -> None:
    op.create_table(
        "comparisons",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("name", sa.String(200), nullable=False),
        sa.Column("job_id", sa.String(36), sa.ForeignKey("jobs.id"), nullable=False),
        sa.Column("weights", sa.JSON(), nullable=False),
        sa.Column("reference", sa.String(32), nullable=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("workspace_id", sa.Integer(), sa.ForeignKey("workspaces.id"), nullable=True),
    )
    op.create_index("ix_comparisons_workspace_id", "comparisons", ["workspace_id"])


def downgrade() -> None:
    op.drop_index("ix_comparisons_workspace_id", "comparisons")
    op.drop_table("comparisons")
