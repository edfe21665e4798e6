"""The request that generates a hull from one of the parametric generators."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field


class GenerateHullRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    generator: str = Field(description="one of the keys of GET /api/v1/generators")
    name: str = Field(min_length=1, max_length=200)
    parameters: dict[str, Any] = Field(default_factory=dict)
