"""A report's HTML printed to PDF by headless Chromium (Debian's ``chromium``): the same page, so
the PDF shows exactly the HTML's numbers. No network: the page is a local file with nothing to
fetch, and Chromium starts with its background services off."""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from ..errors import ServiceError

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
TIMEOUT_S = 90
FLAGS = ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-extensions",
         "--no-pdf-header-footer", "--run-all-compositor-stages-before-draw")


def browser() -> str | None:
    configured = os.environ.get("HULLAB_CHROMIUM")
    if configured:
        return configured if shutil.which(configured) or Path(configured).is_file() else None
    return next((path for name in BROWSERS if (path := shutil.which(name))), None)


def html_to_pdf(html: str) -> bytes:
    """The PDF of ``html``; 503 when no Chromium is installed, 500-free on its failure."""
    exe = browser()
    if exe is None:
        raise ServiceError(503, "PDF reports need Chromium (Debian: apt-get install chromium; or set "
                                "HULLAB_CHROMIUM); the HTML report (.html) needs nothing", title="PDF renderer missing")
    with tempfile.TemporaryDirectory(prefix="hullab-report-") as tmp:
        page, out = Path(tmp) / "report.html", Path(tmp) / "report.pdf"
        page.write_text(html, encoding="utf-8")
        try:
            subprocess.run([exe, *FLAGS, f"--user-data-dir={tmp}/profile", f"--print-to-pdf={out}", page.as_uri()],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=TIMEOUT_S, check=False)
        except subprocess.TimeoutExpired:
            raise ServiceError(503, f"Chromium took more than {TIMEOUT_S} s to print the report",
                               title="PDF rendering timed out") from None
        if not out.is_file() or out.stat().st_size == 0:
            raise ServiceError(503, "Chromium printed no PDF (see the server log)", title="PDF rendering failed")
        return out.read_bytes()
