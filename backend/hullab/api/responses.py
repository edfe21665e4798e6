"""Response class that can never emit NaN: non-finite floats become ``null``."""

from __future__ import annotations

import json
from typing import Any

from fastapi.responses import JSONResponse

from hullab.contracts.jsonsafe import to_jsonable


class SafeJSONResponse(JSONResponse):
    def render(self, content: Any) -> bytes:
        return json.dumps(to_jsonable(content), allow_nan=False, ensure_ascii=False,
                          separators=(",", ":")).encode("utf-8")
