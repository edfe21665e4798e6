"""A report in the asked format: ``html``, ``pdf`` or ``xlsx`` -> (bytes, media type)."""

from __future__ import annotations

from .document import Report, to_html
from .pdf import html_to_pdf
from .xlsx import to_xlsx

MEDIA = {"html": "text/html; charset=utf-8", "pdf": "application/pdf",
         "xlsx": "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet"}


def render(report: Report, fmt: str) -> tuple[bytes, str]:
    if fmt == "html":
        return to_html(report).encode("utf-8"), MEDIA["html"]
    if fmt == "pdf":
        return html_to_pdf(to_html(report)), MEDIA["pdf"]
    return to_xlsx(report), MEDIA["xlsx"]
