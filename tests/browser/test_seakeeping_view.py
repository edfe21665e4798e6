"""The seakeeping view (job kinds ``rao`` and ``msi``) in Chromium, on the demo "Wigley 4 m"
(L = 4 m, B = 0.4 m, T = 0.25 m; its metadata loading "design": KG 0.15 m in fresh water).

RAOs: head seas (180°) at two Froude numbers Fn = 0.1, 0.2 on the at-rest waterline length
(V = Fn·√(g·4 m) = 0.626, 1.253 m/s), the form's default wave frequencies ω = 0.5…5 √(g/L)
(0.783…7.83 rad/s, λ/L = 25…0.25), strip theory. Checks and tolerances:

* the plotted heave is the job's ``heave`` exactly (relative 1e-9), finite at every frequency;
* long-wave limit: a ship in waves much longer than itself follows the surface, heave/ζa -> 1 as
  ω -> 0 (Salvesen, Tuck & Faltinsen 1970; Journée & Massie, Offshore Hydromechanics §6.3.2) --
  at the lowest frequency (λ/L = 25) within 5 % for both speeds;
* the speeds sent follow from the Froude numbers within 1e-6 m/s;
* the λ/L axis shows wave_length_m / L exactly (relative 1e-9); the heave CSV has one row per
  (speed, frequency).

MSI: the form's default sea is the API's, scaled to the hull (JONSWAP with peak wave length L,
Tp = sqrt(2 pi L / g), and Hs = L/38, 1e-3 relative); the seed 002 preset (Hs 0.1 m, Tp 9.967 s)
stays on offer; the test then sets Tp = 2 s (peak wave length g·Tp²/2π = 6.2 m = 1.56 L, where the hull responds), Fn 0.2,
head seas, the default points "near CG" (x = LCB = 2.0 m) and "bow" (x = 0.9 L = 3.6 m) on deck
(z = D = 0.4 m), exposure 2 h and the default deck grid. Checks: the table shows an MSI % for
both points equal to the job's ``msi_percent``; the bow's RMS vertical acceleration exceeds the
CG point's (pitch adds x·θ at the bow; near G only heave is left); the wave spectrum drawn is the
job's (relative 1e-9); the heat map has the grid's ny × nx cells.
Bad inputs: kyy cleared -> the API's "params.loading.kyy_m" message under the kyy input and no
plot; a deck point's x cleared -> the message under that cell. No page errors.
Forms from the contracts: the RAO and MSI scalar fields' choices, bounds and defaults equal GET
/api/v1/kinds' params schemas of ``rao`` and ``msi`` exactly; one value beyond a bound per kind is
refused at its field.
"""

from __future__ import annotations

import math
from pathlib import Path

import httpx
import pytest

from .conftest import open_from_hull_page, assert_no_js_errors, field_error, job_count, refused_at, assert_no_job_sent

pytestmark = pytest.mark.browser

G = 9.80665
L = 4.0
FROUDE = [0.1, 0.2]


def demo_hull(base_url: str, name: str) -> dict:
    hulls = httpx.get(f"{base_url}/api/v1/hulls", timeout=30).json()["hulls"]
    return next(h for h in hulls if h["source"] == "library:demo" and h["name"] == name)


def plot_data(page, plot_id: str) -> list[dict]:
    return page.evaluate(
        f"document.getElementById('{plot_id}').data.map(t => ({{name: t.name, type: t.type, x: Array.from(t.x || []), "
        f"y: Array.from(t.y || []), z: t.z ? t.z.map(r => Array.from(r)) : null}}))"
    )


def job_of(page, base_url: str) -> dict:
    job_id = page.evaluate("location.hash").rsplit("/", 1)[-1]
    return httpx.get(f"{base_url}/api/v1/jobs/{job_id}", timeout=30).json()


def finite(values) -> bool:
    return all(isinstance(v, (int, float)) and math.isfinite(v) for v in values)


