"""The roll view (issue 5: job kinds ``roll_simulation``, ``roll_decay``, ``ince_strutt``,
``susceptibility_map``) in Chromium, on the demo "275 m containership (reconstructed)" (seed 001
Tables 1-2: L = 275 m, B = 30 m, design draft 10.3 m, KG 13.678 m, kxx = 0.38 B = 11.4 m,
published roll period 19.05 s). Each job takes a few seconds on 2 cores.

Checks, with their reference and tolerance:

* prefill: the ship card takes the hull's metadata loading condition "design" (draft 10.3 m,
  KG 13.678 m, kxx 11.4 m, sea water) exactly; the GM shown equals GET /hydrostatics' GMT at
  that draft and KG, formatted to 4 significant digits (the page's number format);
* the seed 001 preset: λ = L = 275 m, H = 0.0239 L (seed 001 Fig. 14: a = 3.28 m), head seas,
  and the speed that meets the wave at ωe = 2ωφ with ωφ = 2π/19.05 s (the hull's published
  period): U = (2ωφ - ω)/k, ω = √(gk), k = 2π/λ (deep-water dispersion and the Doppler shift
  ωe = ω - kU cos β, β = 180°) -- relative 1e-4 (the input keeps 5 digits);
* simulation (1-DOF, 300 s, dt 0.2 s): the plotted roll trace equals the job's ``roll_deg``
  exactly (==) against ``time_s`` exactly; the time axis ends at the duration, 300 s (exact),
  and so does the record (1e-9 s); the job's encounter frequency obeys the same dispersion and
  Doppler relation (relative 1e-6); the max roll shown is the job's to 3 significant digits;
* roll decay (15°, calm water, zero speed): the table's period is the job's ``decay.period_s``
  formatted to 4 significant digits, and lies within 10 % of the linear period
  2π√((I44 + A44)/(W GM)) (the nonlinear GZ lengthens the period at 15°); the plotted extremes
  are the job's ``peak_time_s``/``peak_deg`` exactly, and the decrement plot's fit line is the
  job's ``decay.fit`` curve exactly (the dashboard computes no damping ratio itself);
* Ince-Strutt (61 × 31 grid, ζ = 0.05, the ship on the simulation's wave): the heat map has
  the result's n_eps × n_delta cells and its values are the job's ``unstable`` exactly; at
  ε = 0 every cell is stable (no parametric excitation) and the cell nearest δ = 1/4 at the
  largest ε (1.0 >> c = 2ζ√δ = 0.05) is unstable -- the first Mathieu tongue (Nayfeh & Mook
  1979 §5.2); the ship's marker sits at the job's (δ, ε) exactly;
* susceptibility map (2 speeds × 2 wave lengths × 1 height): the heat map is speeds × waves and
  equals the job's ``roll_amplitude_deg`` for that height exactly;
* a reload of the URL (the Ince-Strutt job) shows that chart again and, from localStorage, the
  simulation and decay results of this session;
* bad input: kxx cleared -> the API's "params.loading.kxx_m" message under the kxx input (with
  aria-invalid) and no plot; no JavaScript errors anywhere (422 responses excepted there).
"""

from __future__ import annotations

import math

import httpx
import pytest

from .conftest import fmt, assert_no_js_errors, field_error, fill_form, job_count, open_from_hull_page

pytestmark = pytest.mark.browser

G = 9.80665
L = 275.0
NAME = "275 m containership (reconstructed)"


def demo_hull(base_url: str, name: str) -> dict:
    hulls = httpx.get(f"{base_url}/api/v1/hulls", timeout=30).json()["hulls"]
    return next(h for h in hulls if h["source"] == "library:demo" and h["name"] == name)


def plot_data(page, plot_id: str) -> list[dict]:
    return page.evaluate(
        f"document.getElementById('{plot_id}').data.map(t => ({{name: t.name, type: t.type, x: t.x ? Array.from(t.x) : null, "
        f"y: t.y ? Array.from(t.y) : null, z: t.z ? t.z.map(r => Array.from(r)) : null}}))"
    )


def trace(page, plot_id: str, name: str) -> dict:
    return next(t for t in plot_data(page, plot_id) if t["name"] == name)


def job_of(page, base_url: str) -> dict:
    job_id = page.evaluate("location.hash").rsplit("/", 1)[-1]
    return httpx.get(f"{base_url}/api/v1/jobs/{job_id}", timeout=30).json()


