"""The resistance view (Savitsky planing method, job kind ``resistance``) in Chromium.

Reference craft: the demo "V-hull Model I (reconstructed)" of seed 002 (Table 1: LWL = 0.642 m,
1.90 kg in fresh water, deadrise 55°). KG is not published; 0.05 m is assumed (as in
tests/api/test_resistance_job.py). Swept at length Froude numbers Fn = 0.5, 0.6, ..., 1.0 on the
at-rest waterline length, i.e. V = Fn·√(g·0.642 m) = 1.255 ... 2.509 m/s (2.44 ... 4.88 kn).

Checks and tolerances:

* the plotted R_T is the job's ``resistance_N`` exactly (relative 1e-9; N at this size), finite at
  every speed and rising over the upper end of the range (R(1.0) > R(0.9) > R(0.8));
* the speeds follow from the Froude numbers: V(Fn = 1) = √(9.80665·0.642) = 2.509 m/s within
  1e-3 m/s (the API uses the at-rest waterline length, 0.642 m for this hull);
* P_E = R_T·V and P_D = P_E/η with η = 0.7, relative 1e-6;
* the porpoising chart has one operating point per speed at (√(CLβ/2), τ) of the result;
* β = 55° is outside Savitsky's 0–30° data: the warning "deadrise 55 deg > 30 deg" must be visible
  on the page (warnings card and per-speed table);
* the result.csv link answers 200 with one row per speed; the plot CSV buttons download.
Bad inputs: KG left empty -> the API's "params.loading.KG_m" message under the KG input; a speed
range starting at 0 -> the message under the speed inputs, no job submitted.
Form from the contract: the scalar fields' choices, bounds and defaults equal GET /api/v1/kinds'
params schema of the kind exactly; an efficiency above its maximum is refused at its field.
"""

from __future__ import annotations

import math
from pathlib import Path

import httpx
import pytest

from .conftest import open_from_hull_page, assert_no_js_errors, job_count, refused_at, assert_no_job_sent

pytestmark = pytest.mark.browser

G = 9.80665
KG = 0.05
FROUDE = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
LWL = 0.642


def demo_hull(base_url: str, needle: str) -> dict:
    hulls = httpx.get(f"{base_url}/api/v1/hulls", timeout=30).json()["hulls"]
    return next(h for h in hulls if h["source"] == "library:demo" and needle in h["name"])


def plot_data(page, plot_id: str) -> list[dict]:
    return page.evaluate(
        f"document.getElementById('{plot_id}').data.map(t => ({{name: t.name, x: Array.from(t.x || []), y: Array.from(t.y || []), mode: t.mode}}))"
    )


def fill_sweep(page, start: str, stop: str, step: str, unit: str = "fr") -> None:
    page.select_option("#res-speed-unit", unit)
    page.fill("#res-v-from", start)
    page.fill("#res-v-to", stop)
    page.fill("#res-v-step", step)


def wait_plots(page, timeout: float = 120_000) -> None:
    for pid in ("res-power-plot", "res-attitude-plot", "res-components-plot", "res-porpoising-plot"):
        page.wait_for_selector(f'#{pid}[data-ready="1"]', timeout=timeout)


