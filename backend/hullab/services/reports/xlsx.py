"""A report's tables as a workbook: one sheet per table, the unit in each column's header. Text
is written as text, never as a formula (a hull named ``=cmd|' /C calc'!A0`` stays a string)."""

from __future__ import annotations

import io
import math
import re

from openpyxl import Workbook

from .document import Report

_BAD_SHEET_CHARS = re.compile(r"[\[\]:*?/\\]")


def _sheet_name(name: str, used: set[str]) -> str:
    base = _BAD_SHEET_CHARS.sub(" ", name).strip()[:28] or "table"
    candidate, n = base, 2
    while candidate.lower() in used:
        candidate, n = f"{base[:25]} {n}", n + 1
    used.add(candidate.lower())
    return candidate


def to_xlsx(report: Report) -> bytes:
    book = Workbook()
    book.remove(book.active)
    used: set[str] = set()
    for table in report.tables():
        sheet = book.create_sheet(_sheet_name(table.sheet or table.title, used))
        sheet.append([f"{name} [{unit}]" if unit else name for name, unit in table.columns])
        for row in table.rows:
            sheet.append([None for _ in row])
            for col, value in enumerate(row, start=1):
                cell = sheet.cell(row=sheet.max_row, column=col)
                if isinstance(value, bool):
                    cell.value = "pass" if value else "fail"
                elif isinstance(value, (int, float)):
                    cell.value = value if math.isfinite(value) else None
                elif value is not None:
                    cell.value = str(value)
                    cell.data_type = "s"  # openpyxl would take a leading "=" as a formula
        for i, (name, unit) in enumerate(table.columns, start=1):
            sheet.column_dimensions[sheet.cell(row=1, column=i).column_letter].width = max(10, min(40, len(name) + len(unit) + 4))
    out = io.BytesIO()
    book.save(out)
    return out.getvalue()