def head_sea_encounter(lam: float, speed: float) -> tuple[float, float, float]:
    k = 2 * math.pi / lam
    w = math.sqrt(G * k)
    return k, w, w + k * speed  # beta = 180 deg: cos beta = -1


def test_roll_view_simulation_decay_chart_map(page, base_url):
    hull = demo_hull(base_url, NAME)
    open_from_hull_page(page, hull["id"], "tab-roll", "rl-sim-form")

    # Ship card from the metadata loading condition "design".
    cond = hull["metadata"]["loading_conditions"][0]
    assert cond["name"] == "design"
    assert page.input_value("#rl-preset") == "0"
    assert float(page.input_value("#rl-draft")) == cond["draft_m"] == 10.3
    assert float(page.input_value("#rl-kg")) == cond["KG_m"] == 13.678
    assert float(page.input_value("#rl-kxx")) == pytest.approx(cond["kxx_m"], rel=1e-6)
    assert page.input_value("#rl-water") == "sea"
    page.wait_for_selector("#rl-gm-value")
    hs = httpx.get(f"{base_url}/api/v1/hulls/{hull['id']}/hydrostatics",
                   params={"draft_m": 10.3, "KG_m": 13.678, "water": "sea"}, timeout=30).json()
    hs = hs.get("hydrostatics", hs)
    assert page.inner_text("#rl-gm-value") == fmt(hs["gmt_m"])

    # ---- the seed 001 preset, then a short 1-DOF simulation.
    page.click("#rl-sim-preset-seed001")
    # the tuned speed comes from the API (GET /waves/regular): wait for the note that says how
    page.wait_for_function("() => document.getElementById('rl-sim-preset-note').textContent.length > 0")
    assert page.input_value("#rl-sim-wave-type") == "regular"
    assert float(page.input_value("#rl-sim-wave-len")) == L
    assert float(page.input_value("#rl-sim-wave-h")) == pytest.approx(0.0239 * L, rel=2e-3)
    assert float(page.input_value("#rl-sim-heading")) == 180
    omega_phi = 2 * math.pi / 19.05
    k, w, _ = head_sea_encounter(L, 0.0)
    u_expected = (2 * omega_phi - w) / k
    unit = page.input_value("#rl-sim-speed-unit")
    shown = float(page.input_value("#rl-sim-speed")) * (1852 / 3600 if unit == "kn" else 1.0)
    assert shown == pytest.approx(u_expected, rel=1e-4)
    # A lower wave than the preset's 6.6 m, so that the 300 s record builds up without capsizing
    # (a capsize ends the record early, which the time-axis checks below would mistake).
    fill_form(page, {"#rl-sim-wave-h": "2.0", "#rl-sim-duration": "300", "#rl-sim-dt": "0.2"})
    page.click("#rl-sim-submit")
    page.wait_for_selector("#rl-sim-progress:not([hidden])")
    page.wait_for_selector('#rl-sim-plot[data-ready="1"]', timeout=90_000)
    assert page.get_attribute("#rl-sim-progress", "data-status") == "succeeded"
    job = job_of(page, base_url)
    assert job["kind"] == "roll_simulation"
    p, res = job["params"], job["result"]
    assert p["model"] == "1dof" and p["duration_s"] == 300 and p["dt_s"] == 0.2
    assert p["speed_mps"] == pytest.approx(u_expected, rel=1e-4)
    roll = trace(page, "rl-sim-plot", "roll φ")
    assert roll["y"] == res["roll_deg"]
    assert roll["x"] == res["time_s"]
    assert res["time_s"][-1] == pytest.approx(300.0, abs=1e-9)
    layout = page.evaluate("document.getElementById('rl-sim-plot').layout")
    assert layout["xaxis"]["range"][1] == 300
    assert "[s]" in layout["xaxis"]["title"]["text"] and "[deg]" in layout["yaxis"]["title"]["text"]
    _, _, we = head_sea_encounter(L, p["speed_mps"])
    assert res["encounter"]["omega_e_radps"] == pytest.approx(we, rel=1e-6)
    assert page.inner_text("#rl-sim-max .v").split()[0] == fmt(res["max_roll_deg"], 3)
    assert page.locator("#rl-sim-op tr[data-key='unstable'] .badge").count() == 1

    # ---- roll decay from 15 deg.
    page.click("#rl-decay-submit")
    page.wait_for_selector('#rl-decay-plot[data-ready="1"]', timeout=90_000)
    job = job_of(page, base_url)
    assert job["kind"] == "roll_decay"
    d = job["result"]["decay"]
    assert page.inner_text('#rl-decay-table tr[data-key="period_s"] td.num') == fmt(d["period_s"])
    assert page.inner_text('#rl-decay-table tr[data-key="linear_period_s"] td.num') == fmt(d["linear_period_s"])
    assert d["period_s"] == pytest.approx(d["linear_period_s"], rel=0.10)
    peaks = trace(page, "rl-decay-plot", "extremes")
    assert peaks["x"] == d["peak_time_s"] and peaks["y"] == d["peak_deg"]
    page.wait_for_selector('#rl-decay-zeta-plot[data-ready="1"]')
    fit_line = trace(page, "rl-decay-zeta-plot", "fit d = aφm + bφm²")  # the API's curve of the fitted law, exactly
    assert fit_line["x"] == d["fit"]["mean_amplitude_deg"] and len(fit_line["x"]) > 10

    # ---- Ince-Strutt chart with the ship on the simulation card's wave.
    page.select_option("#rl-is-damping", "zeta")
    page.fill("#rl-is-zeta", "0.05")
    page.fill("#rl-is-nd", "61")
    page.fill("#rl-is-ne", "31")
    assert page.is_checked("#rl-is-ship-on") and page.input_value("#rl-is-ship-src") == "sim"
    page.click("#rl-is-submit")
    page.wait_for_selector('#rl-is-plot[data-ready="1"]', timeout=90_000)
    job = job_of(page, base_url)
    assert job["kind"] == "ince_strutt"
    res = job["result"]
    assert job["params"]["ship"]["wave_length_m"] == L
    assert job["params"]["ship"]["speed_mps"] == pytest.approx(u_expected, rel=1e-4)
    heat = next(t for t in plot_data(page, "rl-is-plot") if t["type"] == "heatmap")
    assert len(res["eps"]) == 31 and len(res["delta"]) == 61
    assert len(heat["z"]) == len(res["eps"]) and all(len(r) == len(res["delta"]) for r in heat["z"])
    assert heat["z"] == [[1 if v else 0 for v in row] for row in res["unstable"]]
    assert not any(res["unstable"][0]), "at eps = 0 nothing is unstable"
    j = min(range(len(res["delta"])), key=lambda i: abs(res["delta"][i] - 0.25))
    assert res["unstable"][-1][j], "first tongue at delta = 1/4"
    op = res["operating_point"]
    ship = next(t for t in plot_data(page, "rl-is-plot") if (t["name"] or "").startswith("ship"))
    assert ship["x"] == [op["delta"]] and ship["y"] == [op["eps"]]

    # ---- a small susceptibility map.
    page.select_option("#rl-sm-speed-unit", "kn")
    page.fill("#rl-sm-speeds", "10, 16")
    page.fill("#rl-sm-heights", "6.6")
    page.fill("#rl-sm-x", "0.9, 1.1")
    page.click("#rl-sm-submit")
    page.wait_for_selector('#rl-sm-map-plot[data-ready="1"]', timeout=90_000)
    page.wait_for_selector('#rl-sm-height-plot[data-ready="1"]')
    smjob = job_of(page, base_url)
    assert smjob["kind"] == "susceptibility_map"
    sm = smjob["result"]
    heat = next(t for t in plot_data(page, "rl-sm-map-plot") if t["type"] == "heatmap")
    assert heat["z"] == sm["roll_amplitude_deg"][0]
    assert heat["x"] == sm["x_values"] == [0.9, 1.1]
    assert heat["y"] == pytest.approx([10, 16], rel=1e-9)
    page.screenshot(path="/tmp/hullab_roll_view.png", full_page=True)

    # ---- reload: the map from the URL, the others from this session's localStorage.
    page.reload()
    for pid in ("rl-sm-map-plot", "rl-sim-plot", "rl-decay-plot", "rl-is-plot"):
        page.wait_for_selector(f'#{pid}[data-ready="1"]', timeout=60_000)
    assert page.input_value("#rl-sm-speeds") == "10, 16"
    assert trace(page, "rl-sim-plot", "roll φ")["x"][-1] == pytest.approx(300.0)
    assert_no_js_errors(page)


