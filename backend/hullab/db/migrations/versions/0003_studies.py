"""Validation studies (issue 6): studies, study_iterations, study_diagnoses.

Created 2026-12-27.
"""
from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision, down_revision = "0003_studies", "0002_job_parts"  # alembic reads these two names


def upgrade() -> None:
    op.create_table(
        "studies",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("name", sa.String(200), nullable=False),
        sa.Column("hull_id", sa.Integer(), sa.ForeignKey("hulls.id", ondelete="CASCADE"), nullable=False),
        sa.Column("kind", sa.String(32), nullable=False),
        sa.Column("conditions", sa.JSON(), nullable=False),
        sa.Column("measurement", sa.JSON(), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_index("ix_studies_hull_id", "studies", ["hull_id"])
    op.create_table(
        "study_iterations",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("study_id", sa.Integer(), sa.ForeignKey("studies.id", ondelete="CASCADE"), nullable=False),
        sa.Column("index", sa.Integer(), nullable=False),
        sa.Column("effects", sa.JSON(), nullable=False),
        sa.Column("job_id", sa.String(36), sa.ForeignKey("jobs.id"), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.UniqueConstraint("study_id", "index", name="uq_study_iterations_study_id_index"),
    )
    op.create_table(
        "study_diagnoses",
        sa.Column("id", sa.Integer(), primary_key=True),
        sa.Column("study_id", sa.Integer(), sa.ForeignKey("studies.id", ondelete="CASCADE"), nullable=False),
        sa.Column("iteration_index", sa.Integer(), nullable=False),
        sa.Column("job_id", sa.String(36), sa.ForeignKey("jobs.id"), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_index("ix_study_diagnoses_study_id", "study_diagnoses", ["study_id"])


def downgrade() -> None:
    op.drop_index("ix_study_diagnoses_study_id", table_name="study_diagnoses")
    op.drop_table("study_diagnoses")
    op.drop_table("study_iterations")
    op.drop_index("ix_studies_hull_id", table_name="studies")
    op.drop_table("studies")
