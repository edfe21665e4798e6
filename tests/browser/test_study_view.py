"""The validation-study pages (issue 6, "Dashboard") in Chromium, on the demo data a fresh
server seeds on first start (:mod:`hullab.demo_studies`).

The demo "Containership roll decay with two hidden effects" is a synthetic decay of the 275 m
containership made by the truth simulator with roll.added_inertia (a44 = 0.25) and
roll.quadratic_damping (b2 = 0.3) hidden, 1 % noise, seed 1. Checks, each against the API's own
numbers (no tolerance: the page must plot what the API returned, not a recomputation):

* the first start lists the three demo studies, each with its iteration-0 job; iteration 0 of
  the synthetic one succeeds in the real Celery worker and the page's residual trace equals
  that iteration's ``curves.residual`` exactly (==) against ``curves.x`` exactly, with the
  failing regimes shaded (one shape per x-interval of every failing or worst band);
* "Diagnose" runs the study_diagnose job (its candidates as worker parts) and the first
  candidate card names the effect of the job's ``result.candidates[0].effect``; the verdict
  banner carries the job's ``result.verdict``;
* "Add" on that card creates iteration 1 with exactly that effect; the URL then names the
  iteration (#/studies/{id}/1) and a reload restores it; the error history chart has two
  points whose RMSEs equal iterations 0 and 1's ``metrics.rmse`` exactly, the second lower
  (the hidden effect is real: adding it must lower the error);
* "Undo last iteration" deletes iteration 1 (the API lists iteration 0 only and the chart is
  back to one point);
* the new-study form, given a pasted CSV with a non-numeric cell, shows the API's 422 message
  with its line and column under the CSV box (the same line and column the API reports for the
  same body), marks the box invalid, and stores nothing;
* no JavaScript error on any page (the 422 responses' console lines excepted).

It fails if the seeding does not run (or runs twice), if the page plots thinned or transformed
data, if a card is ranked differently from the job, if Add/Undo do not reach the API, if the
URL does not keep the iteration, or if the CSV error is not placed at the input.
"""

from __future__ import annotations

import time

import httpx
import pytest

from .conftest import assert_no_js_errors

pytestmark = pytest.mark.browser

SYNTH = "Containership roll decay with two hidden effects"
PAIR = "KVLCC2 roll decays at 0 and 15.5 kn in one study (SSPA, real data)"
DEMO_NAMES = {SYNTH, PAIR, "KVLCC2 roll decay 0 kn (SSPA run 21337, real data)",
              "KVLCC2 roll decay 15.5 kn (SSPA run 21340, real data)"}
ALLOW_422 = ("status of 422",)


def api(base_url: str, path: str):
    r = httpx.get(f"{base_url}/api/v1{path}", timeout=30)
    r.raise_for_status()
    return r.json()


def trace(page, plot_id: str, name: str) -> dict:
    return page.evaluate(
        "([id, name]) => { const t = document.getElementById(id).data.find((d) => d.name === name);"
        " return t ? {x: Array.from(t.x), y: Array.from(t.y)} : null; }", [plot_id, name])


def history_points(page) -> dict:
    return page.evaluate("(() => { const el = document.getElementById('st-history-plot');"
                         " if (!el || !el.data || el.dataset.ready !== '1') return null;"
                         " return {x: Array.from(el.data[0].x), y: Array.from(el.data[0].y)}; })()")


def wait_history(page, n: int, timeout_ms: int = 120_000) -> dict:
    page.wait_for_function(
        "(n) => { const el = document.getElementById('st-history-plot');"
        " return el && el.dataset.ready === '1' && el.data && el.data[0].x.length === n; }", arg=n, timeout=timeout_ms)
    return history_points(page)


def synth_study(base_url: str) -> dict:
    studies = api(base_url, "/studies")["studies"]
    return next(s for s in studies if s["name"] == SYNTH)