def test_seakeeping_raos_and_msi_on_demo_wigley(page, base_url):
    hull = demo_hull(base_url, "Wigley 4 m")
    open_from_hull_page(page, hull["id"], "tab-seakeeping", "sk-form")

    # Prefilled from the hull's metadata loading condition.
    cond = hull["metadata"]["loading_conditions"][0]
    assert float(page.input_value("#sk-draft")) == pytest.approx(0.25)
    assert float(page.input_value("#sk-kg")) == pytest.approx(0.15)
    assert page.input_value("#sk-water") == "fresh"
    for key, sel, rule in (("kxx_m", "#sk-kxx", "#sk-kxx-typical"), ("kyy_m", "#sk-kyy", "#sk-kyy-typical")):
        if isinstance(cond.get(key), (int, float)):
            assert float(page.input_value(sel)) == pytest.approx(cond[key])
        else:
            assert page.input_value(sel) == ""
            page.click(rule)  # rule of thumb 0.35 B / 0.25 L
    kyy = float(page.input_value("#sk-kyy"))

    # ---- RAOs: head seas, two Froude numbers.
    for deg in (135, 90):
        page.uncheck(f"#sk-hd-{deg}")
    assert page.is_checked("#sk-hd-180")
    page.select_option("#sk-speed-unit", "fr")
    page.fill("#sk-speeds", "0.1, 0.2")
    assert page.inner_text("#sk-speeds-hint").startswith("2 speeds")
    page.click("#sk-rao-submit")
    page.wait_for_selector("#sk-rao-progress:not([hidden])")
    for pid in ("sk-heave-plot", "sk-pitch-plot", "sk-roll-plot"):
        page.wait_for_selector(f'#{pid}[data-ready="1"]', timeout=120_000)
    assert page.get_attribute("#sk-rao-progress", "data-status") == "succeeded"
    job = job_of(page, base_url)
    assert job["kind"] == "rao"
    params, res = job["params"], job["result"]
    assert params["headings_deg"] == [180]
    assert params["speeds_mps"] == pytest.approx([f * math.sqrt(G * L) for f in FROUDE], abs=1e-6)
    assert params["loading"]["kyy_m"] == pytest.approx(kyy)
    omega = res["omega_radps"]
    assert omega[0] == pytest.approx(0.5 * math.sqrt(G / L), rel=2e-3)

    heave = [t for t in plot_data(page, "sk-heave-plot") if t["name"] and "°" in t["name"]]
    assert len(heave) == 2 and all(t["name"].startswith("180°") for t in heave)
    by_speed = {r["speed_mps"]: r for r in res["responses"]}
    for trace, u in zip(heave, sorted(by_speed)):
        r = by_speed[u]
        assert trace["x"] == pytest.approx(omega, rel=1e-9)
        assert len(trace["y"]) == len(omega) and finite(trace["y"])
        assert trace["y"] == pytest.approx(r["heave"], rel=1e-9)
        assert trace["y"][0] == pytest.approx(1.0, rel=0.05), f"long-wave limit at {u} m/s"
    layout = page.evaluate("document.getElementById('sk-heave-plot').layout")
    assert "[rad/s]" in layout["xaxis"]["title"]["text"] and "[m/m]" in layout["yaxis"]["title"]["text"]

    with page.expect_download() as dl:
        page.click('button.csv-btn[data-plot="sk-heave-plot"]')
    lines = Path(dl.value.path()).read_text().strip().splitlines()
    assert lines[0].startswith("speed_mps,froude_number,heading_deg,omega_radps") and len(lines) == 1 + 2 * len(omega)

    page.select_option("#sk-rao-x", "lambda")
    page.wait_for_function("() => document.getElementById('sk-heave-plot').layout.xaxis.title.text.includes('λ/L')")
    lam = next(t for t in plot_data(page, "sk-heave-plot") if t["name"] and "°" in t["name"])
    assert lam["x"] == pytest.approx([w / L for w in res["wave_length_m"]], rel=1e-9)
    page.screenshot(path="/tmp/hullab_seakeeping_rao.png", full_page=True)

    # ---- MSI: the sea scaled to the hull by default, seed 002's on offer, then Tp 2 s; two deck
    # points and the grid.
    page.click("#sk-mode-msi")
    assert page.input_value("#sk-sea-preset") == "hull"
    assert page.input_value("#sk-spectrum") == "jonswap"
    hull_len = page.evaluate("fetch(location.pathname.replace(/\\/$/, '') + '/api/v1/hulls/' + location.hash.split('/')[2])"
                             ".then(r => r.json()).then(b => b.particulars.length_m)")
    assert float(page.input_value("#sk-hs")) == pytest.approx(hull_len / 38, rel=2e-3)
    assert float(page.input_value("#sk-tp")) == pytest.approx(math.sqrt(2 * math.pi * hull_len / 9.80665), rel=1e-3)
    page.select_option("#sk-sea-preset", "seed002")
    assert float(page.input_value("#sk-hs")) == pytest.approx(0.1)
    assert float(page.input_value("#sk-tp")) == pytest.approx(9.967)
    page.fill("#sk-tp", "2")
    page.select_option("#sk-msi-speed-unit", "fr")
    page.fill("#sk-msi-speed", "0.2")
    page.fill("#sk-msi-heading", "180")
    assert page.locator("#sk-points tr.pt-row").count() == 2
    page.click("#sk-msi-submit")
    for pid in ("sk-spectrum-plot", "sk-msi-curves-plot", "sk-msi-map-plot"):
        page.wait_for_selector(f'#{pid}[data-ready="1"]', timeout=120_000)
    job = job_of(page, base_url)
    assert job["kind"] == "msi"
    res = job["result"]
    pts = {p["label"]: p for p in res["points"]}
    assert set(pts) == {"near CG", "bow"}
    rows = page.locator("#sk-msi-table tbody tr")
    assert rows.count() == 2
    for label, p in pts.items():
        row = page.locator(f'#sk-msi-table tbody tr[data-label="{label}"]')
        cell = row.locator("td.msi").inner_text().strip()
        assert cell and cell != "—", f"no MSI % shown for {label}"
        assert float(row.get_attribute("data-msi")) == pytest.approx(p["msi_percent"], rel=1e-9)
        assert math.isfinite(p["msi_percent"]) and p["msi_percent"] >= 0
    bow, cg = pts["bow"], pts["near CG"]
    assert bow["rms_vertical_acceleration_mps2"] > cg["rms_vertical_acceleration_mps2"] > 0
    shown = {lbl: float(page.locator(f'#sk-msi-table tbody tr[data-label="{lbl}"]').get_attribute("data-rms")) for lbl in pts}
    assert shown["bow"] > shown["near CG"]

    spec = {t["name"]: t for t in plot_data(page, "sk-spectrum-plot")}
    assert spec["wave spectrum S_ζ(ω)"]["y"] == pytest.approx(res["wave_spectrum_m2s"], rel=1e-9)
    curves = {t["name"]: t for t in plot_data(page, "sk-msi-curves-plot")}
    assert any(n.startswith("ISO 2631-3 10 % MSI boundary") for n in curves)
    assert "bow" in curves and "near CG" in curves
    heat = next(t for t in plot_data(page, "sk-msi-map-plot") if t["type"] == "heatmap")
    grid = res["grid"]
    assert len(heat["z"]) == len(grid["y"]) and all(len(r) == len(grid["x"]) for r in heat["z"])
    page.screenshot(path="/tmp/hullab_seakeeping_msi.png", full_page=True)

    # Reload the MSI job's URL: the MSI form and result come back.
    page.reload()
    page.wait_for_selector('#sk-msi-curves-plot[data-ready="1"]', timeout=60_000)
    assert page.is_visible("#sk-msi-set") and not page.is_visible("#sk-rao-set")
    assert float(page.input_value("#sk-tp")) == pytest.approx(2.0)
    assert page.locator("#sk-msi-table tbody tr").count() == 2
    assert_no_js_errors(page)


