"""A job kind for tests only: sleeps in steps, reports progress, optionally fails or emits NaN.

Imported by tests/conftest.py (in-process worker) and tests/worker_app_for_tests.py (a real
worker subprocess); never part of the product.
"""

from __future__ import annotations

import time

from pydantic import BaseModel, ConfigDict, Field
from hullab.contracts.base import HullId

from hullab.jobs.registry import JobContext, JobKind, register


class SleepParams(BaseModel):
    model_config = ConfigDict(extra="forbid")
    steps: int = Field(5, ge=1, le=200)
    delay_s: float = Field(0.01, ge=0, le=2)
    fail: bool = False
    emit_nan: bool = False
    hull_id: HullId | None = None
    tag: str = ""  # lets a test force distinct params


def run(params: SleepParams, ctx: JobContext) -> dict:
    length_m = ctx.hull(params.hull_id).length if params.hull_id is not None else None
    for i in range(params.steps):
        time.sleep(params.delay_s)
        ctx.progress((i + 1) / params.steps, f"step {i + 1}/{params.steps}")
    if params.fail:
        raise ValueError("fail: asked to fail")
    return {
        "step": list(range(params.steps)),
        "square": [float(i * i) for i in range(params.steps)],
        "maybe_nan": [float("nan") if params.emit_nan else 0.0] * params.steps,
        "hull_length_m": length_m,
        "pid": __import__("os").getpid(),
    }


SLEEP_TEST = register(JobKind(
    name="sleep_test", title="Sleep in steps (tests only)", params_model=SleepParams, run=run,
))
