"""A designer's choice among hulls: criteria normalised over the compared hulls, weighted, ranked,
and how far each weight may move before the winner changes (seed 002, Tables 4 and 5).

Each scored criterion is normalised to [0, 1] over the hulls (min-max: the best hull 1, the worst
0, all equal: 1). A weight belongs to a criterion or to a group of criteria (``stability``,
``resistance``, ``seakeeping``); a group's weight multiplies the mean normalised score of its rows
that have no weight of their own. A hull's score is sum(w_k S_k) / sum(w_k), in [0, 1].

Holding the other weights, the winner W stays ahead of hull h while
``(A_W - A_h) + w (S_W - S_h) >= 0`` (A: the other weights' sums; the denominator is common and
positive), linear in ``w``: the range is solved exactly, not by sampling.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

BETTER = ("higher", "lower")


@dataclass(frozen=True)
class Row:
    criterion: str
    group: str
    unit: str
    #: ``higher`` or ``lower`` is better; None: shown, not scored (e.g. a peak's frequency).
    better: str | None
    values: dict[int, float | None]


@dataclass(frozen=True)
class Term:
    """One weight: its key, its value, and each hull's normalised score under it (0 to 1)."""

    key: str
    weight: float
    scores: dict[int, float]


def normalised(row: Row, hulls: list[int]) -> dict[int, float]:
    """The row's values on [0, 1], 1 the best; a hull without a value scores 0."""
    known = {h: v for h, v in row.values.items() if v is not None and math.isfinite(v) and h in hulls}
    if not known:
        return {h: 0.0 for h in hulls}
    lo, hi = min(known.values()), max(known.values())
    out = {}
    for h in hulls:
        v = known.get(h)
        if v is None:
            out[h] = 0.0
        elif hi == lo:
            out[h] = 1.0
        else:
            out[h] = (v - lo) / (hi - lo) if row.better == "higher" else (hi - v) / (hi - lo)
    return out


def terms(rows: list[Row], hulls: list[int], weights: dict[str, float]) -> list[Term]:
    """The weights as terms. Every scored row belongs to its own weight if ``weights`` names it,
    else to its group's (default 1 per group present)."""
    scored = [r for r in rows if r.better in BETTER]
    own = {r.criterion for r in scored if r.criterion in weights}
    out = []
    for r in scored:
        if r.criterion in own:
            out.append(Term(r.criterion, float(weights[r.criterion]), normalised(r, hulls)))
    groups: dict[str, list[Row]] = {}
    for r in scored:
        if r.criterion not in own:
            groups.setdefault(r.group, []).append(r)
    for group, members in groups.items():
        per_row = [normalised(r, hulls) for r in members]
        mean = {h: sum(s[h] for s in per_row) / len(per_row) for h in hulls}
        out.append(Term(group, float(weights.get(group, 1.0)), mean))
    return out


def scores(weight_terms: list[Term], hulls: list[int]) -> dict[int, float]:
    total = sum(t.weight for t in weight_terms)
    if total <= 0:
        return {h: 0.0 for h in hulls}
    return {h: sum(t.weight * t.scores[h] for t in weight_terms) / total for h in hulls}


def ranking(weight_terms: list[Term], hulls: list[int]) -> list[dict]:
    """[{hull_id, score, rank}] best first; equal scores share a rank; ties keep the given order."""
    s = scores(weight_terms, hulls)
    ordered = sorted(hulls, key=lambda h: -s[h])
    out, previous, rank = [], None, 0
    for i, h in enumerate(ordered):
        if previous is None or not math.isclose(s[h], previous, rel_tol=1e-12, abs_tol=1e-12):
            rank = i + 1
        previous = s[h]
        out.append({"hull_id": h, "score": s[h], "rank": rank})
    return out


def sensitivity(weight_terms: list[Term], hulls: list[int]) -> list[dict]:
    """For each weight: the interval [min_weight, max_weight] (None: unbounded) over which the
    present winner stays first, the others held."""
    if len(hulls) < 2 or not weight_terms:
        return []
    winner = ranking(weight_terms, hulls)[0]["hull_id"]
    out = []
    for k, term in enumerate(weight_terms):
        others = [t for j, t in enumerate(weight_terms) if j != k]
        lo, hi = 0.0, math.inf
        for h in hulls:
            if h == winner:
                continue
            a = sum(t.weight * (t.scores[winner] - t.scores[h]) for t in others)
            b = term.scores[winner] - term.scores[h]
            # a + w b >= 0 for w >= 0
            if b > 0:
                lo = max(lo, -a / b)
            elif b < 0:
                hi = min(hi, -a / b)
            elif a < 0:
                lo, hi = math.inf, -math.inf  # never ahead of h through this weight alone
        feasible = lo <= hi
        out.append({"weight": term.key, "value": term.weight, "winner": winner,
                    "min_weight": lo if feasible else None,
                    "max_weight": (None if hi == math.inf else hi) if feasible else None,
                    "holds": feasible})
    return out


def evaluate(rows: list[Row], hulls: list[int], weights: dict[str, float]) -> dict:
    """The weights as used, the ranking and its sensitivity, for rows and the designer's weights."""
    weight_terms = terms(rows, hulls, weights)
    return {"weights": [{"key": t.key, "weight": t.weight} for t in weight_terms],
            "ranking": ranking(weight_terms, hulls), "sensitivity": sensitivity(weight_terms, hulls)}


def rows_of(result_rows: list[dict]) -> list[Row]:
    """:class:`Row` objects back from a comparison result's rows (hull ids as JSON keys)."""
    return [Row(r["criterion"], r["group"], r["unit"], r["better"],
                {int(h): v for h, v in (r.get("values") or {}).items()}) for r in result_rows]
