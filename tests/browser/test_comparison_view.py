"""The design comparison view (issue 13: #/comparisons and #/comparisons/{id}) in Chromium.

Reference: the API's own answers. Two seeded demo hulls, seed 002's "V-hull Model I
(reconstructed)" and "V-hull Model III (reconstructed)", are compared through
POST /api/v1/comparisons at seed 002's conditions (1.9 kg in fresh water, KG 0.045 m assumed — not
published —, Fn 1, JONSWAP Hs 0.1 m, Tp 9.967 s, ζa 0.05 m, headings 90/135/180°, deck points bow
0.9 L and midship 0.5 L, resistance weighted 2 as seed 002 Table 5 prioritises it). The page must
show what GET /api/v1/comparisons/{id} and PUT .../weights answer:

* one column per hull, headed by the hull names in the order of ``hull_ids``;
* row "resistance.resistance": exactly one cell marked best (class ``best``, a ★ and the text
  "(best)", not colour alone), in the column of the API's ``best``, whose value is the minimum of
  the API's values (exactly, from the cell's data-value; the shown text, 4 significant digits,
  within relative 5e-4);
* weights: the resistance slider moved to 0 and the stability slider to 5 — the ranking table
  (hull order, ranks, scores) then equals what a direct PUT .../weights of the same weights
  answers (order and ranks exactly, scores within 5e-4: the table shows 3 decimals; data-score
  exactly), the scores differ from those before the move, and the API stores those weights;
* the six plot containers (GZ, resistance, effective power, heave RAO, roll RAO, MSI) hold one
  trace per hull, named by the hull names (Plotly's ``gd.data``).

The form: "Seed 002 Models I–IV" fills the preset (the four demo hulls, 1.9 kg, fresh water,
KG 0.045 m, Fn 1, the lake sea, ζa 0.05 m, resistance weight 2); a deck point without x is refused
by the API with the message under that point's x input and nothing stored; corrected, the form
creates the comparison and the page follows its job to the table.

Hostile text: deck-point labels with markup are shown literally (the MSI axis's tick texts equal
the labels character for character; the table's row titles too), nothing of them is run.
"""

from __future__ import annotations

import time

import httpx
import pytest

from .conftest import assert_no_js_errors

pytestmark = pytest.mark.browser

TIMEOUT_MS = 400_000
PLOTS = ("cmp-gz-plot", "cmp-resistance-plot", "cmp-power-plot", "cmp-heave-plot", "cmp-roll-plot", "cmp-msi-plot")

#: What the form's seed 002 preset sends for two of the models (so that the two tests share jobs).
BODY = {
    "loading": {"displacement_kg": 1.9, "KG_m": 0.045}, "water": "fresh", "froude_number": 1.0,
    "sea": {"spectrum": "jonswap", "Hs_m": 0.1, "Tp_s": 9.967}, "wave_amplitude_m": 0.05,
    "headings_deg": [90, 135, 180],
    "deck_points": [{"label": "bow", "x_frac": 0.9, "y_m": 0, "z_m": 0}, {"label": "midship", "x_frac": 0.5, "y_m": 0, "z_m": 0}],
    "weights": {"stability": 1, "resistance": 2, "seakeeping": 1},
}


def demo_hull(base_url: str, needle: str) -> dict:
    hulls = httpx.get(f"{base_url}/api/v1/hulls", timeout=30).json()["hulls"]
    return next(h for h in hulls if h["source"] == "library:demo" and needle in h["name"])


def finished(base_url: str, comparison_id: int, timeout_s: float = 400.0) -> dict:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        view = httpx.get(f"{base_url}/api/v1/comparisons/{comparison_id}", timeout=30).json()
        if view["job"]["status"] in ("succeeded", "failed"):
            assert view["job"]["status"] == "succeeded", view["job"]
            return view
        time.sleep(0.5)
    raise AssertionError(f"comparison {comparison_id} did not finish: {view['job']}")


def ranking_on_page(page) -> list[dict]:
    return page.eval_on_selector_all(
        "#cmp-ranking tbody tr",
        "rows => rows.map(r => ({hull_id: Number(r.dataset.hull), rank: Number(r.querySelector('.cmp-rank-cell').textContent),"
        " score: Number(r.querySelector('.cmp-score').dataset.score), shown: r.querySelector('.cmp-score').textContent.trim()}))")


