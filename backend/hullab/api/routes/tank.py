"""Tank data as it comes (issue 10, part 4): regular-wave runs as time series -> one RAO record.

``POST /api/v1/tank/regular-waves`` takes the runs (CSV text ``time_s, wave_m, <motion>``, each
with an optional analysis window and wave-maker frequency) and answers with each run's RAO point
(frequency, probe amplitude, motion amplitude, phase, window, steadiness, warnings), each run's
curves for plotting (thinned), and ``measurements_csv``: the RAO record to post as a ``rao``
study (``omega_radps,rao,wave_amplitude_m``). Nothing is stored: the analysis is cheap and
repeated as the user moves a window. Errors name the run and the column (``runs.2.csv: line 7,
column roll_deg: ...``).
"""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.concurrency import run_in_threadpool
from pydantic import ValidationError

from hullab.contracts.tank import RegularWavesRequest
from hullab.services import tank
from hullab.services.errors import validation_errors

from ..deps import SettingsDep
from ..errors import Problem
from ..uploads import parse_json_object, read_body

router = APIRouter(tags=["validation"])


@router.post("/tank/regular-waves")
async def regular_waves(request: Request, settings: SettingsDep) -> dict:
    """Regular-wave runs (time series of the wave probe and the motion) -> RAO points by a
    first-harmonic fit over each run's window, and the RAO record as ``measurements_csv``
    (``omega_radps,rao,wave_amplitude_m``) for ``POST /api/v1/studies`` with kind ``rao``."""
    limit = settings.max_upload_bytes
    if not request.headers.get("content-type", "").startswith("application/json"):
        raise Problem(415, "send application/json with the runs' CSV text")
    fields = parse_json_object(await read_body(request, 2 * limit))
    try:
        req = RegularWavesRequest.model_validate(fields)
    except ValidationError as exc:
        raise tank.runs_refused([{"loc": loc, "msg": msg} for loc, msg in validation_errors(exc)]) from None
    for i, r in enumerate(req.runs):
        if len(r.csv.encode("utf-8", "surrogatepass")) > limit:
            raise Problem(413, f"runs.{i}.csv: exceeds the upload limit of {limit} bytes", title="Upload too large")
    heading = req.heading_deg if req.heading_deg is not None else (90.0 if req.mode == "roll" else 180.0)
    labels = [r.label or f"run {i + 1}" for i, r in enumerate(req.runs)]
    repeated = [{"loc": f"runs.{i}.label", "msg": f"label {label!r} is used twice"}
                for i, label in enumerate(labels) if label in labels[:i]]
    if repeated:
        raise tank.runs_refused(repeated)

    return await run_in_threadpool(tank.analyse, req, heading, labels)