def test_roll_view_missing_kxx_next_to_field(page, base_url):
    """kxx cleared: the API's params.loading.kxx_m message under the kxx input, no plot."""
    hull = demo_hull(base_url, NAME)
    page.goto(f"/#/hulls/{hull['id']}/roll")
    page.wait_for_selector("#rl-sim-form")
    page.fill("#rl-kxx", "")
    page.click("#rl-sim-submit")
    err = page.locator('#rl-ship [data-field^="params.loading.kxx_m"] .field-error')
    err.wait_for()
    text = err.inner_text()
    assert "params.loading.kxx_m" in text and "roll radius of gyration" in text
    assert page.get_attribute("#rl-kxx", "aria-invalid") == "true"
    assert page.locator("#rl-sim-plot").count() == 0
    assert page.is_hidden("#rl-sim-progress")
    # The rule-of-thumb button fills 0.38 B and clears the message.
    page.click("#rl-kxx-typical")
    assert float(page.input_value("#rl-kxx")) == pytest.approx(0.38 * 30.0)
    assert page.locator('#rl-ship [data-field^="params.loading.kxx_m"] .field-error').count() == 0
    # The same missing kxx on another analysis lands in the same place.
    page.fill("#rl-kxx", "")
    page.click("#rl-decay-submit")
    err.wait_for()
    assert "roll radius of gyration" in err.inner_text()
    assert page.locator("#rl-decay-plot").count() == 0
    assert_no_js_errors(page, allow=("status of 422",))


