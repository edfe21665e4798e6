"""The GZ view's IS Code 2008 Part A 2.3 weather criterion (the ``gz`` job's optional
``params.weather``) in Chromium, on the demo "Box barge 20 x 6 x 3 m" at its recorded loading
condition (draft 1.5 m, KG 2 m, sea water; GM 0.75 m).

Checks:

1. The "Weather criterion (IS Code 2.3)" group is off by default (its inputs disabled), and a GZ
   run with it off sends no ``weather`` in params; the 2.3 row then stays "n/a" (not evaluated)
   and no weather card is drawn.
2. With the group on, A = 200 m² and Z = 3 m (the bilge-keel area left at its default 0, no
   sharp bilge): the params sent hold ``weather`` = {A, Z, A_k = 0, sharp_bilge false}
   exactly; the card "Severe wind and rolling (IS Code 2.3)" appears with its figure, whose
   GZ trace is the job's ``result.weather`` curve exactly (it starts at a negative heel, to
   windward), with the l_w1 and l_w2 lines at the job's levers exactly and areas a and b shaded
   (A = 200 m², Z = 3 m give φ0 = 12.1° and φe = 17.2°: both intercepts exist); the values table
   shows l_w1 and area a as the job's values in the page's 4-significant-digit format.
   The criteria table has the rows "is2008.2.3.1.2.phi0" and "is2008.2.3.weather", each with a
   PASS or FAIL badge (not n/a) that is the job's ``passed``; the at-most φ0 row's Required cell
   starts with "≤", the at-least area row's with "≥"; the weather card's badge is the job's
   ``weather.passed``.
3. Bad input: A = -1 is refused by the form itself under the A input (its label and the
   schema's bound "> 0", input marked invalid) and no job is sent; a 422 of the real API naming
   ``params.weather.windage_lever_m`` (the request's Z changed to -1 on its way, after the form
   accepted it) lands under the Z input, and again no job is created.
No JavaScript errors anywhere (the provoked 422 excepted).
"""

from __future__ import annotations

import json

import httpx
import pytest

from .conftest import fmt, assert_no_job_sent, assert_no_js_errors, field_error, fill_form, job_count, refused_at

pytestmark = pytest.mark.browser

A, Z = 200.0, 3.0
ALLOW_422 = ("status of 422",)


def box_barge(base_url: str) -> dict:
    hulls = httpx.get(f"{base_url}/api/v1/hulls", timeout=30).json()["hulls"]
    return next(h for h in hulls if h["source"] == "library:demo" and h["name"].startswith("Box barge"))


def open_gz(page, hull: dict) -> None:
    page.goto(f"/#/hulls/{hull['id']}/gz")
    page.wait_for_selector("#gz-form")
    page.check("#gz-mode-draft")
    fill_form(page, {"#gz-draft": 1.5, "#gz-kg": 2.0, "#gz-lcg": "", "#gz-heel-from": 0, "#gz-heel-to": 90,
                     "#gz-heel-step": 2})


def posted_jobs(page) -> list[dict]:
    """The bodies of the POST /api/v1/jobs the page sends from now on."""
    sent: list[dict] = []
    page.on("request", lambda r: sent.append(r.post_data_json)
            if r.method == "POST" and r.url.endswith("/api/v1/jobs") else None)
    return sent


def job_of(page, base_url: str) -> dict:
    job_id = page.evaluate("location.hash").rsplit("/", 1)[-1]
    return httpx.get(f"{base_url}/api/v1/jobs/{job_id}", timeout=30).json()


def badge(page, criterion: str) -> str:
    return page.inner_text(f'#criteria-table tr[data-criterion="{criterion}"] .badge').strip()


def required_cell(page, criterion: str) -> str:
    return page.inner_text(f'#criteria-table tr[data-criterion="{criterion}"] td:nth-child(3)').strip()


def test_weather_off_sends_no_weather(page, base_url):
    """(1) Off by default: no ``weather`` in params, the 2.3 row not evaluated, no weather card."""
    open_gz(page, box_barge(base_url))
    assert not page.is_checked("#gz-wx-on")
    assert page.is_disabled("#gz-wx-area") and page.is_disabled("#gz-wx-lever")
    sent = posted_jobs(page)
    page.fill("#gz-heel-step", "5")
    page.click("#gz-submit")
    page.wait_for_selector('#gz-plot[data-ready="1"]', timeout=180_000)
    assert len(sent) == 1 and "weather" not in sent[0]["params"]
    assert badge(page, "is2008.2.3.weather") == "n/a"
    assert page.locator("#gz-weather-card").count() == 0
    assert_no_js_errors(page)


