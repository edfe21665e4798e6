"""The dashboard's layout (README "Architecture"): views import core/ and forms/ parts, never
another view; shared constants and helpers are written once.

Reference: issue 11 ("no view imports another view"; ``escapeHtml``, ``presetsOf``, ``G`` and
``KNOT`` were written three to five times). Read from the source text.
"""

from __future__ import annotations

import pathlib
import re

JS = pathlib.Path(__file__).resolve().parents[2] / "frontend" / "js"
IMPORT = re.compile(r'^import [^;]*? from "([^"]+)";', re.M | re.S)


def _view_of(path: pathlib.Path) -> pathlib.Path:
    """A view is a file directly in views/ or a folder there (views/roll/: one view in files)."""
    rel = path.resolve().relative_to((JS / "views").resolve())
    return rel.parts[0] if len(rel.parts) > 1 else rel


def test_no_view_imports_another_view():
    views = (JS / "views").resolve()
    bad = [f"{p.relative_to(JS)} imports {target}" for p in sorted(views.rglob("*.js"))
           for target in IMPORT.findall(p.read_text())
           if (p.parent / target).resolve().is_relative_to(views)
           and _view_of((p.parent / target).resolve()) != _view_of(p)]
    assert bad == []


def test_core_and_forms_import_no_view():
    bad = [f"{p.relative_to(JS)} imports {target}" for d in ("core", "forms") for p in sorted((JS / d).rglob("*.js"))
           for target in IMPORT.findall(p.read_text()) if "/views/" in f"/{target}"]
    assert bad == []


def test_shared_helpers_are_defined_once():
    defs = {"escapeHtml": r"function escapeHtml\(", "presetsOf": r"function presetsOf\(",
            "G": r"const G = ", "KNOT": r"const KNOT = "}
    where = {name: [str(p.relative_to(JS)) for p in JS.rglob("*.js") if re.search(pattern, p.read_text())]
             for name, pattern in defs.items()}
    assert all(len(files) == 1 for files in where.values()), where


def test_the_dashboard_computes_no_physics():
    """Issue 11: "the dashboard computes no physics (it asks the API)". The views, core and forms
    hold no square root, exponential, natural logarithm or trigonometric function and no
    gravity, except core/units.js, whose named unit conversions (Fn <-> m/s, omega <-> lambda,
    Froude scaling of a default) show a typed value in another unit. log10 (plot axes) is allowed."""
    physics = re.compile(r"Math\.(sqrt|cbrt|exp|log|log1p|sin|cos|tan|asin|acos|atan|atan2|hypot)\(|\bimport\s*\{[^}]*\bG\b")
    bad = [f"{p.relative_to(JS)}:{i}: {line.strip()[:90]}" for p in sorted(JS.rglob("*.js")) if p.name != "units.js"
           for i, line in enumerate(p.read_text().splitlines(), 1) if physics.search(line)]
    assert bad == []