def trace_names(page, plot_id: str) -> list[str]:
    return page.evaluate("(id) => document.getElementById(id).data.map(t => t.name)", plot_id)


def wait_view(page, timeout: float = TIMEOUT_MS) -> None:
    page.wait_for_selector("#cmp-criteria", timeout=timeout)
    for pid in PLOTS:
        page.wait_for_selector(f'#{pid}[data-ready="1"]', timeout=60_000)


def test_comparison_table_weights_and_plots(page, base_url):
    one, three = demo_hull(base_url, "Model I ("), demo_hull(base_url, "Model III (")
    hull_ids = [one["id"], three["id"]]
    r = httpx.post(f"{base_url}/api/v1/comparisons", json={"name": "Models I and III", "hull_ids": hull_ids, **BODY}, timeout=30)
    assert r.status_code == 201, r.text
    cid = r.json()["id"]

    page.goto(f"/#/comparisons/{cid}")
    wait_view(page)
    view = finished(base_url, cid)
    names = [next(x["name"] for x in view["hulls"] if x["hull_id"] == h) for h in hull_ids]
    assert names == [one["name"], three["name"]]

    # (1) one column per hull, in the order of hull_ids, headed by the names
    heads = page.eval_on_selector_all("#cmp-criteria thead th.cmp-hull-head",
                                      "ths => ths.map(t => [t.dataset.hull, t.querySelector('.cmp-hull-label').textContent])")
    assert heads == [[str(h), n] for h, n in zip(hull_ids, names)]
    n_rows = page.locator("#cmp-criteria tbody tr[data-criterion]").count()
    assert n_rows == len(view["rows"])
    assert page.locator("#cmp-criteria tr[data-criterion] td.cmp-value").count() == n_rows * len(hull_ids)

    # (2) the best resistance is marked, and it is the API's minimum
    row = next(x for x in view["rows"] if x["criterion"] == "resistance.resistance")
    values = {int(k): v for k, v in row["values"].items()}
    assert all(isinstance(v, float) for v in values.values())
    best_cell = page.locator('#cmp-criteria tr[data-criterion="resistance.resistance"] td.best')
    assert best_cell.count() == 1
    assert int(best_cell.get_attribute("data-hull")) == row["best"]
    assert float(best_cell.get_attribute("data-value")) == min(values.values()) == values[row["best"]]
    assert float(best_cell.locator(".v").inner_text().replace(",", "")) == pytest.approx(min(values.values()), rel=5e-4)
    assert "★" in best_cell.inner_text() and best_cell.locator(".sr-only").inner_text().strip() == "(best)"
    assert best_cell.get_attribute("data-source") == row["source"][str(row["best"])]
    # the unit is shown; rows the API does not score say so
    assert page.inner_text('#cmp-criteria tr[data-criterion="resistance.resistance"] td.unit') == "N"
    assert page.locator('#cmp-criteria tr[data-criterion="resistance.trim"] .cmp-unscored').inner_text() == "not scored"

    # (3) weights: the ranking table follows the sliders as PUT .../weights ranks
    before = ranking_on_page(page)
    assert [x["hull_id"] for x in before] == [x["hull_id"] for x in view["ranking"]]
    keys = page.eval_on_selector_all("#cmp-weights input.cmp-weight", "els => els.map(e => e.dataset.key)")
    assert keys == [w["key"] for w in view["weights"]] and {"stability", "resistance", "seakeeping"} <= set(keys)
    page.fill('#cmp-weights input.cmp-weight[data-key="resistance"]', "0")
    page.fill('#cmp-weights input.cmp-weight[data-key="stability"]', "5")
    page.wait_for_function(
        "() => { const t = document.getElementById('cmp-weights-status').textContent;"
        " return t.includes('stability 5') && t.includes('resistance 0'); }")
    wanted = {w["key"]: w["weight"] for w in view["weights"]} | {"resistance": 0, "stability": 5}
    direct = httpx.put(f"{base_url}/api/v1/comparisons/{cid}/weights", json=wanted, timeout=30)
    assert direct.status_code == 200, direct.text
    expected = direct.json()["ranking"]
    after = ranking_on_page(page)
    assert [(x["hull_id"], x["rank"]) for x in after] == [(x["hull_id"], x["rank"]) for x in expected]
    assert [x["score"] for x in after] == [x["score"] for x in expected]
    assert [float(x["shown"]) for x in after] == pytest.approx([x["score"] for x in expected], abs=5e-4)
    assert [x["score"] for x in after] != [x["score"] for x in before]
    assert httpx.get(f"{base_url}/api/v1/comparisons/{cid}", timeout=30).json()["stored_weights"] == {k: float(v) for k, v in wanted.items()}
    assert page.inner_text('#cmp-weights output[data-key="resistance"]') == "0"
    assert "stays first" in page.inner_text('#cmp-weights .cmp-sens[data-key="stability"]') or \
        "leads" in page.inner_text('#cmp-weights .cmp-sens[data-key="stability"]')

    # (4) the overlay plots: one trace per hull, named by the hull
    for pid in PLOTS:
        assert trace_names(page, pid) == names, pid
    page.select_option("#cmp-rao-heading", "180")
    page.wait_for_selector('#cmp-heave-plot[data-ready="1"]')
    page.wait_for_selector('#cmp-roll-plot[data-ready="1"]')
    assert "180" in page.inner_text(".cmp-roll-heading")
    assert trace_names(page, "cmp-heave-plot") == names

    # (5) the warnings are there, folded
    assert page.locator("#cmp-warnings summary").inner_text().startswith("Warnings")
    page.screenshot(path="/tmp/hullab_comparison_view.png", full_page=True)
    assert_no_js_errors(page)


