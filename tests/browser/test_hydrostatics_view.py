"""The hull view's hydrostatics card floating a hull at a displacement (and LCG) in Chromium.

Reference hull: the demo "Box barge 20 x 6 x 3 m" (x from 0 at the aft end to L = 20 m,
amidships x = 10 m), or the same box made by the ``box`` generator if the demo is missing.
L = 20 m ≥ 10 m, so the card takes the displacement in tonnes.

1. Even keel (LCG blank): a box displacing Δ = ρ_sea·L·B·T with ρ_sea = 1026.02 kg/m³ and
   T = 1.2 m (Δ = 147 746.88 kg = 147.74688 t) floats at T = 1.2 m, trim 0. Tolerance: the draft
   shown, 4 significant digits ("1.200"), equals 1.2 m to within half its last digit (5e-4 m);
   the trim shown is 0 to within 5e-4°.
2. LCG = 9 m (1 m aft of amidships), KG = 2 m: bow up (trim > 0). Analytic box balance while
   no end emerges: with t = tan θ, B moves in the hull frame to
       x_B = L/2 − L²·t / (12 T),   z_B = T/2 + L²·t² / (24 T),
   and G lies on the earth vertical through B: x_B = LCG − (KG − z_B)·t. Solved for t:
   θ = 2.169°, T aft/fwd = T ± (L/2)·t = 1.579 / 0.8212 m, mean draft amidships still 1.2 m.
   Tolerance: the 4 digits shown agree within 0.1 % (trim) and 5e-4 m (drafts).
3. Δ = 10⁶ t does not float the box: the API's problem+json detail ("… does not float this
   hull") appears under the displacement input, nowhere else.
"""

from __future__ import annotations

import math
import re

import httpx
import pytest

from .conftest import assert_no_js_errors

pytestmark = pytest.mark.browser

L, B, D = 20.0, 6.0, 3.0
T = 1.2
RHO_SEA = 1026.02  # kg/m³
DISP_KG = RHO_SEA * L * B * T  # 147 746.88 kg
DISP_T = f"{DISP_KG / 1000:.8g}"  # "147.74688", as typed in tonnes
LCG_AFT, KG = 9.0, 2.0


def box_trim_tan(lcg: float, kg: float) -> float:
    """tan θ of the free-floating box at draft T (bisection on the balance above)."""
    def f(t: float) -> float:
        x_b = L / 2 - L**2 * t / (12 * T)
        z_b = T / 2 + L**2 * t**2 / (24 * T)
        return x_b - (lcg - (kg - z_b) * t)

    lo, hi = -0.1, 0.1
    assert f(lo) * f(hi) < 0
    for _ in range(200):
        mid = (lo + hi) / 2
        if f(lo) * f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return (lo + hi) / 2


def box_hull(base_url: str) -> dict:
    hulls = httpx.get(f"{base_url}/api/v1/hulls", timeout=30).json()["hulls"]
    for h in hulls:
        if h["name"] == "Box barge 20 x 6 x 3 m":
            return h
    r = httpx.post(f"{base_url}/api/v1/hulls", timeout=30, json={
        "generator": "box", "name": "Box barge 20 x 6 x 3 m (test)",
        "parameters": {"length_m": L, "breadth_m": B, "depth_m": D, "draft_m": 1.5},
    })
    assert r.status_code == 201, r.text
    return r.json()


def shown(page, key: str) -> float:
    """The number shown in the balance box for ``key`` ("1.200", "0.8212", "0")."""
    text = page.inner_text(f'#hs-balance [data-key="{key}"] .v')
    return float(re.sub(r"[^0-9eE.+\-]", "", text.replace("−", "-")))


def compute(page) -> None:
    """Press Compute and wait until the card's request has been answered and shown."""
    with page.expect_response(lambda r: re.search(r"/api/v1/hulls/\d+/hydrostatics\?", r.url) is not None):
        page.click("#hs-submit")
    page.wait_for_function(
        "() => !document.querySelector('#hs-submit').disabled"
        " && document.querySelector('#hs-status').textContent === ''"
    )