def test_seakeeping_bad_inputs_next_to_fields(page, base_url):
    """kyy missing: the API's error under the kyy input. A deck point without x: under that cell."""
    hull = demo_hull(base_url, "Wigley 4 m")
    page.goto(f"/#/hulls/{hull['id']}/seakeeping")
    page.wait_for_selector("#sk-form")
    if not page.input_value("#sk-kxx"):
        page.click("#sk-kxx-typical")
    page.fill("#sk-kyy", "")
    page.click("#sk-rao-submit")
    field_error(page, "params.loading.kyy_m", "kyy_m", "pitch radius of gyration", form="#sk-form")
    assert page.get_attribute("#sk-kyy", "aria-invalid") == "true"
    assert page.locator("#sk-heave-plot").count() == 0
    page.screenshot(path="/tmp/hullab_seakeeping_errors.png", full_page=True)

    page.click("#sk-kyy-typical")  # the rule-of-thumb button also clears the message
    assert page.locator('#sk-form [data-field="params.loading.kyy_m"] .field-error').count() == 0
    page.click("#sk-mode-msi")
    page.locator("#sk-points tr.pt-row").nth(1).locator("input.pt-x").fill("")
    page.click("#sk-msi-submit")
    field_error(page, "params.points.1.x_m", "x_m", form="#sk-form")
    assert page.locator("#sk-msi-table").count() == 0
    assert_no_js_errors(page, allow=("status of 422",))


