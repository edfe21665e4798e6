"""Workspaces and API tokens (issue 12): who owns each hull, study and job.

Created 2026-12-23. Existing rows get workspace_id NULL: in open mode (the embedded default)
everything stays visible as before; with HULLAB_REQUIRE_AUTH they are shared and read-only.
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision, down_revision = "0007_workspaces", "0006_job_leases"  # alembic reads these two names

OWNED = ("hulls", "jobs", "studies")


def upgrade() -> None:
    op.create_table(
        "workspaces",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("name", sa.String(100), nullable=False, unique=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_table(
        "api_tokens",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("workspace_id", sa.Integer(), sa.ForeignKey("workspaces.id"), nullable=False),
        sa.Column("token_sha256", sa.String(64), nullable=False, unique=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_index("ix_api_tokens_workspace_id", "api_tokens", ["workspace_id"])
    # A plain ADD COLUMN (with its REFERENCES): batch mode would rebuild "hulls" on SQLite, and
    # dropping the old table would cascade-delete every study of the installation.
    sqlite = op.get_bind().dialect.name == "sqlite"
    for table in OWNED:
        if sqlite:  # alembic's add_column will not render a REFERENCES for SQLite; SQLite takes it
            op.execute(f"ALTER TABLE {table} ADD COLUMN workspace_id INTEGER "
                       "REFERENCES workspaces(id)")
        else:
            op.add_column(table, sa.Column("workspace_id", sa.Integer(), nullable=True))
            op.create_foreign_key(None, table, "workspaces", ["workspace_id"], ["id"])
        op.create_index(f"ix_{table}_workspace_id", table, ["workspace_id"])


def downgrade() -> None:
    for table in OWNED:
        op.drop_index(f"ix_{table}_workspace_id", table)
        with op.batch_alter_table(table) as batch:
            batch.drop_column("workspace_id")
    op.drop_index("ix_api_tokens_workspace_id", "api_tokens")
    op.drop_table("api_tokens")
    op.drop_table("workspaces")
