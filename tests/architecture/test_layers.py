"""The dependency rule of the layers (README "Architecture"), read from the source with ``ast``.

Reference: issue 11's rule ``api -> services -> {jobs, db, workbench} -> physics``. Each test
lists every offending import (module and line), so it fails with what to fix.
"""

from __future__ import annotations

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2] / "backend" / "hullab"


def _module(path: pathlib.Path) -> list[str]:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    return parts[:-1] if parts[-1] == "__init__" else parts


def imports_of(path: pathlib.Path) -> list[tuple[int, str]]:
    """Every ``hullab.*`` module imported by ``path`` (relative imports resolved), with its line."""
    package = _module(path) if path.name == "__init__.py" else _module(path)[:-1]
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            name = ".".join(base + ([node.module] if node.module else []))
            out += [(node.lineno, f"{name}.{a.name}" if not node.module else name) for a in node.names]
    return [(line, name) for line, name in out if name == "hullab" or name.startswith("hullab.")]


def offenders(layer: str, allowed: tuple[str, ...]) -> list[str]:
    bad = []
    for path in sorted((ROOT / layer).rglob("*.py")):
        for line, name in imports_of(path):
            if name == "hullab":  # the package root: its version only
                continue
            if not any(name == a or name.startswith(a + ".") for a in allowed):
                bad.append(f"{path.relative_to(ROOT)}:{line} imports {name}")
    return bad


@pytest.mark.parametrize("layer, allowed", [
    ("physics", ("hullab.physics",)),
    ("design", ("hullab.design",)),
    ("workbench", ("hullab.workbench", "hullab.physics")),
    ("contracts", ("hullab.contracts", "hullab.workbench", "hullab.design", "hullab.physics")),
    ("db", ("hullab.db", "hullab.contracts", "hullab.physics", "hullab.config")),
    ("jobs", ("hullab.jobs", "hullab.contracts", "hullab.db", "hullab.workbench", "hullab.design", "hullab.physics",
              "hullab.config")),
    ("services", ("hullab.services", "hullab.contracts", "hullab.jobs", "hullab.db", "hullab.workbench",
                  "hullab.design", "hullab.physics", "hullab.config")),
    ("api", ("hullab.api", "hullab.services", "hullab.contracts", "hullab.config")),
])
def test_a_layer_imports_only_the_layers_below_it(layer, allowed):
    """physics is pure numerics; the workbench is an application of the physics only; the
    contracts turn requests into physics objects (a study's, into the workbench's conditions and
    effects) and know nothing of the web or the jobs; the
    database stores hulls, jobs and studies and knows nothing of the jobs' kinds; the job
    engine and the services (use cases) never import the web layer; the web layer reaches the
    jobs, the database, the workbench and the physics only through the services."""
    assert offenders(layer, allowed) == []


def test_no_error_location_is_parsed_back_from_a_message():
    """Locations travel as ``InputError.loc`` (:mod:`hullab.physics.errors`), not as message text."""
    bad = [f"{p.relative_to(ROOT)}:{i + 1}" for p in ROOT.rglob("*.py")
           for i, line in enumerate(p.read_text().splitlines()) if 'partition(": ")' in line and "str(exc" in line]
    assert bad == []


def test_no_job_kind_imports_another_kind():
    """A kind is params -> physics -> result; what kinds share lives in :mod:`hullab.contracts`."""
    kinds = ROOT / "jobs" / "kinds"
    bad = [f"{p.name}:{line} imports {name}" for p in sorted(kinds.glob("*.py")) if p.name != "__init__.py"
           for line, name in imports_of(p)
           if name.startswith("hullab.jobs.kinds.") and name != f"hullab.jobs.kinds.{p.stem}"]
    assert bad == []