def test_roll_view_sgisc_rows(page, base_url):
    """IMO SGISC parametric roll with the second check skipped (fast): one table row per
    criterion of the job's ``rows``, value and limit formatted to 4 significant digits, the
    pass/fail badge from ``pass``; Level 1's value is dGM1/GM of its own numbers (1e-9); the
    verdict banner names the job's verdict."""
    hull = demo_hull(base_url, NAME)
    page.goto(f"/#/hulls/{hull['id']}/roll")
    page.wait_for_selector("#rl-sg-form")
    page.select_option("#rl-sg-c2", "skip")
    page.click("#rl-sg-submit")
    page.wait_for_selector("#rl-sg-verdict", timeout=90_000)
    job = job_of(page, base_url)
    assert job["kind"] == "sgisc_parametric_roll" and job["params"]["c2"] == "skip"
    res = job["result"]
    rows = page.locator("#rl-sg-table tbody tr")
    assert rows.count() == len(res["rows"]) >= 1
    for i, r in enumerate(res["rows"]):
        cells = rows.nth(i).locator("td")
        if isinstance(r["value"], (int, float)):
            assert cells.nth(1).inner_text() == fmt(r["value"])
        if isinstance(r["limit"], (int, float)):
            assert cells.nth(2).inner_text() == fmt(r["limit"])
        want = {True: "pass", False: "fail", None: "n/a"}[r["pass"]]
        assert cells.nth(4).inner_text().strip() == want
    l1 = res["level1"]
    assert l1["delta_gm1_over_gm"] == pytest.approx(l1["delta_gm1_m"] / l1["gm_m"], rel=1e-9)
    assert res["verdict"] in page.inner_text("#rl-sg-verdict")
    assert_no_js_errors(page)


