"""The plan-view track of a manoeuvre study's iteration (``iterations[i].tracks``) in Chromium.

The studies are made as in test_manoeuvre_study_view.py (POST /api/v1/synth, then POST
/api/v1/studies, for speed), here a 35° turning circle of the demo KVLCC2 at 7.97 m/s with the
yaw damping hidden (manoeuvre.yaw_damping, n_r_scale = 1.3, so the model's circle differs from
the measured one), heading noise σ 0.2 deg, seed 1; its record carries x_m, y_m. A second study
holds two records of that turn: one labelled with markup (user text that reaches Plotly) and one
whose CSV has its x_m, y_m columns removed. The roll-decay page is the demo containership decay
the server seeds. Plotted data are checked against the API's own (==, no tolerance).
"""

from __future__ import annotations

import httpx
import pytest

from .conftest import assert_no_js_errors
from .test_manoeuvre_study_view import api, wait_job

pytestmark = pytest.mark.browser

COND = {"loading": {"draft_m": 20.8, "KG_m": 18.76}, "speed_mps": 7.97, "manoeuvre_type": "turning", "rudder_deg": 35}
HIDDEN = {"manoeuvre.yaw_damping": {"n_r_scale": 1.3}}
HOSTILE = '<b style="font-size:60px">A&B</b> 100%{x}'
BARE = "no position"
DECAY = "Containership roll decay with two hidden effects"


def plot_data(page, plot_id: str) -> list[dict]:
    """The plot's traces as Plotly holds them: name, x, y."""
    return page.evaluate(
        "(id) => document.getElementById(id).data.map((d) => ({name: d.name, x: Array.from(d.x), y: Array.from(d.y)}))",
        plot_id)


def make_study(base_url: str, body: dict) -> int:
    r = httpx.post(f"{base_url}/api/v1/studies", timeout=30, json=body)
    assert r.status_code == 201, r.text
    assert wait_job(base_url, r.json()["job_id"], 240)["status"] == "succeeded"
    return r.json()["id"]


def without_position(csv_text: str) -> str:
    """The CSV without its x_m and y_m columns."""
    rows = [line.split(",") for line in csv_text.strip().splitlines()]
    keep = [i for i, name in enumerate(rows[0]) if name not in ("x_m", "y_m")]
    assert len(keep) == len(rows[0]) - 2, rows[0]
    return "\n".join(",".join(row[i] for i in keep) for row in rows) + "\n"


@pytest.fixture(scope="module")
def turn(base_url) -> dict:
    """The turning-circle record (CSV) and its one-record study: {hull_id, csv, id}."""
    hull = next(x for x in api(base_url, "/hulls")["hulls"] if x["name"].startswith("KVLCC2"))
    r = httpx.post(f"{base_url}/api/v1/synth", timeout=30, json={
        "hull_id": hull["id"], "kind": "manoeuvre", "conditions": COND, "hidden": HIDDEN, "noise_std": 0.2, "seed": 1})
    assert r.status_code == 202, r.text
    synth = wait_job(base_url, r.json()["job_id"], 120)
    assert synth["status"] == "succeeded", synth.get("error")
    csv_text = httpx.get(f"{base_url}/api/v1/jobs/{synth['job_id']}/result.csv", timeout=30).text
    assert {"x_m", "y_m"} <= set(csv_text.splitlines()[0].split(","))
    sid = make_study(base_url, {"hull_id": hull["id"], "kind": "manoeuvre", "conditions": COND,
                                "measurements_csv": csv_text, "name": "KVLCC2 35° turn, yaw damping hidden"})
    return {"hull_id": hull["id"], "csv": csv_text, "id": sid}


def open_track(page, study_id: int) -> None:
    page.goto(f"/#/studies/{study_id}/0")
    page.wait_for_selector('#st-track-plot[data-ready="1"]', timeout=180_000)