def test_comparison_form_preset_errors_and_submit(page, base_url):
    models = [demo_hull(base_url, f"Model {m} (") for m in ("I", "II", "III", "IV")]
    page.goto("/#/comparisons")
    page.wait_for_selector("#cmp-form")
    page.click("#cmp-preset-seed002")
    checked = page.eval_on_selector_all("#cmp-hull-list input:checked", "els => els.map(e => Number(e.value))")
    assert checked == [m["id"] for m in models]
    assert page.is_checked("#cmp-by-disp") and float(page.input_value("#cmp-disp")) == pytest.approx(1.9)
    assert page.input_value("#cmp-water") == "fresh"
    assert float(page.input_value("#cmp-kg")) == pytest.approx(0.045)
    assert page.is_checked("#cmp-by-fn") and float(page.input_value("#cmp-fn")) == 1.0
    assert page.input_value("#cmp-spectrum") == "jonswap"
    assert float(page.input_value("#cmp-hs")) == 0.1 and float(page.input_value("#cmp-tp")) == 9.967
    assert float(page.input_value("#cmp-amp")) == 0.05
    assert page.input_value("#cmp-headings") == "90, 135, 180"
    assert float(page.input_value("#cmp-w-resistance")) == 2.0
    # Two of the four, to share the first test's analyses.
    for m in (models[1], models[3]):
        page.uncheck(f'#cmp-hull-list label[data-hull-id="{m["id"]}"] input')
    page.fill("#cmp-name", "Models I and III")

    before = len(httpx.get(f"{base_url}/api/v1/comparisons", timeout=30).json()["comparisons"])
    page.fill("#cmp-points tr.pt-row >> nth=0 >> input.pt-x", "")
    page.click("#cmp-submit")
    err = page.locator('[data-field="deck_points.0.x_frac|deck_points.0.x_m"] .field-error')
    err.wait_for()
    assert "x_frac" in err.inner_text()
    assert len(httpx.get(f"{base_url}/api/v1/comparisons", timeout=30).json()["comparisons"]) == before

    page.fill("#cmp-points tr.pt-row >> nth=0 >> input.pt-x", "0.9")
    page.click("#cmp-submit")
    page.wait_for_function("() => /^#\\/comparisons\\/\\d+$/.test(location.hash)")
    cid = int(page.evaluate("() => location.hash").rsplit("/", 1)[-1])
    wait_view(page)
    view = finished(base_url, cid)
    assert view["params"]["hull_ids"] == [models[0]["id"], models[2]["id"]]
    assert {k: view["params"]["loading"][k] for k in BODY["loading"]} == BODY["loading"]
    assert view["params"]["sea"]["Tp_s"] == 9.967 and view["params"]["water"] == "fresh"
    heads = page.eval_on_selector_all("#cmp-criteria thead .cmp-hull-label", "els => els.map(e => e.textContent)")
    assert heads == [models[0]["name"], models[2]["name"]]
    page.goto("/#/comparisons")
    page.wait_for_selector(f'#cmp-table tr[data-comparison="{cid}"] a')
    assert_no_js_errors(page, allow=("status of 422",))