def test_demo_study_diagnose_add_undo(page, base_url):
    studies = api(base_url, "/studies")["studies"]
    demos = [s for s in studies if s["name"] in DEMO_NAMES]
    assert sorted(s["name"] for s in demos) == sorted(DEMO_NAMES), [s["name"] for s in studies]
    assert all(s["iterations"] == 1 and s["latest"]["index"] == 0 and s["latest"]["job_id"] for s in demos)
    notes = {s["name"]: s for s in api(base_url, "/demo-studies")["studies"]}
    assert set(notes) == DEMO_NAMES and "roll.added_inertia" in notes[SYNTH]["answer"]
    study_id = synth_study(base_url)["id"]

    # ---- iteration 0: the residual plot is the iteration's residual, failing regimes shaded.
    page.goto(f"/#/studies/{study_id}")
    page.wait_for_selector('#st-residual-plot[data-ready="1"]', timeout=180_000)
    assert page.inner_text("#st-name").startswith(SYNTH)
    assert page.locator("#st-answer").count() == 1
    assert page.get_attribute("#st-answer", "open") is None  # the answer stays collapsed
    it0 = api(base_url, f"/studies/{study_id}")["iterations"][0]
    assert it0["status"] == "succeeded" and it0["effects"] == []
    shown = trace(page, "st-residual-plot", "residual")
    assert shown["y"] == it0["curves"]["residual"]
    assert shown["x"] == it0["curves"]["x"]
    shaded = [b for b in it0["regimes"]["bands"] if b["failing"] or b["worst"]]
    n_shapes = page.evaluate("document.getElementById('st-residual-plot').layout.shapes.length")
    assert n_shapes == sum(len(b["intervals"]) for b in shaded) > 0
    assert page.locator("#st-regimes tr.worst").count() == 1
    worst = next(b for b in it0["regimes"]["bands"] if b["worst"])
    assert page.get_attribute("#st-regimes tr.worst", "data-regime") == worst["regime"]
    assert float(page.get_attribute('#st-metrics tr[data-key="rmse"]', "data-value")) == it0["metrics"]["rmse"]
    assert wait_history(page, 1)["y"] == [it0["metrics"]["rmse"]]

    # ---- diagnose: the first card is the job's first candidate.
    page.click("#st-diagnose")
    page.wait_for_selector("#st-verdict", timeout=300_000)
    study = api(base_url, f"/studies/{study_id}")
    diag = study["diagnoses"][-1]
    assert diag["iteration_index"] == 0 and diag["status"] == "succeeded"
    job = api(base_url, f"/jobs/{diag['job_id']}")
    result = job["result"]
    assert job["parts"] and job["parts"]["done"] == job["parts"]["total"] == result["parts"]
    first = result["candidates"][0]["effect"]
    assert page.get_attribute("#st-candidates .st-cand >> nth=0", "data-effect") == first
    assert page.inner_text("#st-candidates .st-cand >> nth=0 >> .st-cand-id") == first
    assert page.get_attribute("#st-verdict", "data-verdict") == result["verdict"]
    # The recommendation is one button carrying the job's recommended move.
    if result["recommended_move"]:
        assert page.get_attribute("#st-recommendation .st-move >> nth=0", "data-add") == \
            " ".join(result["recommendation"]["add"])
    cards = page.locator("#st-candidates .st-cand")
    assert [cards.nth(i).get_attribute("data-effect") for i in range(cards.count())] == \
        [c["effect"] for c in result["candidates"]]

    # ---- add it: iteration 1 with that effect, the error falls.
    page.click("#st-candidates .st-cand >> nth=0 >> .st-add")
    page.wait_for_function(f"() => location.hash === '#/studies/{study_id}/1'", timeout=30_000)
    hist = wait_history(page, 2)
    study = api(base_url, f"/studies/{study_id}")
    it0, it1 = study["iterations"]
    assert it1["index"] == 1 and it1["effects"] == [first] and it1["status"] == "succeeded"
    assert hist["x"] == [0, 1]
    assert hist["y"] == [it0["metrics"]["rmse"], it1["metrics"]["rmse"]]
    assert hist["y"][1] < hist["y"][0]
    page.wait_for_selector('#st-residual-plot[data-ready="1"]')
    assert trace(page, "st-residual-plot", "residual")["y"] == it1["curves"]["residual"]
    # The URL keeps the iteration: a reload shows iteration 1 again.
    page.reload()
    page.wait_for_selector('#st-residual-plot[data-ready="1"]', timeout=60_000)
    assert page.input_value("#st-iter-select") == "1"
    assert page.get_attribute(".st-iter-row.selected", "data-index") == "1"

    # ---- undo.
    page.click("#st-undo")
    wait_history(page, 1, 30_000)
    page.wait_for_selector(".st-iter-row >> nth=0")
    assert page.locator(".st-iter-row").count() == 1
    study = api(base_url, f"/studies/{study_id}")
    assert [it["index"] for it in study["iterations"]] == [0]
    assert page.locator("#st-undo").is_disabled()
    assert_no_js_errors(page)


