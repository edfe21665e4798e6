"""The designer's ranking (``hullab.design.ranking``): min-max normalisation, weighted scores,
shared ranks, and the exact weight ranges over which the winner stays first.

References: hand calculation for a three-hull, two-criterion case (exact fractions), and for
random cases an independent brute-force sweep of each weight (the winner recomputed on a fine
grid) that must agree with the closed-form interval to the grid's step.
"""

from __future__ import annotations

import random

import pytest

from hullab.design.ranking import Row, evaluate, normalised, ranking, sensitivity, terms

HULLS = [1, 2, 3]
A = Row("a", "stability", "m", "higher", {1: 10.0, 2: 0.0, 3: 5.0})
B = Row("b", "resistance", "N", "lower", {1: 4.0, 2: 0.0, 3: 2.0})


def test_min_max_normalisation_by_hand():
    assert normalised(A, HULLS) == {1: 1.0, 2: 0.0, 3: 0.5}
    assert normalised(B, HULLS) == {1: 0.0, 2: 1.0, 3: 0.5}
    flat = Row("c", "x", "-", "higher", {1: 2.0, 2: 2.0, 3: None})
    assert normalised(flat, HULLS) == {1: 1.0, 2: 1.0, 3: 0.0}  # equal: all best; missing: 0


def test_scores_ranks_and_sensitivity_by_hand():
    """Weights a = 2, b = 1: scores h1 = 2/3, h2 = 1/3, h3 = 1/2. h1 stays first while
    w_a >= 1 (against h2 and h3 alike) and while w_b <= 2."""
    t = terms([A, B], HULLS, {"a": 2.0, "b": 1.0})
    r = ranking(t, HULLS)
    assert [x["hull_id"] for x in r] == [1, 3, 2]
    assert [x["score"] for x in r] == pytest.approx([2 / 3, 1 / 2, 1 / 3], abs=1e-15)
    s = {x["weight"]: x for x in sensitivity(t, HULLS)}
    assert s["a"]["winner"] == 1 and s["a"]["min_weight"] == pytest.approx(1.0) and s["a"]["max_weight"] is None
    assert s["b"]["min_weight"] == 0.0 and s["b"]["max_weight"] == pytest.approx(2.0)


def test_group_weight_is_the_mean_of_its_rows_and_a_row_weight_takes_the_row_out():
    a2 = Row("a2", "stability", "deg", "higher", {1: 0.0, 2: 1.0, 3: 1.0})
    shown = Row("f", "stability", "rad/s", None, {1: 9.0, 2: 1.0, 3: 5.0})  # not scored
    grouped = {t.key: t for t in terms([A, a2, shown, B], HULLS, {"stability": 3.0})}
    assert set(grouped) == {"stability", "resistance"}
    assert grouped["stability"].weight == 3.0 and grouped["resistance"].weight == 1.0
    assert grouped["stability"].scores == pytest.approx({1: 0.5, 2: 0.5, 3: 0.75})
    own = {t.key: t for t in terms([A, a2, B], HULLS, {"a2": 5.0})}
    assert set(own) == {"a2", "stability", "resistance"} and own["stability"].scores == normalised(A, HULLS)


def test_ties_share_a_rank():
    t = terms([Row("x", "g", "-", "higher", {1: 1.0, 2: 1.0, 3: 0.0})], HULLS, {})
    assert [(x["hull_id"], x["rank"]) for x in ranking(t, HULLS)] == [(1, 1), (2, 1), (3, 3)]


def _winner(rows, hulls, weights):
    return evaluate(rows, hulls, weights)["ranking"][0]["hull_id"]


@pytest.mark.parametrize("seed", range(12))
def test_closed_form_ranges_agree_with_a_brute_force_sweep(seed):
    rng = random.Random(seed)
    hulls = [1, 2, 3, 4]
    rows = [Row(f"r{i}", f"g{i}", "-", rng.choice(["higher", "lower"]),
                {h: rng.uniform(0, 10) for h in hulls}) for i in range(3)]
    weights = {f"g{i}": rng.uniform(0.2, 3.0) for i in range(3)}
    out = evaluate(rows, hulls, weights)
    winner = out["ranking"][0]["hull_id"]
    step = 0.01
    for s in out["sensitivity"]:
        grid = [i * step for i in range(0, 2001)]  # 0 .. 20
        keeps = [w for w in grid if _winner(rows, hulls, {**weights, s["weight"]: w}) == winner]
        lo = s["min_weight"]
        hi = s["max_weight"] if s["max_weight"] is not None else 20.0
        assert s["min_weight"] <= weights[s["weight"]] <= (s["max_weight"] or float("inf"))
        assert min(keeps) == pytest.approx(lo, abs=step) and max(keeps) == pytest.approx(min(hi, 20.0), abs=step)