def test_resistance_sweep_on_demo_v_hull(page, base_url):
    """Model I from the hull page's Resistance tab: plots, warnings, porpoising points, CSV."""
    hull = demo_hull(base_url, "Model I (")
    open_from_hull_page(page, hull["id"], "tab-resistance", "res-form")
    # The hull's metadata loading (1.90 kg, fresh water) is prefilled; its KG is not published.
    assert page.is_checked("#res-by-disp")
    assert float(page.input_value("#res-disp")) == pytest.approx(1.90)
    assert page.input_value("#res-water") == "fresh"
    assert page.input_value("#res-kg") == ""
    page.fill("#res-kg", str(KG))
    fill_sweep(page, "0.5", "1.0", "0.1")
    assert page.inner_text("#res-speed-hint").startswith("6 speeds")
    page.click("#res-submit")
    page.wait_for_selector("#job-progress:not([hidden])")
    wait_plots(page)
    assert page.get_attribute("#job-progress", "data-status") == "succeeded"
    job_id = page.evaluate("location.hash").rsplit("/", 1)[-1]
    assert page.evaluate("location.hash") == f"#/hulls/{hull['id']}/resistance/{job_id}"
    job = httpx.get(f"{base_url}/api/v1/jobs/{job_id}", timeout=30).json()
    res = job["result"]
    assert job["params"]["froude_numbers"] == FROUDE

    # (1) Resistance and power: R_T finite and rising at the upper end, equal to the result.
    traces = {t["name"]: t for t in plot_data(page, "res-power-plot")}
    r = traces["R_T total resistance"]
    assert r["x"] == pytest.approx(FROUDE)
    assert len(r["y"]) == 6 and all(isinstance(v, (int, float)) and math.isfinite(v) for v in r["y"])
    assert r["y"] == pytest.approx(res["resistance_N"], rel=1e-9)
    assert r["y"][-1] > r["y"][-2] > r["y"][-3] > 0
    assert "[N]" in page.evaluate("document.getElementById('res-power-plot').layout.yaxis.title.text")
    v = res["speed_mps"]
    assert v[-1] == pytest.approx(math.sqrt(G * LWL), abs=1e-3)
    pe = [rr * vv for rr, vv in zip(res["resistance_N"], v)]
    assert res["effective_power_W"] == pytest.approx(pe, rel=1e-6)
    assert res["delivered_power_W"] == pytest.approx([p / 0.7 for p in pe], rel=1e-6)
    assert traces["P_E effective power"]["y"] == pytest.approx(pe, rel=1e-6)  # W at this size
    # Warnings on the plot: a marker at every speed that has one.
    n_warned = sum(1 for w in res["warnings"] if w)
    assert n_warned >= 1  # the deadrise warning at least, at every solved speed
    assert len(traces["⚠ speeds with warnings (hover)"]["x"]) == n_warned

    # (2) trim/sinkage and (3) components drawn from the same result.
    att = {t["name"]: t for t in plot_data(page, "res-attitude-plot")}
    assert att["τ trim"]["y"] == pytest.approx(res["trim_deg"])
    assert att["sinkage"]["y"] == pytest.approx(res["sinkage_m"])
    comp = {t["name"]: t for t in plot_data(page, "res-components-plot")}
    assert comp["Friction"]["y"] == pytest.approx(res["friction_N"])

    # (4) Porpoising chart: the limit curve and one operating point per speed.
    porp = {t["name"]: t for t in plot_data(page, "res-porpoising-plot")}
    pts = porp["operating points (speed)"]
    assert pts["x"] == pytest.approx(res["porpoising_x"])
    assert pts["y"] == pytest.approx(res["trim_deg"])
    assert any(name.startswith("τc porpoising limit") for name in porp)

    # Deadrise 55° > 30°: the warning is visible (summary card and per-speed table).
    warn = page.locator("#res-warnings", has_text="deadrise 55 deg > 30 deg")
    assert warn.is_visible()
    assert page.locator("#res-table tr.wrow", has_text="deadrise 55 deg > 30 deg").count() == 6
    assert page.locator("#res-table .badge", has_text="pre-planing").count() >= 1

    # CSV: the API's result.csv and a plot's own CSV button.
    href = page.get_attribute("#res-result-csv", "href")
    csv = httpx.get(base_url + href, timeout=30)
    assert csv.status_code == 200
    lines = csv.text.strip().splitlines()
    assert lines[0].startswith("speed_mps") and len(lines) == 7
    with page.expect_download() as dl:
        page.click('button.csv-btn[data-plot="res-power-plot"]')
    text = Path(dl.value.path()).read_text()
    assert text.splitlines()[0].startswith("case,speed_kn") and len(text.strip().splitlines()) == 7
    with page.expect_download() as dl:
        page.click('button.csv-btn[data-plot="res-porpoising-plot"]')
    assert "operating_point" in Path(dl.value.path()).read_text()

    # x axis toggle: the same curve against knots.
    page.select_option("#res-xaxis", "kn")
    page.wait_for_function("() => document.getElementById('res-power-plot').layout.xaxis.title.text.includes('[kn]')")
    r_kn = next(t for t in plot_data(page, "res-power-plot") if t["name"] == "R_T total resistance")
    assert r_kn["x"] == pytest.approx(res["speed_kn"])

    # Reload the job URL: the form is refilled and the result redrawn.
    page.reload()
    wait_plots(page)
    assert float(page.input_value("#res-kg")) == pytest.approx(KG)
    assert float(page.input_value("#res-v-from")) == pytest.approx(0.5)
    assert float(page.input_value("#res-v-to")) == pytest.approx(1.0)
    page.screenshot(path="/tmp/hullab_resistance_view.png", full_page=True)
    assert_no_js_errors(page)


def test_resistance_bad_inputs_next_to_fields(page, base_url):
    """KG missing: the API's error under the KG input. Speeds from 0: the error under the speeds."""
    hull = demo_hull(base_url, "Model I (")
    page.goto(f"/#/hulls/{hull['id']}/resistance")
    page.wait_for_selector("#res-form")
    fill_sweep(page, "0.5", "1.0", "0.1")
    page.fill("#res-kg", "")
    page.click("#res-submit")
    err = page.locator('#res-form [data-field^="params.loading.KG_m"] .field-error')
    err.wait_for()
    assert "KG_m" in err.inner_text()
    assert page.get_attribute("#res-kg", "aria-invalid") == "true"
    assert page.locator("#res-power-plot").count() == 0

    page.fill("#res-kg", str(KG))
    fill_sweep(page, "0", "4", "1", unit="kn")
    page.click("#res-submit")
    err = page.locator("#res-speeds .field-error")
    err.wait_for()
    assert "greater than 0" in err.inner_text()
    assert page.locator('#res-form [data-field^="params.loading.KG_m"] .field-error').count() == 0
    assert page.locator("#res-power-plot").count() == 0
    page.screenshot(path="/tmp/hullab_resistance_errors.png", full_page=True)
    assert_no_js_errors(page, allow=("status of 422",))