def test_new_study_form_shows_the_csv_line_and_column(page, base_url):
    before = len(api(base_url, "/studies")["studies"])
    page.goto("/#/studies")
    page.wait_for_selector("#ns-form")
    page.wait_for_selector("#st-table")
    rows = ["time_s,roll_deg"] + [f"{0.5 * i:.1f},{10 * 0.9 ** i:.4f}" for i in range(30)]
    rows[3] = "1.0,not-a-number"  # file line 4
    csv_text = "\n".join(rows) + "\n"
    page.fill("#ns-csv-text", csv_text)
    hull_id = int(page.input_value("#ns-hull"))
    page.click("#ns-submit")
    page.wait_for_selector("#ns-csv-field .field-error")
    shown = page.inner_text("#ns-csv-field .field-error")

    # The API's answer to the same request: the page shows its line and column.
    loading = page.evaluate("""(() => { const o = {};
        for (const k of ['draft_m', 'KG_m', 'kxx_m', 'LCG_m']) {
          const el = document.getElementById('ns-c-conditions-loading-' + k);
          if (el && el.value) o[k] = Number(el.value);
        }
        o.water = document.getElementById('ns-c-conditions-loading-water').value || undefined;
        return o; })()""")
    r = httpx.post(f"{base_url}/api/v1/studies", timeout=30, json={
        "hull_id": hull_id, "kind": "roll_decay", "conditions": {"loading": loading}, "measurements_csv": csv_text})
    assert r.status_code == 422, r.text
    err = r.json()["errors"][0]
    assert (err["loc"], err["line"], err["column"]) == ("measurements_csv", 4, "roll_deg")
    assert shown.startswith("Line 4, column roll_deg:"), shown
    assert "not-a-number" in shown
    assert page.get_attribute("#ns-csv-text", "aria-invalid") == "true"
    time.sleep(0.3)
    assert len(api(base_url, "/studies")["studies"]) == before  # nothing stored
    assert_no_js_errors(page, allow=ALLOW_422)


def test_two_record_study_shows_each_record(page, base_url):
    """The demo study holding both KVLCC2 decays (issue 10, part 3: "metrics and plots per record
    and overall"). Checks, against the API's own iteration 0 (exactly, ==): the header lists both
    records with their labels and speeds; the overlay has a measured and a model trace per record
    whose points are that record's curve points (curves.record == r); the residual has one trace
    per record; the per-record table has one row per metrics.records entry with its RMSE; the
    decrement and period plots show each record's classical analysis (iteration.classical). Fails if
    the page merges the records into one trace (the time axis then runs back at the second
    record), drops a record, or labels them wrongly."""
    study = next(s for s in api(base_url, "/studies")["studies"] if s["name"] == PAIR)
    page.goto(f"/#/studies/{study['id']}")
    page.wait_for_selector('#st-overlay-plot[data-ready="1"]', timeout=180_000)
    it0 = api(base_url, f"/studies/{study['id']}")["iterations"][0]
    c = it0["curves"]
    labels = c["record_labels"]
    assert labels == ["0 kn (run 21337)", "15.5 kn (run 21340)"]
    rows = page.locator("#st-records .st-record-row")
    assert rows.count() == 2
    assert [rows.nth(i).locator(".st-record-label").inner_text() for i in range(2)] == labels
    assert "7.974" in rows.nth(1).inner_text()
    for r, label in enumerate(labels):
        idx = [i for i, k in enumerate(c["record"]) if k == r]
        for what in ("measured", "model"):
            shown = trace(page, "st-overlay-plot", f"{label}: {what}")
            assert shown is not None, (label, what)
            assert shown["x"] == [c["x"][i] for i in idx] and shown["y"] == [c[what][i] for i in idx]
        assert trace(page, "st-residual-plot", label)["y"] == [c["residual"][i] for i in idx]
    # The classical decay analysis, per record: the plotted points are the API's.
    page.wait_for_selector('#st-decrement-plot[data-ready="1"]')
    for t in it0["classical"]:
        shown = trace(page, "st-decrement-plot", f"{t['label']}: measured")
        assert shown["x"] == t["measured"]["mean_amplitude_deg"] and shown["y"] == t["measured"]["decrement_deg"]
        assert trace(page, "st-period-plot", f"{t['label']}: model")["y"] == t["model"]["period_s"]
    assert [t["label"] for t in it0["classical"]] == labels
    table = page.locator("#st-record-metrics tbody tr")
    assert table.count() == 2
    for i, m in enumerate(it0["metrics"]["records"]):
        assert table.nth(i).locator("td").nth(0).inner_text() == m["label"]
    page.screenshot(path="/tmp/st_pair.png", full_page=True)
    assert_no_js_errors(page)