def _num(prop: dict) -> dict:
    """The number branch of an optional property (anyOf [number, null]), else the property."""
    return next((s for s in prop.get("anyOf", []) if s.get("type") != "null"), prop)


def _defs(schema: dict, ref_holder: dict) -> dict:
    """The properties of the $defs entry a property points at ($ref, or anyOf [$ref, null])."""
    ref = ref_holder.get("$ref") or next(s["$ref"] for s in ref_holder["anyOf"] if "$ref" in s)
    return schema["$defs"][ref.rsplit("/", 1)[-1]]["properties"]


def test_seakeeping_forms_are_built_from_the_params_schema(page, base_url):
    """The RAO and MSI fields come from GET /api/v1/kinds (the kinds' pydantic contracts), compared
    exactly: the engine and spectrum choices are the schemas' enums in their order (the engine's
    default selected); each checked input's min/max are the schema's minimum/maximum (an exclusive
    bound as the bound) and its value the schema's default where it has one; the sea's and the
    grid's fields take the bounds of ``$defs/SeaParams`` and ``$defs/GridParams`` reached through
    their ``$ref``, the grid counts are whole numbers (step 1). A value beyond a bound is stopped at
    its field with the field's label and the bound -- the RAO's damping wave amplitude 0 (exclusive
    minimum; in the collapsed "Roll damping", opened to show it) and the MSI exposure over its
    maximum -- and no job is submitted."""
    kinds = httpx.get(f"{base_url}/api/v1/kinds", timeout=30).json()["kinds"]
    schemas = {k["name"]: k["params_schema"] for k in kinds}
    rao, msi = schemas["rao"]["properties"], schemas["msi"]["properties"]
    sea, grid = _defs(schemas["msi"], msi["sea"]), _defs(schemas["msi"], msi["grid"])
    hull = demo_hull(base_url, "Wigley 4 m")
    page.goto(f"/#/hulls/{hull['id']}/seakeeping")
    page.wait_for_selector("#sk-form")

    def options(sel):
        return page.eval_on_selector_all(f"{sel} option", "els => els.map(e => e.value)")

    def bounds(sel):
        return [float(page.get_attribute(sel, a)) for a in ("min", "max")]

    def lo_hi(prop):
        n = _num(prop)
        return [n.get("minimum", n.get("exclusiveMinimum")), n.get("maximum", n.get("exclusiveMaximum"))]

    # ---- RAO
    assert options("#sk-engine") == rao["engine"]["enum"]
    assert page.input_value("#sk-engine") == rao["engine"]["default"]
    assert bounds("#sk-wave-amp") == lo_hi(rao["wave_amplitude_m"])
    assert page.input_value("#sk-wave-amp") == ""  # optional: the engine's default
    # ---- MSI
    assert options("#sk-spectrum") == sea["spectrum"]["enum"]
    assert bounds("#sk-hs") == lo_hi(sea["Hs_m"])
    assert bounds("#sk-tp") == lo_hi(sea["Tp_s"])
    for sel, key in (("#sk-msi-heading", "heading_deg"), ("#sk-exposure", "exposure_h"), ("#sk-reg-amp", "regular_wave_amplitude_m")):
        assert bounds(sel) == lo_hi(msi[key])
        assert float(page.input_value(sel)) == msi[key]["default"]
    for sel, key in (("#sk-grid-nx", "nx"), ("#sk-grid-ny", "ny")):
        assert bounds(sel) == lo_hi(grid[key])
        assert page.get_attribute(sel, "step") == "1"

    jobs_before = job_count(base_url)
    assert not page.is_visible("#sk-wave-amp")  # "Roll damping" starts collapsed
    page.evaluate("document.getElementById('sk-wave-amp').value = '0'")
    page.click("#sk-rao-submit")
    lo = lo_hi(rao["wave_amplitude_m"])[0]
    refused_at(page, "params.wave_amplitude_m", "Wave amplitude for roll damping", f"> {lo:g} m", "#sk-form",
               "#sk-wave-amp")

    page.click("#sk-mode-msi")
    page.fill("#sk-exposure", f"{msi['exposure_h']['maximum'] + 6:g}")  # longer than the contract allows
    page.click("#sk-msi-submit")
    refused_at(page, "params.exposure_h|params.msi_model", "Exposure", f"≤ {msi['exposure_h']['maximum']:g} h",
               "#sk-form", "#sk-exposure")
    assert_no_job_sent(page, base_url, jobs_before, ("#sk-heave-plot", "#sk-msi-table"))
