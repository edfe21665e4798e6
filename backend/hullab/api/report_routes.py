"""The three report downloads of a hull, a comparison or a study: ``report.html`` (one
self-contained page, shown inline), ``report.pdf`` (the same page printed by Chromium) and
``export.xlsx`` (its tables, one sheet each, units in the headers)."""

from __future__ import annotations

from typing import Annotated, Callable

from fastapi import APIRouter, Path, Response
from sqlalchemy.orm import Session

from hullab.contracts.base import MAX_ID

from .deps import SessionDep

ItemId = Annotated[int, Path(ge=1, le=MAX_ID)]
FORMATS = {
    "report.html": ("html", "text/html", "one self-contained page: figures inline, opens with no network"),
    "report.pdf": ("pdf", "application/pdf", "the HTML report printed by headless Chromium (503 without it)"),
    "export.xlsx": ("xlsx", "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet",
                    "every table of the report, one sheet each, units in the headers"),
}


def add_report_routes(router: APIRouter, collection: str, noun: str,
                      render: Callable[[Session, int, str], tuple[bytes, str]]) -> None:
    """``/{collection}/{item_id}/report.html|.pdf`` and ``export.xlsx``; 404 for an unknown id, 409
    while there is nothing to report (a comparison still computing)."""
    for name, (fmt, media, what) in FORMATS.items():
        def endpoint(item_id: ItemId, session: SessionDep, _fmt: str = fmt, _name: str = name) -> Response:
            content, media_type = render(session, item_id, _fmt)
            headers = {} if _fmt == "html" else {
                "Content-Disposition": f'attachment; filename="{noun}-{item_id}.{_name.rsplit(".", 1)[1]}"'}
            return Response(content, media_type=media_type, headers=headers)

        endpoint.__name__ = f"{noun}_{name.replace('.', '_')}"
        endpoint.__doc__ = f"The {noun}'s {name}: {what}."
        router.add_api_route(f"/{collection}/{{item_id}}/{name}", endpoint, methods=["GET"], response_class=Response,
                             responses={200: {"content": {media: {}}}, 409: {"description": "nothing to report yet"},
                                        503: {"description": "no PDF renderer (Chromium)"}})