def test_float_box_at_displacement_and_lcg(page, base_url):
    hull = box_hull(base_url)
    assert hull["particulars"]["length_m"] == pytest.approx(L)
    page.goto(f"/#/hulls/{hull['id']}")
    page.wait_for_selector('#profile-plot[data-ready="1"]')
    page.wait_for_selector("#hydro-table")

    # Default unchanged: at the design draft, no balance box.
    assert page.is_checked("#hs-mode-draft")
    assert float(page.input_value("#hs-draft")) == pytest.approx(1.5)
    assert page.locator("#hs-disp").is_hidden()
    assert page.locator("#hs-balance").count() == 0
    assert page.inner_text('#hydro-table tr[data-key="draft_m"] td.num') == "1.500"

    # 1. Floating at Δ = ρ·L·B·T, LCG blank: T = 1.2 m, even keel.
    page.check("#hs-mode-disp")
    assert page.locator("#hs-draft").is_hidden() and page.locator("#hs-trim").is_hidden()
    assert "[t]" in page.inner_text('label[for="hs-disp"]')
    page.fill("#hs-kg", str(KG))
    page.select_option("#hs-water", "sea")
    page.fill("#hs-disp", DISP_T)
    page.fill("#hs-lcg", "")
    compute(page)
    page.wait_for_selector('#hs-balance[data-lcg-m=""]')
    assert float(page.get_attribute("#hs-balance", "data-requested-kg")) == pytest.approx(DISP_KG, rel=1e-7)
    assert page.inner_text('#hs-balance [data-key="draft_m"] .v') == "1.200 m"
    assert shown(page, "draft_m") == pytest.approx(T, abs=5e-4)
    assert shown(page, "trim_deg") == pytest.approx(0.0, abs=5e-4)
    assert "even keel" in page.inner_text('#hs-balance [data-key="trim_deg"]')
    assert shown(page, "draft_aft_m") == pytest.approx(T, abs=5e-4)
    assert shown(page, "draft_fwd_m") == pytest.approx(T, abs=5e-4)
    # The full table agrees; the requested mass is not repeated there.
    assert page.inner_text('#hydro-table tr[data-key="draft_m"] td.num') == "1.200"
    assert page.locator('#hydro-table tr[data-key="displacement_kg_requested"]').count() == 0

    # 2. LCG 1 m aft of amidships: bow up, by the analytic box balance.
    t = box_trim_tan(LCG_AFT, KG)
    trim_ref = math.degrees(math.atan(t))
    assert 2.1 < trim_ref < 2.2  # 2.169°
    page.fill("#hs-lcg", str(LCG_AFT))
    compute(page)
    page.wait_for_selector(f'#hs-balance[data-lcg-m="{LCG_AFT:g}"]')
    trim = shown(page, "trim_deg")
    assert trim > 0
    assert trim == pytest.approx(trim_ref, rel=1e-3)
    assert "bow up" in page.inner_text('#hs-balance [data-key="trim_deg"]')
    assert shown(page, "draft_m") == pytest.approx(T, abs=5e-4)
    assert shown(page, "draft_aft_m") == pytest.approx(T + L / 2 * t, abs=5e-4)
    assert shown(page, "draft_fwd_m") == pytest.approx(T - L / 2 * t, abs=5e-4)
    # The profile's waterline is drawn trimmed: deeper aft than forward.
    wl = page.evaluate("document.getElementById('profile-plot').layout.shapes.find(s => s.name === 'wl')")
    assert wl["y0"] > wl["y1"]

    # Back to "at draft": the same condition carried over (draft 1.2 m, trim 2.169°).
    page.check("#hs-mode-draft")
    compute(page)
    assert float(page.input_value("#hs-draft")) == pytest.approx(T, abs=1e-6)
    assert float(page.input_value("#hs-trim")) == pytest.approx(trim_ref, rel=1e-4)
    assert page.locator("#hs-balance").count() == 0
    assert float(page.inner_text('#hydro-table tr[data-key="trim_deg"] td.num')) == pytest.approx(trim_ref, rel=1e-3)
    # ... and forward again: the LCG that balances that trim (9 m) is filled in.
    page.check("#hs-mode-disp")
    compute(page)
    assert float(page.input_value("#hs-lcg")) == pytest.approx(LCG_AFT, abs=1e-3)
    assert shown(page, "trim_deg") == pytest.approx(trim_ref, rel=1e-3)

    # 3. An absurd displacement: the API's message under the displacement input.
    page.fill("#hs-disp", "1e6")
    compute(page)
    err = page.locator('#hydro-form [data-field^="displacement_kg"] .field-error')
    err.wait_for()
    assert "does not float" in err.inner_text()
    assert "1,000,000 t" in err.inner_text()  # what was typed, in the unit asked for
    assert page.get_attribute("#hs-disp", "aria-invalid") == "true"
    assert page.locator('#hydro-form [data-field^="LCG_m"] .field-error').count() == 0
    assert page.locator("#hydro-form .form-error").is_hidden()
    assert "stale" in page.get_attribute("#hydro-out", "class")

    # An LCG far outside the hull: the message under the LCG input.
    page.fill("#hs-disp", DISP_T)
    page.fill("#hs-lcg", "500")
    compute(page)
    err = page.locator('#hydro-form [data-field^="LCG_m"] .field-error')
    err.wait_for()
    assert "LCG" in err.inner_text()
    assert page.locator('#hydro-form [data-field^="displacement_kg"] .field-error').count() == 0

    # The 422 answers are logged by Chromium as failed resources: those are expected.
    assert_no_js_errors(page, allow=("status of 422",))