STYLED = '<b style="font-size:80px">big</b>'
IMAGE = '<img src=x onerror="window.__pwned=2">'


def test_comparison_deck_point_labels_with_markup_are_text(page, base_url):
    """Issue 12's "safe output" on this page: deck-point labels (user text, up to 40 characters)
    reach the criteria table and Plotly's MSI axis as literal text — no element, no script."""
    one, three = demo_hull(base_url, "Model I ("), demo_hull(base_url, "Model III (")
    body = {**BODY, "name": "labels", "hull_ids": [one["id"], three["id"]], "headings_deg": [180],
            "deck_points": [{"label": STYLED, "x_frac": 0.9}, {"label": IMAGE, "x_frac": 0.5}]}
    r = httpx.post(f"{base_url}/api/v1/comparisons", json=body, timeout=30)
    assert r.status_code == 201, r.text
    page.goto(f"/#/comparisons/{r.json()['id']}")
    wait_view(page)
    plot = page.locator("#cmp-msi-plot")
    assert plot.locator("b").count() == 0 and plot.locator("img").count() == 0
    ticks = page.evaluate("() => Array.from(document.querySelectorAll('#cmp-msi-plot .xtick text')).map(e => e.textContent)")
    assert ticks == [STYLED, IMAGE]
    titles = page.locator("#cmp-criteria tr[data-criterion^='msi.'] .cmp-crit-title").all_inner_texts()
    assert titles == [f"MSI at {STYLED} (worst heading)", f"MSI at {IMAGE} (worst heading)"]
    assert page.locator("#cmp-criteria b, #cmp-criteria img, #cmp-head-slot img").count() == 0
    assert page.evaluate("() => window.__pwned") is None
    assert_no_js_errors(page)


def test_seed002_ready_made_shows_the_published_values(page, base_url):
    """The "Seed 002 ready-made" button (POST /comparisons/presets/seed002): the page shows the
    reference table, one row per published criterion, each hull's paper value as the API gives it
    (converted: GZmax 5.36 cm is 0.05360 m for Model I) with hullab's beside it, the reason they
    differ, and the report downloads."""
    page.goto("/#/comparisons")
    page.click("#cmp-ready-seed002")
    page.wait_for_function("() => /#\\/comparisons\\/\\d+/.test(location.hash)", timeout=60_000)
    cid = int(page.evaluate("() => location.hash.split('/')[2]"))
    view = finished(base_url, cid)
    page.wait_for_selector("#cmp-reference", timeout=TIMEOUT_MS)
    ref = view["reference"]
    assert page.locator("#cmp-reference tr[data-criterion]").count() == len(ref["rows"]) == 8
    model_one = next(h["hull_id"] for h in view["hulls"] if "Model I (" in h["name"])
    gz_group = page.locator("#cmp-reference tbody", has=page.locator('tr[data-criterion="gz.gz_max"]'))
    cell = gz_group.locator(f'td[data-hull="{model_one}"]')
    ours = next(r for r in ref["rows"] if r["criterion"] == "gz.gz_max")["ours"][str(model_one)]
    assert cell.locator(".cmp-ref-paper").inner_text() == "0.05360"
    assert float(cell.locator(".cmp-ref-ours").inner_text().split()[0]) == pytest.approx(ours, rel=5e-4)
    assert ref["rows"][1]["difference"][:30] in gz_group.locator("tr.cmp-ref-why").inner_text()
    assert ref["paper_winner"] == model_one
    for name in ("report.html", "report.pdf", "export.xlsx"):
        assert page.locator(f'#cmp-downloads a[href="/api/v1/comparisons/{cid}/{name}"]').count() == 1
    assert_no_js_errors(page)
