"""Browser tests: the real app (`hullab serve`: API + a real Celery worker on SQLite) driven by
Playwright in the Debian ``chromium`` package.

No browser download ever happens here (never ``playwright install``): the system Chromium is
launched through ``executable_path``. Without it the tests fail with a message saying so — they
are not skipped, because CI installs the package.
"""

from __future__ import annotations

import math
import os
import shutil
from pathlib import Path

import httpx
import pytest

from tests.live_server import Server  # noqa: F401  (screenshot.py takes it from here)

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"

CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
VIEWPORT = {"width": 1400, "height": 900}


def chromium_path() -> str:
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    pytest.fail(
        "Debian chromium is not installed (no `chromium` on PATH). Install it with "
        "`apt-get install chromium`; do not run `playwright install`.",
        pytrace=False,
    )


@pytest.fixture(scope="session")
def server(tmp_path_factory):
    root = tmp_path_factory.mktemp("hullab-browser")
    srv = Server(root / "data", root / "serve.log")
    srv.start()
    yield srv
    srv.stop()


@pytest.fixture(scope="session")
def base_url(server) -> str:
    return server.url


@pytest.fixture(scope="session")
def browser():
    exe = chromium_path()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS, headless=True)
        yield b
        b.close()


@pytest.fixture
def page(browser, base_url):
    """A fresh page that records console errors and uncaught exceptions in ``page.js_errors``."""
    context = browser.new_context(viewport=VIEWPORT, base_url=base_url, accept_downloads=True)
    pg = context.new_page()
    pg.set_default_timeout(20_000)
    errors: list[str] = []
    pg.on("pageerror", lambda exc: errors.append(f"pageerror: {exc}"))
    pg.on("console", lambda msg: errors.append(f"console.{msg.type}: {msg.text}") if msg.type == "error" else None)
    pg.js_errors = errors
    yield pg
    context.close()


def assert_no_js_errors(page, allow: tuple[str, ...] = ()) -> None:
    """No uncaught exception and no console error, except messages containing an ``allow`` text."""
    bad = [e for e in page.js_errors if not any(a in e for a in allow)]
    assert not bad, "JavaScript errors in the page:\n" + "\n".join(bad)


def pytest_collection_modifyitems(items):
    for item in items:
        if "tests/browser" in str(item.fspath).replace(os.sep, "/"):
            item.add_marker(pytest.mark.browser)


def fmt(v: float, sig: int = 4) -> str:
    """The page's number format (ui.js fmt): `sig` significant digits, thousands grouped."""
    a = abs(v)
    if a >= 10**sig:
        return f"{round(v):,}"
    digits = max(0, sig - 1 - math.floor(math.log10(a)))
    return f"{v:,.{digits}f}"


def field_error(page, field: str, *words: str, form: str = "") -> str:
    """Wait for the message under the form field whose data-field is ``field`` (in the form
    ``form``, a selector, if given), check that it holds every one of ``words``; its text."""
    err = page.locator(f'{form} [data-field="{field}"] .field-error'.strip())
    err.wait_for()
    text = err.inner_text()
    assert all(w in text for w in words), text
    return text


def fill_form(page, values: dict) -> None:
    """Type each value into the input its selector names (str() of numbers)."""
    for selector, value in values.items():
        page.fill(selector, str(value))


def job_count(base_url: str) -> int:
    """How many jobs the server holds (to show that a refused form sent none)."""
    return len(httpx.get(f"{base_url}/api/v1/jobs", params={"limit": 200}, timeout=30).json()["jobs"])


def open_from_hull_page(page, hull_id, tab: str, form: str) -> None:
    """Open the hull's page, wait for its body plan, and follow the ``tab`` (an element id) to
    the analysis whose form is ``form`` (an element id), as a user does."""
    page.goto(f"/#/hulls/{hull_id}")
    page.wait_for_selector('#bodyplan-plot[data-ready="1"]')
    page.click(f"#{tab}")
    page.wait_for_selector(f"#{form}")


def refused_at(page, field: str, label: str, bound: str, form: str, input_selector: str) -> None:
    """A value the form refused itself: the message under the field names the field's label and
    the bound it breaks, and the input is marked invalid."""
    field_error(page, field, label, bound, form=form)
    assert page.get_attribute(input_selector, "aria-invalid") == "true"


def assert_no_job_sent(page, base_url: str, jobs_before: int, absent: tuple[str, ...] = ()) -> None:
    """Nothing reached the server (the job count is unchanged), no result element in ``absent``
    was drawn, and the page raised no JavaScript error."""
    page.wait_for_timeout(300)
    assert job_count(base_url) == jobs_before
    for selector in absent:
        assert page.locator(selector).count() == 0
    assert_no_js_errors(page)
