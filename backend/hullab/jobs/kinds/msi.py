"""Job kind ``msi``: vertical acceleration and Motion Sickness Incidence at deck points and over
a deck grid (issue 4 REST contract); the computation is
:func:`hullab.physics.seakeeping.deck_msi.deck_msi`."""

from __future__ import annotations

import csv
import io

from hullab.contracts.params.msi import MSIParams
from hullab.physics.seakeeping.deck_msi import DeckGrid, DeckPoint, deck_msi

from ...contracts.loading import floating_problems
from ...contracts.results.seakeeping import MSIResult
from ..registry import JobContext, JobKind, register


def check(p: MSIParams, hulls: dict) -> list[tuple[str, str]]:
    """Submit-time check: the loading floats the hull upright."""
    return floating_problems(hulls[p.hull_id], p.loading.to_loading(p.water))


def run(p: MSIParams, ctx: JobContext) -> dict:
    points = [DeckPoint(pt.x_m, pt.y_m, pt.z_m, pt.label) for pt in p.points]
    grid = DeckGrid(*p.grid.axes(), z_m=p.grid.z_m) if p.grid is not None else None
    return deck_msi(ctx.hull(p.hull_id), p.loading.to_loading(p.water), p.sea.build(), speed_mps=p.speed_mps,
                    heading_deg=p.heading_deg, points=points, grid=grid, omegas_radps=p.omegas(),
                    exposure_h=p.exposure_h, regular_wave_amplitude_m=p.regular_wave_amplitude_m,
                    msi_model=p.msi_model, msi_frequency=p.msi_frequency, progress=ctx.progress)


def to_csv(result: dict) -> str:
    """One row per point: position, accelerations, mean encounter frequency, MSI, ISO boundary."""
    cols = ["x_m", "y_m", "z_m", "rms_vertical_acceleration_mps2", "mean_abs_vertical_acceleration_mps2",
            "mean_encounter_frequency_radps", "msi_percent", "iso2631_boundary_mps2"]
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["label", *cols, "warnings"])
    for pt in result.get("points", []):
        row = [pt["label"], *(pt.get(c) for c in cols), "; ".join(pt.get("warnings") or [])]
        w.writerow(["" if v is None else v for v in row])
    return out.getvalue()


register(JobKind(name="msi", result_model=MSIResult, title="Vertical accelerations and Motion Sickness Incidence",
                 params_model=MSIParams, run=run, to_csv=to_csv, check=check))
