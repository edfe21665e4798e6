"""Response class that can never emit NaN: non-finite floats become ``null``."""

from __future__ import annotations

from typing import Any

from fastapi.responses import JSONResponse

from hullab.contracts.jsonsafe import dumps_bytes


class SafeJSONResponse(JSONResponse):
    def render(self, content: Any) -> bytes:
        return dumps_bytes(content)