def _roll_run(omega, zeta, amp_deg, seed):
    """A roll run from a formula (probe zeta cos wt, roll amp cos(wt - 25 deg), 15 s ramp, 1 % noise)."""
    import math

    import numpy as np

    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 90.0, 0.1)
    ramp = np.clip(t / 15.0, 0, 1)
    wave = zeta * ramp * np.cos(omega * t) + 0.01 * zeta * rng.standard_normal(t.size)
    roll = amp_deg * ramp * np.cos(omega * t - math.radians(25)) + 0.01 * amp_deg * rng.standard_normal(t.size)
    return "time_s,wave_m,roll_deg\n" + "\n".join(f"{a:.2f},{b:.5f},{c:.5f}" for a, b, c in zip(t, wave, roll))


def test_regular_wave_runs_fill_the_rao_measurement(page, base_url):
    """The new-study form of a rao study (issue 10, part 4: "a first-harmonic fit over a window the
    user can see and move"). Four roll-run files are chosen and analysed: the table has a row per
    run with the API's RAO (==, the same request sent by the test); the plot of the selected run
    shades its window; typing a new window start re-analyses that run with the window given;
    "Use these points" puts the API's measurements_csv in the CSV box, and the study is created
    from it. Fails if the panel is missing for rao, if the window edit does not reach the API, or if
    the CSV box is not filled with the record."""
    runs = [(f"run{i}_w{w}.csv", _roll_run(w, z, a, i)) for i, (w, z, a) in
            enumerate([(0.6, 0.05, 3.0), (0.9, 0.05, 5.0), (1.2, 0.04, 2.0), (0.9, 0.03, 3.0)])]
    hull = next(x for x in api(base_url, "/hulls")["hulls"] if x["name"].startswith("275 m containership"))
    page.goto(f"/#/studies?hull={hull['id']}")
    page.wait_for_selector("#ns-form")
    page.select_option("#ns-hull", str(hull["id"]))
    page.select_option("#ns-kind", "rao")
    assert page.locator("#ns-runs").is_visible()
    page.select_option("#ns-c-conditions-mode", "roll")
    page.evaluate("document.getElementById('ns-runs').open = true")
    page.set_input_files("#ns-runs-files", [{"name": n, "mimeType": "text/csv", "buffer": t.encode()} for n, t in runs])
    page.wait_for_function("() => !document.getElementById('ns-runs-analyse').disabled")
    page.click("#ns-runs-analyse")
    page.wait_for_selector("#ns-runs-table tbody tr >> nth=3")
    page.wait_for_selector('#ns-runs-plot[data-ready="1"]')
    body = {"mode": "roll", "speed_mps": 0, "probe": "carriage",
            "runs": [{"label": n[:-4], "csv": t} for n, t in runs]}
    ref = httpx.post(f"{base_url}/api/v1/tank/regular-waves", json=body, timeout=30).json()
    shown = page.locator("#ns-runs-table tbody tr")
    assert [shown.nth(i).locator("td").nth(0).inner_text() for i in range(4)] == [p["label"] for p in ref["points"]]
    shape = page.evaluate("document.getElementById('ns-runs-plot').layout.shapes[0]")
    assert (shape["x0"], shape["x1"]) == tuple(ref["points"][0]["window_s"])

    page.fill("#ns-runs-table tbody tr >> nth=1 >> input.start", "50")
    page.locator("#ns-runs-table tbody tr >> nth=1 >> input.start").dispatch_event("change")
    page.wait_for_function("() => { const i = document.querySelector('#ns-runs-table tbody tr:nth-child(2) input.start');"
                           " return i && Number(i.value) >= 50; }")
    body["runs"][1]["window_s"] = [50.0, ref["points"][1]["window_s"][1]]
    moved = httpx.post(f"{base_url}/api/v1/tank/regular-waves", json=body, timeout=30).json()
    assert moved["points"][1]["window_s"][0] >= 50.0
    page.click("#ns-runs-use")
    assert page.input_value("#ns-csv-text") == moved["measurements_csv"]
    page.screenshot(path="/tmp/ns_runs.png", full_page=True)
    page.click("#ns-submit")
    page.wait_for_url("**/#/studies/*", timeout=30_000)
    created = api(base_url, "/studies")["studies"][0]
    assert created["kind"] == "rao" and created["measurement_summary"]["n"] == 4
    assert_no_js_errors(page)