def test_weather_card_and_criteria_rows(page, base_url):
    """(2) A and Z given: the weather card, its figure and values, the two 2.3 rows with verdicts."""
    open_gz(page, box_barge(base_url))
    page.check("#gz-wx-on")
    assert page.is_enabled("#gz-wx-area")
    assert page.input_value("#gz-wx-keel") == "0" and not page.is_checked("#gz-wx-sharp")
    fill_form(page, {"#gz-wx-area": A, "#gz-wx-lever": Z})
    sent = posted_jobs(page)
    page.click("#gz-submit")
    page.wait_for_selector('#gz-weather-plot[data-ready="1"]', timeout=180_000)
    assert sent[0]["params"]["weather"] == {"windage_area_m2": A, "windage_lever_m": Z,
                                            "bilge_keel_area_m2": 0, "sharp_bilge": False}

    job = job_of(page, base_url)
    w = job["result"]["weather"]
    assert page.inner_text("#gz-weather-card h3") == "Severe wind and rolling (IS Code 2.3)"
    traces = page.evaluate("document.getElementById('gz-weather-plot').data.map(t => ({name: t.name, fill: t.fill || null, "
                           "x: Array.from(t.x), y: Array.from(t.y)}))")
    curve = next(t for t in traces if t["name"] == "GZ (calm water)")
    assert curve["x"] == w["heel_deg"] and curve["y"] == w["gz_m"]
    assert curve["x"][0] < 0  # the curve to windward
    levels = {t["name"].split(" =")[0]: t["y"] for t in traces if t["name"].startswith("l<sub>")}
    assert levels == {"l<sub>w1</sub>": [w["lw1_m"]] * 2, "l<sub>w2</sub>": [w["lw2_m"]] * 2}
    assert w["phi0_deg"] is not None and w["phi_e_deg"] is not None
    shaded = sorted(t["name"].split(" =")[0] for t in traces if t["fill"] == "toself")
    assert shaded == ["area a", "area b"]
    axes = page.evaluate("(() => { const l = document.getElementById('gz-weather-plot').layout; "
                         "return [l.xaxis.title.text, l.yaxis.title.text]; })()")
    assert "[deg]" in axes[0] and "[m]" in axes[1]
    assert page.inner_text('#gz-weather-table tr[data-key="lw1_m"] td.num') == fmt(w["lw1_m"])
    assert page.inner_text('#gz-weather-table tr[data-key="area_a_m_rad"] td.num') == fmt(w["area_a_m_rad"])
    assert page.inner_text('#gz-weather-table tr[data-key="area_a_m_rad"] td.unit') == "m·rad"

    rows = {c["id"]: c for c in job["result"]["criteria"]}
    for cid in ("is2008.2.3.1.2.phi0", "is2008.2.3.weather"):
        assert badge(page, cid) == ("PASS" if rows[cid]["passed"] else "FAIL")
    assert rows["is2008.2.3.1.2.phi0"]["sense"] == "at_most"
    assert required_cell(page, "is2008.2.3.1.2.phi0").startswith("≤")
    assert required_cell(page, "is2008.2.3.weather").startswith("≥")
    assert page.inner_text("#gz-weather-verdict") == ("PASS" if w["passed"] else "FAIL")
    assert "positive margin passes" in page.inner_text("#criteria-card .sub")
    assert_no_js_errors(page)


def test_bad_windage_lands_under_its_input(page, base_url):
    """(3) A = -1 refused at the A input by the form; the API's 422 on Z lands under the Z input."""
    open_gz(page, box_barge(base_url))
    page.check("#gz-wx-on")
    fill_form(page, {"#gz-wx-area": -1, "#gz-wx-lever": Z})
    before = job_count(base_url)
    page.click("#gz-submit")
    refused_at(page, "params.weather.windage_area_m2", "Windage area A", "> 0", "#gz-form", "#gz-wx-area")
    assert_no_job_sent(page, base_url, before, absent=("#gz-weather-plot", "#gz-plot"))

    # The form accepts A = 50 m²; the request's Z is made -1 on the way: the real API refuses it.
    def bad_lever(route):
        if route.request.method != "POST":
            route.continue_()
            return
        body = route.request.post_data_json
        body["params"]["weather"]["windage_lever_m"] = -1
        route.continue_(post_data=json.dumps(body))

    page.route("**/api/v1/jobs", bad_lever)
    page.fill("#gz-wx-area", "50")
    page.click("#gz-submit")
    field_error(page, "params.weather.windage_lever_m", "windage_lever_m", form="#gz-form")
    assert page.get_attribute("#gz-wx-lever", "aria-invalid") == "true"
    assert page.locator('#gz-form [data-field="params.weather.windage_area_m2"] .field-error').count() == 0
    page.wait_for_timeout(300)
    assert job_count(base_url) == before
    assert page.locator("#gz-weather-plot").count() == 0
    assert_no_js_errors(page, allow=ALLOW_422)