def test_resistance_compare_two_hulls(page, base_url):
    """'Compare with other hulls': Model I and Model III as two cases, one R_T trace each."""
    one = demo_hull(base_url, "Model I (")
    three = demo_hull(base_url, "Model III (")
    page.goto(f"/#/hulls/{one['id']}/resistance")
    page.wait_for_selector("#res-form")
    page.fill("#res-kg", str(KG))
    fill_sweep(page, "0.6", "1.0", "0.2")
    page.select_option("#res-cmp-select", str(three["id"]))
    page.click("#res-cmp-add")
    row = page.locator(f'#res-cmp-rows .cmp-row[data-hull-id="{three["id"]}"]')
    assert float(row.locator(".cmp-value").input_value()) == pytest.approx(1.90)
    row.locator(".cmp-kg").fill(str(KG))
    page.click("#res-submit")
    wait_plots(page)
    job_id = page.evaluate("location.hash").rsplit("/", 1)[-1]
    res = httpx.get(f"{base_url}/api/v1/jobs/{job_id}", timeout=30).json()["result"]
    assert [c["label"] for c in res["cases"]] == [one["name"], three["name"]]
    traces = {t["name"]: t for t in plot_data(page, "res-power-plot")}
    for case in res["cases"]:
        assert traces[case["label"]]["y"] == pytest.approx(case["resistance_N"], rel=1e-9)
    assert page.locator("#res-table tr.group").count() == 2
    assert_no_js_errors(page)


def _num(prop: dict) -> dict:
    """The number branch of an optional property (anyOf [number, null]), else the property."""
    return next((s for s in prop.get("anyOf", []) if s.get("type") != "null"), prop)


def test_resistance_form_is_built_from_the_params_schema(page, base_url):
    """The resistance form's scalar fields come from GET /api/v1/kinds (the kind's pydantic
    contract), compared exactly: the friction-line choices are the schema's enum in its order with
    its default selected, the whisker-spray switch is off as its default; efficiency, roughness
    allowance, thrust angle, air drag and Savitsky's direct inputs take the schema's minimum and
    maximum as min/max (an exclusive bound as the bound), and the values shown are the schema's
    defaults where it has one. A propulsive efficiency above the schema's maximum (1) is stopped at
    its field with the field's label and the bound, and no job is submitted."""
    kinds = httpx.get(f"{base_url}/api/v1/kinds", timeout=30).json()["kinds"]
    props = next(k for k in kinds if k["name"] == "resistance")["params_schema"]["properties"]
    hull = demo_hull(base_url, "Model I (")
    page.goto(f"/#/hulls/{hull['id']}/resistance")
    page.wait_for_selector("#res-form")

    def bounds(sel):
        return [float(page.get_attribute(sel, a)) for a in ("min", "max")]

    def lo(prop):
        n = _num(prop)
        return n.get("minimum", n.get("exclusiveMinimum"))

    def hi(prop):
        n = _num(prop)
        return n.get("maximum", n.get("exclusiveMaximum"))

    assert page.eval_on_selector_all("#res-friction option", "els => els.map(e => e.value)") == props["friction_line"]["enum"]
    assert page.input_value("#res-friction") == props["friction_line"]["default"]
    assert page.is_checked("#res-spray") is props["whisker_spray"]["default"]
    for sel, key in (("#res-eff", "efficiency"), ("#res-dcf", "roughness_allowance")):
        assert bounds(sel) == [lo(props[key]), hi(props[key])]
        assert float(page.input_value(sel)) == props[key]["default"]
    for sel, key in (("#res-thrust-angle", "thrust_angle_deg"), ("#res-cd-air", "air_drag_coefficient"),
                     ("#res-d-deadrise", "deadrise_deg")):
        assert bounds(sel) == [lo(props[key]), hi(props[key])]
    for sel, key in (("#res-frontal", "frontal_area_m2"), ("#res-d-lcg", "lcg_m"), ("#res-d-vcg", "vcg_m"),
                     ("#res-d-beam", "chine_beam_m"), ("#res-d-length", "length_m")):
        assert float(page.get_attribute(sel, "min")) == lo(props[key])
        assert page.get_attribute(sel, "max") is None
    # A direct input takes the API's error locations of a single craft and of the first case.
    assert page.get_attribute('[data-field="params.lcg_m|params.cases.0.lcg_m"] input', "id") == "res-d-lcg"

    jobs_before = job_count(base_url)
    page.fill("#res-kg", str(KG))
    fill_sweep(page, "0.5", "1.0", "0.1")
    page.fill("#res-eff", f"{hi(props['efficiency']) + 0.5:g}")
    page.click("#res-submit")
    refused_at(page, "params.efficiency", "Propulsive efficiency η", f"≤ {hi(props['efficiency']):g}",
               "#res-form", "#res-eff")
    assert_no_job_sent(page, base_url, jobs_before, ("#res-power-plot",))
