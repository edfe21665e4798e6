"""The optional parts of the stack a test may need, and the one rule for skipping them.

Capytaine (the ``bem`` extra) and the Debian PostgreSQL/Redis binaries are optional on a
developer machine; ``.ci/run`` installs all of them. So a test that needs one is skipped only
when it is missing *and* ``CI`` is unset; under CI it runs, and a missing part fails it loudly
instead of hiding behind a skip.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
from pathlib import Path

import pytest

ON_CI = bool(os.environ.get("CI"))
HAVE_BEM = importlib.util.find_spec("capytaine") is not None


def pg_bin(name: str) -> str | None:
    """A PostgreSQL server binary: Debian's newest /usr/lib/postgresql/N/bin, else on PATH."""
    found = sorted(Path("/usr/lib/postgresql").glob(f"*/bin/{name}"))
    return str(found[-1]) if found else shutil.which(name)


HAVE_PG_REDIS = bool(pg_bin("initdb") and pg_bin("pg_ctl") and shutil.which("redis-server"))


def _optional_part(present: bool, reason: str, ci_failure: str):
    """The skip marker and the module guard for one optional part, by the rule above: the marker
    skips a test, ``require_module()`` a whole module, only when the part is absent and ``CI`` is
    unset; under CI the guard fails the module with ``ci_failure``."""
    marker = pytest.mark.skipif(not present and not ON_CI, reason=reason)

    def require_module() -> None:
        """For a module that needs the part throughout: skip it off CI, fail it under CI."""
        if present:
            return
        if ON_CI:
            pytest.fail(ci_failure, pytrace=False)
        pytest.skip(reason, allow_module_level=True)

    return marker, require_module


requires_bem, require_bem_module = _optional_part(
    HAVE_BEM,
    reason="needs Capytaine (pip install -e '.[bem]'), absent on this developer machine; never skipped "
           "under CI, which installs it (there a missing Capytaine fails the test)",
    ci_failure="capytaine is not installed but CI is set (pip install -e '.[bem]')")

requires_pg_redis, require_pg_redis_module = _optional_part(
    HAVE_PG_REDIS,
    reason="needs the Debian postgresql and redis-server binaries, absent on this developer machine; never "
           "skipped under CI, which installs them (there their absence fails the test)",
    ci_failure="postgresql/redis binaries not installed but CI is set: .ci/run installs them")