def _decay_csv(zeta: float, phi0: float = 12.0) -> str:
    """A linear decay written from a formula, 0.5 s samples over 300 s (roll period ~19 s)."""
    import math

    w = 2 * math.pi / 19.0
    rows = [f"{0.5 * i:.1f},{phi0 * math.exp(-zeta * w * 0.5 * i) * math.cos(w * 0.5 * i):.5f}" for i in range(600)]
    return "time_s,roll_deg\n" + "\n".join(rows) + "\n"


def test_new_study_of_two_records_from_the_form(page, base_url):
    """The new-study form keeps a record and takes the next (issue 10, part 3 from the dashboard):
    the first decay at 0 m/s is kept as record "calm", the second at 5 m/s entered in the form;
    "Create study (2 records)" posts both, and the API lists the two records with their labels and
    speeds. A kept record's bad CSV cell comes back placed at that record's entry (records.0...).
    Fails if the form sends one record, loses the kept one's conditions, or mislabels them."""
    hull = next(x for x in api(base_url, "/hulls")["hulls"] if x["name"].startswith("275 m containership"))
    page.goto(f"/#/studies?hull={hull['id']}")
    page.wait_for_selector("#ns-form")
    page.select_option("#ns-hull", str(hull["id"]))
    page.select_option("#ns-kind", "roll_decay")
    page.fill("#ns-c-conditions-speed_mps", "0")
    page.fill("#ns-csv-text", _decay_csv(0.03).replace("\n3.0,", "\n3.0x,", 1))
    page.fill("#ns-record-label", "calm")
    page.click("#ns-add-record")
    assert page.locator("#ns-records li").count() == 1 and page.input_value("#ns-csv-text") == ""
    page.fill("#ns-c-conditions-speed_mps", "5")
    page.fill("#ns-csv-text", _decay_csv(0.05))
    page.fill("#ns-record-label", "5 m/s")
    assert page.inner_text("#ns-submit") == "Create study (2 records)"
    page.click("#ns-submit")
    page.wait_for_selector('#ns-records li[data-record="0"] .field-error')
    assert "line 8, column time_s" in page.inner_text('#ns-records li[data-record="0"]')
    before = len(api(base_url, "/studies")["studies"])
    page.click('#ns-records li[data-record="0"] button')  # drop the bad record, keep the good one
    page.fill("#ns-record-label", "5 m/s")
    page.click("#ns-add-record")
    page.fill("#ns-c-conditions-speed_mps", "0")
    page.fill("#ns-csv-text", _decay_csv(0.03))
    page.fill("#ns-record-label", "calm")
    page.click("#ns-submit")
    page.wait_for_url("**/#/studies/*", timeout=30_000)
    created = api(base_url, "/studies")["studies"][0]
    assert len(api(base_url, "/studies")["studies"]) == before + 1
    study = api(base_url, f"/studies/{created['id']}")
    assert [(r["label"], r["conditions"]["speed_mps"]) for r in study["records"]] == [("5 m/s", 5.0), ("calm", 0.0)]
    assert_no_js_errors(page, allow=ALLOW_422)


