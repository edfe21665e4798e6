"""The dashboard on a server that requires a token (HULLAB_REQUIRE_AUTH, the compose default):
it asks for the token once, then shows the library with it; demo hulls cannot be deleted.

Reference: issue 12, "the dashboard asks for the token when needed".
"""

from __future__ import annotations

import subprocess
import sys

import pytest

from tests.live_server import Server

from .conftest import VIEWPORT, assert_no_js_errors

pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def locked_server(tmp_path_factory):
    root = tmp_path_factory.mktemp("hullab-locked")
    srv = Server(root / "data", root / "serve.log", env={"HULLAB_REQUIRE_AUTH": "true"})
    srv.start()
    out = subprocess.run([sys.executable, "-m", "hullab.cli", "token", "create", "--workspace", "lab",
                          "--data-dir", str(root / "data")], capture_output=True, text=True, check=True)
    yield srv, out.stdout.strip().splitlines()[-1]
    srv.stop()


def test_the_dashboard_asks_for_the_token_and_then_works(browser, locked_server):
    server, token = locked_server
    context = browser.new_context(viewport=VIEWPORT, base_url=server.url)
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    page.js_errors = errors
    try:
        page.goto("/#/hulls")
        page.wait_for_selector("#auth-dialog[open]", timeout=20_000)
        page.screenshot(path="/tmp/hullab_token_dialog.png")
        page.fill("#auth-token", token)
        page.click("#auth-ok")
        page.wait_for_selector("table tbody tr", timeout=20_000)
        names = page.locator("table tbody tr").all_inner_texts()
        assert any("Box barge" in n for n in names), names
        demo_delete = page.locator("table tbody tr", has_text="Box barge").locator("button", has_text="Delete")
        assert demo_delete.is_disabled()
        assert page.evaluate("() => sessionStorage.getItem('hullab-token')") == token
        page.screenshot(path="/tmp/hullab_token_dialog_done.png", full_page=True)
        assert_no_js_errors(page, allow=("401",))
    finally:
        context.close()
