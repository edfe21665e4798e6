"""Issue 12, "safe output" in the dashboard: user text that reaches Plotly (MSI point labels)
is shown as text, never as links, images or styles, and the dashboard's CSV export neutralises
formula-like cells. The page runs under the dashboard's Content-Security-Policy, so a CSP
violation by the dashboard itself would show as a console error here.

Reference: the issue's finding "MSI point labels put live links and styles into Plotly
legends"; OWASP "CSV Injection".
"""

from __future__ import annotations

import time

import httpx
import pytest

from .conftest import assert_no_js_errors

pytestmark = pytest.mark.browser

LINK = '<a href="javascript:window.__pwned=1">click</a>'
STYLED = '<b style="font-size:80px">big</b><img src=x onerror="window.__pwned=2">'


def _msi_job(base_url: str) -> tuple[dict, str]:
    hulls = httpx.get(f"{base_url}/api/v1/hulls", timeout=30).json()["hulls"]
    hull = next(h for h in hulls if h["source"] == "library:demo" and h["name"] == "Wigley 4 m")
    params = {"hull_id": hull["id"], "loading": {"draft_m": 0.25, "KG_m": 0.2, "kxx_m": 0.14, "kyy_m": 1.0},
              "speed_mps": 0.6, "heading_deg": 180.0, "sea": {"spectrum": "jonswap", "Hs_m": 0.1, "Tp_s": 2.0},
              "points": [{"x_m": 2.0, "y_m": 0.0, "z_m": 0.2, "label": LINK},
                         {"x_m": 3.8, "y_m": 0.0, "z_m": 0.25, "label": STYLED}]}
    r = httpx.post(f"{base_url}/api/v1/jobs", json={"kind": "msi", "params": params}, timeout=30)
    assert r.status_code == 202, r.text
    job_id = r.json()["job_id"]
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        job = httpx.get(f"{base_url}/api/v1/jobs/{job_id}", timeout=30).json()
        if job["status"] in ("succeeded", "failed"):
            break
        time.sleep(0.2)
    assert job["status"] == "succeeded", job.get("error")
    return hull, job_id


def test_msi_labels_with_markup_are_shown_as_text(page, base_url):
    hull, job_id = _msi_job(base_url)
    page.goto(f"/#/hulls/{hull['id']}/seakeeping/{job_id}")
    page.wait_for_selector('#sk-msi-curves-plot[data-ready="1"]', timeout=120_000)
    legend = page.locator("#sk-msi-curves-plot .legend")
    assert legend.locator("a").count() == 0 and legend.locator("img").count() == 0
    assert legend.locator("b").count() == 0
    texts = page.evaluate("() => Array.from(document.querySelectorAll('#sk-msi-curves-plot .legendtext'))"
                          ".map(e => e.textContent)")
    assert any('<a href="javascript:' in t for t in texts), texts  # the label, literally
    assert page.evaluate("() => window.__pwned") is None
    cells = page.locator("#sk-msi-table tbody td").all_inner_texts()
    assert any(LINK in c for c in cells)  # the table shows the label as text too

    csv_text = page.evaluate("""async () => {
        const { toCsv } = await import('/static/js/core/plots.js');
        return toCsv(['label', 'msi_percent'], [['=cmd|\\' /C calc\\'!A0', 1.5], ['-1.5', -2], ['@SUM(A1)', 3]]);
    }""")
    assert csv_text.splitlines()[1:] == ["'=cmd|' /C calc'!A0,1.5", "-1.5,-2", "'@SUM(A1),3"]
    assert_no_js_errors(page)