def test_track_plot_is_the_apis_tracks_in_plan_view(page, base_url, turn):
    """Iteration 0 of the turning-circle study. Checks: a "Track (plan view)" card whose plot holds
    exactly two traces, "measured" and "model"; the model trace's horizontal data equal the API's
    tracks[0].model_y_m and its vertical data tracks[0].model_x_m (x along the approach course is
    drawn up, y to starboard to the right), the measured trace likewise measured_y_m /
    measured_x_m; the axes are titled "y, to starboard of the approach course [m]" (horizontal) and
    "x, along the approach course [m]" (vertical), the vertical one scale-anchored to the
    horizontal at ratio 1, and the drawn plot area shows one metre at the same length on both
    axes; the start is marked at the record's first position; no "no x_m, y_m" note; the turn to
    starboard goes right (y > 0). Fails if the page swaps or transforms the coordinates, drops a
    track, squashes the circle or labels the axes without their frame and unit."""
    open_track(page, turn["id"])
    it0 = api(base_url, f"/studies/{turn['id']}")["iterations"][0]
    (track,) = it0["tracks"]
    assert "label" not in track and track["measured_x_m"] is not None
    assert page.inner_text("#st-track h3") == "Track (plan view)"

    data = plot_data(page, "st-track-plot")
    assert [d["name"] for d in data] == ["measured", "model"]
    measured, model = data
    assert model["x"] == track["model_y_m"] and model["y"] == track["model_x_m"]
    assert measured["x"] == track["measured_y_m"] and measured["y"] == track["measured_x_m"]
    assert max(v for v in track["measured_y_m"] if v is not None) > 0  # a starboard turn: to the right

    layout = page.evaluate("(() => { const l = document.getElementById('st-track-plot').layout;"
                           " return {x: l.xaxis.title.text, y: l.yaxis.title.text, anchor: l.yaxis.scaleanchor,"
                           " ratio: l.yaxis.scaleratio, starts: (l.annotations || []).map((a) => [a.x, a.y, a.text])}; })()")
    assert (layout["x"], layout["y"]) == ("y, to starboard of the approach course [m]", "x, along the approach course [m]")
    assert layout["anchor"] == "x" and layout["ratio"] == 1
    # As drawn: metres per pixel equal on both axes (Plotly's full layout, after the 1:1 constraint).
    scale = page.evaluate("(() => { const f = document.getElementById('st-track-plot')._fullLayout;"
                          " const px = (a) => (a.range[1] - a.range[0]) / a._length; return [px(f.xaxis), px(f.yaxis)]; })()")
    assert scale[0] == pytest.approx(scale[1], rel=0.01)
    ((sx, sy, text),) = layout["starts"]
    assert (sx, sy) == (track["measured_y_m"][0], track["measured_x_m"][0])
    assert text.startswith("start")
    assert page.locator("#st-track-note").count() == 0
    assert_no_js_errors(page)


def test_two_records_label_each_track_and_say_which_has_no_position(page, base_url, turn):
    """A study of two records of the turn: one labelled with markup, one without x_m, y_m.
    Checks: the first record has a measured and a model trace named "<label>: measured" and
    "<label>: model", the label shown literally in the legend (no <b> element, no style from it);
    the second record has a model trace only and the note says "no position: the record has no
    x_m, y_m: model track only"; each model trace equals its record's model_y_m / model_x_m.
    Fails if user text becomes markup in the legend, if a record's track is lost or if the missing
    positions are drawn or not said."""
    sid = make_study(base_url, {"hull_id": turn["hull_id"], "kind": "manoeuvre", "name": "turn, two records", "records": [
        {"label": HOSTILE, "conditions": COND, "measurements_csv": turn["csv"]},
        {"label": BARE, "conditions": COND, "measurements_csv": without_position(turn["csv"])}]})
    open_track(page, sid)
    tracks = api(base_url, f"/studies/{sid}")["iterations"][0]["tracks"]
    assert [t["label"] for t in tracks] == [HOSTILE, BARE]
    assert tracks[1]["measured_x_m"] is None

    data = plot_data(page, "st-track-plot")
    assert len(data) == 3
    legend = page.evaluate("() => Array.from(document.querySelectorAll('#st-track-plot .legendtext')).map((e) => e.textContent)")
    assert legend == [f"{HOSTILE}: measured", f"{HOSTILE}: model", f"{BARE}: model"]
    assert page.locator("#st-track-plot .legend b").count() == 0
    for t, d in zip(tracks, [data[1], data[2]]):
        assert d["x"] == t["model_y_m"] and d["y"] == t["model_x_m"]
    assert data[0]["x"] == tracks[0]["measured_y_m"]
    assert page.inner_text("#st-track-note") == f"{BARE}: the record has no x_m, y_m: model track only"
    assert_no_js_errors(page)


def test_roll_decay_page_has_no_track(page, base_url):
    """The seeded roll-decay demo study: its iteration's tracks are null and the page draws its
    overlay and residual but no track card. Fails if the track card shows for a kind without
    positions."""
    study = next(s for s in api(base_url, "/studies")["studies"] if s["name"] == DECAY)
    page.goto(f"/#/studies/{study['id']}/0")
    page.wait_for_selector('#st-residual-plot[data-ready="1"]', timeout=180_000)
    assert api(base_url, f"/studies/{study['id']}")["iterations"][0]["tracks"] is None
    assert page.locator("#st-track-plot").count() == 0 and page.locator("#st-track").count() == 0
    assert_no_js_errors(page)