def test_sgisc_form_is_built_from_the_params_schema(page, base_url):
    """The SGISC card's fields come from GET /api/v1/kinds (the kind's pydantic contract), not
    from numbers written in the view: the C2 choices are the schema's enum in its order, the
    default choice is the schema's default, the bilge-keel input's minimum and value are the
    schema's minimum and default (exact), the roll period's minimum is its exclusive minimum.
    A value the schema refuses (roll period 0 s: exclusiveMinimum 0) is stopped at its field
    with the field's label and the bound, and no job is submitted."""
    kinds = httpx.get(f"{base_url}/api/v1/kinds", timeout=30).json()["kinds"]
    schema = next(k for k in kinds if k["name"] == "sgisc_parametric_roll")["params_schema"]["properties"]
    hull = demo_hull(base_url, NAME)
    page.goto(f"/#/hulls/{hull['id']}/roll")
    page.wait_for_selector("#rl-sg-form")
    options = page.eval_on_selector_all("#rl-sg-c2 option", "els => els.map(e => e.value)")
    assert options == schema["c2"]["enum"]
    assert page.input_value("#rl-sg-c2") == schema["c2"]["default"]
    bk = schema["bilge_keel_area_m2"]
    assert float(page.get_attribute("#rl-sg-bk", "min")) == bk["minimum"]
    assert float(page.input_value("#rl-sg-bk")) == bk["default"]
    tphi = next(s for s in schema["roll_period_s"]["anyOf"] if s.get("type") == "number")
    assert float(page.get_attribute("#rl-sg-tphi", "min")) == tphi["exclusiveMinimum"]
    assert page.is_checked("#rl-sg-sharp") is schema["sharp_bilge"]["default"]
    jobs_before = job_count(base_url)
    page.fill("#rl-sg-tphi", "0")
    page.click("#rl-sg-submit")
    field_error(page, "params.roll_period_s", "Roll period", "> 0")
    assert page.get_attribute("#rl-sg-tphi", "aria-invalid") == "true"
    page.wait_for_timeout(300)
    assert job_count(base_url) == jobs_before
    assert_no_js_errors(page)


def test_roll_view_sgisc_all_modes_table(page, base_url):
    """IMO SGISC, every failure mode (kind ``sgisc``) on the containership with C2 skipped and the
    dead ship windage given (A 6000 m^2, Z 15 m; fast): the job's params carry them; one table row
    per ``rows`` entry with the mode, the level, value and limit formatted to 4 significant digits
    (the page's format) and the result badge from ``verdict`` (pass / fail / not evaluated); each
    row shows one status badge per constant it used, the badge word the API's ``badge`` and its
    tooltip the constant's id, status tag and source exactly as in ``constants``; the modes table
    has one line per mode with its verdict; excessive acceleration (no inputs) reads "not
    evaluated"; the verdict banner names the overall verdict; the constants table lists every
    constant; no JavaScript error."""
    hull = demo_hull(base_url, NAME)
    page.goto(f"/#/hulls/{hull['id']}/roll")
    page.wait_for_selector("#rl-sga-form")
    page.select_option("#rl-sga-c2", "skip")
    page.click("#rl-sga-form details:nth-of-type(1) summary")
    fill_form(page, {"#rl-sga-wind-a": 6000, "#rl-sga-wind-z": 15})
    page.click("#rl-sga-submit")
    page.wait_for_selector("#rl-sga-verdict", timeout=90_000)
    job = job_of(page, base_url)
    assert job["kind"] == "sgisc" and job["params"]["c2"] == "skip"
    ds = job["params"]["dead_ship"]
    assert (ds["windage_area_m2"], ds["windage_lever_m"]) == (6000, 15)
    res = job["result"]
    sources = {c["id"]: c["source"] for c in res["constants"]}
    rows = page.locator("#rl-sga-table tbody tr")
    assert rows.count() == len(res["rows"]) >= 5
    titles = {"dead_ship": "Dead ship", "excessive_acceleration": "Excessive acceleration",
              "pure_loss": "Pure loss of stability", "parametric_roll": "Parametric rolling",
              "surf_riding": "Surf-riding / broaching"}
    for i, r in enumerate(res["rows"]):
        cells = rows.nth(i).locator("td")
        assert cells.nth(0).inner_text() == titles[r["mode"]] and cells.nth(1).inner_text() == str(r["level"])
        if isinstance(r["value"], (int, float)):
            assert cells.nth(3).inner_text() == fmt(r["value"])
        if isinstance(r["limit"], (int, float)):
            assert cells.nth(4).inner_text() == fmt(r["limit"])
        want = {"pass": "pass", "fail": "fail", "not_evaluated": "not evaluated"}[r["verdict"]]
        assert cells.nth(6).inner_text().strip() == want
        badges = cells.nth(7).locator(".badge")
        assert badges.count() == len(r["constants"])
        for j, c in enumerate(r["constants"]):
            b = badges.nth(j)
            assert b.inner_text().strip() == c["badge"]
            tip = f"{c['id']}: {c['status']}" + (f" — {sources[c['id']]}" if sources.get(c["id"]) else "")
            assert b.get_attribute("title") == tip
    modes = page.locator("#rl-sga-modes-table tbody tr")
    assert modes.count() == len(res["modes"]) == 5
    ea = page.locator('#rl-sga-modes-table tr[data-mode="excessive_acceleration"] td').nth(3)
    assert ea.inner_text().strip() == "not evaluated"
    ds_rows = [r for r in res["rows"] if r["mode"] == "dead_ship"]
    assert ds_rows and all(r["verdict"] in ("pass", "fail") for r in ds_rows)
    banner = page.inner_text("#rl-sga-verdict")
    assert {"pass": "pass", "fail": "fail", "not_evaluated": "not evaluated"}[res["verdict"]] in banner
    assert page.locator("#rl-sga-constants tbody tr").count() == len(res["constants"])
    assert_no_js_errors(page)


