"""CSV that a spreadsheet opens as data: no text cell runs as a formula.

A hull named ``=cmd|' /C calc'!A0`` or an MSI point labelled ``@SUM(...)`` reaches the result
CSVs as a cell. Excel, LibreOffice and Google Sheets evaluate a cell that starts with ``=``,
``+``, ``-`` or ``@`` (and tab or CR, which they strip first), so such a text cell gets a
leading apostrophe (OWASP's "CSV injection" advice); numbers, ``-1.5`` among them, are left as
they are. The dashboard's own CSV exports do the same (``frontend/js/core/plots.js``).
"""

from __future__ import annotations

import csv
import io

TRIGGERS = ("=", "+", "-", "@", "\t", "\r")


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return text.strip() == text


def neutral_cell(text: str) -> str:
    if text.startswith(TRIGGERS) and not _is_number(text):
        return "'" + text
    return text


def neutralised_csv(text: str) -> str:
    """``text`` (any CSV) with every formula-like text cell neutralised; rows and order kept."""
    if not any(t in text for t in TRIGGERS):
        return text
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for row in csv.reader(io.StringIO(text, newline="")):
        writer.writerow([neutral_cell(cell) for cell in row])
    return out.getvalue()