def test_measure_apart_makes_a_study_that_holds_the_value(page, base_url):
    """Issue 10 part 5 from the dashboard: a resistance record of the V-hull model III with air drag
    (C_D A 0.02 m^2) and whisker spray hidden (truth simulator, 1 % noise) is diagnosed as not
    separable; the card lists the air drag among the effects to measure apart, with its parameter
    and unit. A value above the hull's bound comes back from the API placed at the cda_m2 input and
    stores nothing; 0.0206 m^2 makes a new study of the same data whose conditions hold
    measured_effects exactly as typed, whose header shows it, and whose measurement equals the
    first study's. Fails if the card is missing, if the value does not reach the API, or if the copy
    loses the data."""
    from hullab.physics.hull.library import v_hull
    from hullab.workbench.synth import synthesize, to_csv

    hull = next(x for x in api(base_url, "/hulls")["hulls"] if x["name"].startswith("V-hull Model III"))
    cond = {"loading": {"KG_m": 0.05, "displacement_kg": 1.9, "water": "fresh"}}
    hidden = {"resistance.air_drag": {"cda_m2": 0.02}, "resistance.whisker_spray": {"spray_scale": 1.0}}
    csv_text = to_csv(synthesize(v_hull("III"), "resistance", {**cond, "n_speeds": 20}, hidden,
                                 noise_relative=0.01, seed=1))
    r = httpx.post(f"{base_url}/api/v1/studies", json={"hull_id": hull["id"], "kind": "resistance", "conditions": cond,
                                                       "measurements_csv": csv_text, "name": "air and spray"}, timeout=30)
    assert r.status_code == 201, r.text
    first = r.json()["id"]
    page.goto(f"/#/studies/{first}")
    page.wait_for_selector('#st-residual-plot[data-ready="1"]', timeout=120_000)
    page.click("#st-diagnose")
    page.wait_for_selector("#st-verdict", timeout=300_000)
    assert page.get_attribute("#st-verdict", "data-verdict") == "missing_effect_not_separable"
    page.wait_for_selector('#st-measure-apart .st-measure-row[data-effect="resistance.air_drag"] input')
    cda = "#st-ma-resistance-air_drag-cda_m2"
    assert "[m²]" in page.inner_text('#st-measure-apart .st-measure-row[data-effect="resistance.air_drag"]') or \
        "[m^2]" in page.inner_text('#st-measure-apart .st-measure-row[data-effect="resistance.air_drag"]')
    page.locator("#st-measure-apart").screenshot(path="/tmp/measure_card.png")
    before = len(api(base_url, "/studies")["studies"])
    page.fill(cda, "5")
    page.click("#st-measure-create")
    page.wait_for_selector('#st-measure-apart .field-error')
    assert "cda_m2" in page.inner_text('#st-measure-apart .field-error') and page.get_attribute(cda, "aria-invalid")
    assert len(api(base_url, "/studies")["studies"]) == before

    page.fill(cda, "0.0206")
    page.click("#st-measure-create")
    # the new study's page: another study id (an iteration index after the first's id is not it)
    page.wait_for_function("(id) => { const m = /^#\\/studies\\/(\\d+)/.exec(location.hash);"
                           " return m !== null && Number(m[1]) !== id; }", arg=first, timeout=30_000)
    made = api(base_url, "/studies")["studies"][0]
    assert page.evaluate("() => location.hash").startswith(f"#/studies/{made['id']}")
    copy = api(base_url, f"/studies/{made['id']}")
    assert copy["conditions"]["measured_effects"] == {"resistance.air_drag": {"cda_m2": 0.0206}}
    assert copy["measurement"] == api(base_url, f"/studies/{first}")["measurement"]
    page.wait_for_selector("#st-conditions")
    assert "0.0206" in page.inner_text("#st-conditions")
    page.screenshot(path="/tmp/measure_apart.png", full_page=True)
    assert_no_js_errors(page, ALLOW_422)
