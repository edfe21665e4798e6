"""Issue 12, "safe output": no text cell of a CSV runs as a spreadsheet formula, and every page
carries CSP, X-Frame-Options and nosniff.

Reference: OWASP, "CSV Injection" (cells starting with =, +, -, @, tab or CR are prefixed with
an apostrophe; numbers are left alone), and the issue's MSI point label and hull name attacks.
"""

from __future__ import annotations

import csv
import io

import pytest

from hullab.contracts.csv_cells import neutral_cell, neutralised_csv
from tests.api.helpers import run_job
from tests.api.test_msi_job import BOW, CG, msi_params, ship_id  # noqa: F401  (fixture)

ATTACKS = ["=cmd|' /C calc'!A0", "+HYPERLINK(\"http://x\")", "-2+3+cmd|' /C calc'!A0", "@SUM(A1:A9)",
           "\t=1+1", "\r=1+1"]


@pytest.mark.parametrize("text", ATTACKS)
def test_formula_like_text_cells_get_an_apostrophe(text):
    assert neutral_cell(text) == "'" + text


@pytest.mark.parametrize("text", ["-1.5", "+2", "1e-3", "-0", "CG", "bow (x = 55 m)", ""])
def test_numbers_and_plain_text_are_left_alone(text):
    assert neutral_cell(text) == text


def test_a_csv_keeps_its_rows_and_quoting_when_neutralised():
    text = 'label,x_m\n"=a,b",-1.5\n"two\nlines",2\n@x,3\n'
    rows = list(csv.reader(io.StringIO(neutralised_csv(text))))
    assert rows == [["label", "x_m"], ["'=a,b", "-1.5"], ["two\nlines", "2"], ["'@x", "3"]]


def test_an_msi_point_label_is_neutralised_in_result_csv(client, ship_id):  # noqa: F811
    """An MSI point labelled like a formula reaches result.csv with an apostrophe first; the JSON
    result keeps the label as the user typed it."""
    label = "=cmd|' /C calc'!A0"
    job = run_job(client, "msi", msi_params(ship_id, points=[dict(CG), dict(BOW, label=label)]), timeout_s=60)
    assert job["result"]["points"][1]["label"] == label
    rows = list(csv.reader(io.StringIO(client.get(f"/api/v1/jobs/{job['job_id']}/result.csv").text)))
    assert rows[2][0] == "'" + label and rows[1][0] == "CG"
    assert all(not cell.startswith(("=", "@", "+")) for row in rows for cell in row)


@pytest.mark.parametrize("path", ["/", "/api/v1/hulls", "/api/v1/hulls/999999", "/static/js/app.js"])
def test_every_answer_carries_the_security_headers(client, path):
    r = client.get(path)
    assert r.headers["x-content-type-options"] == "nosniff"
    assert r.headers["x-frame-options"] == "DENY"
    csp = r.headers["content-security-policy"]
    assert "script-src 'self'" in csp and "frame-ancestors 'none'" in csp
    assert "'unsafe-inline'" not in csp.split("script-src", 1)[1].split(";", 1)[0]


def test_the_api_docs_may_run_their_inline_script_only(client):
    csp = client.get("/docs").headers["content-security-policy"]
    assert "script-src 'self' 'unsafe-inline'" in csp and "frame-ancestors 'none'" in csp