def _js_num(v) -> str:
    """A JSON number as the page prints it (JavaScript's String(n)): 1 -> "1", 0.5 -> "0.5"."""
    return str(int(v)) if float(v).is_integer() else repr(float(v))


def _num(prop: dict) -> dict:
    """The number branch of an optional property (anyOf [number, null]), else the property."""
    return next((s for s in prop.get("anyOf", []) if s.get("type") != "null"), prop)


def test_roll_forms_are_built_from_the_params_schema(page, base_url):
    """The simulation, decay, Ince-Strutt and susceptibility cards' scalar fields come from GET
    /api/v1/kinds (each kind's pydantic contract), not from numbers written in the views, compared
    exactly: the model and wave-axis choices are the schema's enum in its order with its default
    selected; each checked input's min/max are the schema's minimum/maximum (an exclusive minimum
    as min); the value shown is the schema's default where the view keeps it; a nested wave field
    (``wave.gamma``, ``wave.seed``) takes the bounds of ``$defs/WaveSpec`` reached through
    ``properties.wave.$ref``. A value the schema refuses is stopped at its field with the field's
    label and the bound (one per card; a regular/JONSWAP wave's own required value is "required"),
    and no job is submitted."""
    kinds = httpx.get(f"{base_url}/api/v1/kinds", timeout=30).json()["kinds"]
    schemas = {k["name"]: k["params_schema"] for k in kinds}
    sim, dec = schemas["roll_simulation"], schemas["roll_decay"]
    ist, sm = schemas["ince_strutt"]["properties"], schemas["susceptibility_map"]["properties"]
    wave = sim["$defs"][sim["properties"]["wave"]["$ref"].rsplit("/", 1)[-1]]["properties"]
    sim, dec = sim["properties"], dec["properties"]
    hull = demo_hull(base_url, NAME)
    page.goto(f"/#/hulls/{hull['id']}/roll")
    for form in ("rl-sim-form", "rl-decay-form", "rl-is-form", "rl-sm-form"):
        page.wait_for_selector(f"#{form}")

    def options(sel):
        return page.eval_on_selector_all(f"{sel} option", "els => els.map(e => e.value)")

    def bounds(sel):
        return [float(page.get_attribute(sel, a)) for a in ("min", "max")]

    # ---- the contract's choices, bounds and defaults
    choices = (("#rl-sim-model", sim["model"]), ("#rl-decay-model", dec["model"]), ("#rl-sm-xaxis", sm["x_axis"]))
    for sel, prop in choices:
        assert options(sel) == prop["enum"]
        assert page.input_value(sel) == prop["default"]
    assert page.is_hidden("#rl-sim-radiation")
    assert options("#rl-sim-radiation") == sim["radiation"]["enum"]
    assert bounds("#rl-sim-heading") == [sim["heading_deg"]["minimum"], sim["heading_deg"]["maximum"]]
    assert bounds("#rl-sim-phi0") == [sim["initial_roll_deg"]["minimum"], sim["initial_roll_deg"]["maximum"]]
    assert float(page.input_value("#rl-sim-phi0")) == sim["initial_roll_deg"]["default"]
    assert bounds("#rl-sim-dt") == [sim["dt_s"]["exclusiveMinimum"], sim["dt_s"]["maximum"]]
    assert bounds("#rl-sim-gamma") == [wave["gamma"]["minimum"], wave["gamma"]["maximum"]]
    assert float(page.input_value("#rl-sim-gamma")) == wave["gamma"]["default"]
    assert float(page.get_attribute("#rl-sim-seed", "min")) == wave["seed"]["minimum"]
    assert page.get_attribute("#rl-sim-seed", "step") == "1"
    assert int(page.input_value("#rl-sim-seed")) == wave["seed"]["default"]
    assert float(page.get_attribute("#rl-sim-wave-len", "min")) == _num(wave["length_m"])["exclusiveMinimum"]
    assert bounds("#rl-decay-phi0") == [dec["initial_roll_deg"]["minimum"], dec["initial_roll_deg"]["maximum"]]
    assert float(page.input_value("#rl-decay-phi0")) == dec["initial_roll_deg"]["default"]
    dur = _num(dec["duration_s"])
    assert bounds("#rl-decay-duration") == [dur["exclusiveMinimum"], dur["maximum"]]
    assert page.input_value("#rl-decay-duration") == ""  # optional: the job's 15 Tφ
    assert page.get_attribute("#rl-decay-duration", "placeholder") == "15 Tφ"
    for sel, key in (("#rl-is-nd", "n_delta"), ("#rl-is-ne", "n_eps"), ("#rl-is-dmin", "delta_min")):
        assert bounds(sel) == [ist[key]["minimum"], ist[key]["maximum"]]
        assert float(page.input_value(sel)) == ist[key]["default"]
    assert bounds("#rl-is-dmax") == [ist["delta_max"]["exclusiveMinimum"], ist["delta_max"]["maximum"]]
    assert bounds("#rl-is-zeta") == [_num(ist["zeta"])["minimum"], _num(ist["zeta"])["maximum"]]
    assert page.get_attribute("#rl-is-nd", "step") == "1"
    assert bounds("#rl-sm-heel-step") == [sm["heel_step_deg"]["minimum"], sm["heel_step_deg"]["maximum"]]
    assert float(page.input_value("#rl-sm-heel-step")) == sm["heel_step_deg"]["default"]
    assert bounds("#rl-sm-phi0") == [sm["initial_roll_deg"]["exclusiveMinimum"], sm["initial_roll_deg"]["maximum"]]
    assert bounds("#rl-sm-heading") == [sm["heading_deg"]["minimum"], sm["heading_deg"]["maximum"]]

    # ---- values the schema refuses: stopped at their fields, no job sent
    jobs_before = job_count(base_url)

    def refused(form, field, label, why, sel):
        field_error(page, field, label, why, form=f"#{form}")
        assert page.get_attribute(sel, "aria-invalid") == "true"

    page.select_option("#rl-sim-wave-type", "jonswap")
    page.fill("#rl-sim-gamma", "0.5")
    page.fill("#rl-sim-hs", "")
    page.fill("#rl-sim-duration", "0")
    page.click("#rl-sim-submit")
    lo = _js_num(wave["gamma"]["minimum"])
    refused("rl-sim-form", "params.wave.gamma", "γ peak enhancement", f"≥ {lo}", "#rl-sim-gamma")
    refused("rl-sim-form", "params.wave.Hs_m", "Hs significant height", "required", "#rl-sim-hs")
    lo = _js_num(sim["duration_s"]["exclusiveMinimum"])
    refused("rl-sim-form", "params.duration_s", "Duration", f"> {lo} s", "#rl-sim-duration")

    one_per_card = (  # (card, input, value, parameter, label, the bound as the message states it)
        ("rl-decay", "#rl-decay-phi0", "0.1", "initial_roll_deg", "Initial heel",
         f"≥ {_js_num(dec['initial_roll_deg']['minimum'])} deg"),
        ("rl-is", "#rl-is-nd", str(ist["n_delta"]["maximum"] + 1), "n_delta", "δ points",
         f"≤ {_js_num(ist['n_delta']['maximum'])}"),
        ("rl-sm", "#rl-sm-heel-step", "6", "heel_step_deg", "Heel step of the GZ tables",
         f"≤ {_js_num(sm['heel_step_deg']['maximum'])} deg"),
    )
    for card, sel, value, key, label, why in one_per_card:
        page.fill(sel, value)
        page.click(f"#{card}-submit")
        refused(f"{card}-form", f"params.{key}", label, why, sel)

    page.wait_for_timeout(300)
    assert job_count(base_url) == jobs_before
    for p in ("rl-sim", "rl-decay", "rl-is", "rl-sm"):
        assert page.is_hidden(f"#{p}-progress")
    assert_no_js_errors(page)
