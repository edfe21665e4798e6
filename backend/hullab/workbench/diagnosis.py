"""Diagnosis: which change to the model does the measurement ask for?

:func:`diagnose` is the one entry point (tests, the ``study_diagnose`` job, the benchmarks):
it fits the current model, refits every move of :mod:`.moves` (add a candidate, remove an
included effect, replace one by a look-alike, then the best two additions jointly) and
:func:`conclude` scores them on one criterion, the BIC on an effective sample size
(:mod:`.evidence`), against the current model:

* Delta BIC = BIC(current) - BIC(after the move), positive when the move earns its parameters;
* the share of the residual an addition explains, 1 - RSS(after)/RSS(current);
* rejections: a parameter of an added effect on its physical bound (the data push it outside
  what is physical, or to "absent"), or one that cannot be told apart from another
  (|correlation| > ``CORRELATION_LIMIT``, e.g. lift damping vs linear damping at one speed).

An addition or a replacement is significant above ``BIC_THRESHOLD`` (additions must also explain
more than ``SHARE_THRESHOLD`` of the residual); a removal above ``REMOVE_THRESHOLD`` (the effect
no longer earns its parameters); a joint addition must beat the best single one by
``BIC_THRESHOLD``. The ``recommendation`` is the best significant move; moves within ``TIE_BIC``
of it (an evidence ratio under e^3 = 20) are ``alternatives`` the data cannot choose between, and
then the preferred one is the physically plausible one (:meth:`KindModel.doubtful`), then the one
with fewer parameters, then the catalog's order (the textbook form first). A move back to a model
the study has already left (``history``) is never recommended, so following the recommendations
cannot cycle.

Verdicts: ``missing_effect`` (a clear recommendation that adds physics),
``missing_effect_not_separable`` (a clear residual, but the candidates that explain it cannot be
told apart, or its size cannot be told apart from the base model's parameters: the catalog says
what measurement would separate them), ``no_significant_missing_effect``.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from . import evidence
from .catalog import EFFECTS, get_effect
from .fitting import FitResult, fit, parameters_for
from .model import KindModel
from .moves import Move, first_moves, fit_move, look_alikes

log = logging.getLogger(__name__)

BIC_THRESHOLD = 10.0
REMOVE_THRESHOLD = 2.0
SHARE_THRESHOLD = 0.05
TIE_BIC = 6.0
CORRELATION_LIMIT = 0.999
MAX_SIGNATURE_POINTS = 800
_KIND_ORDER = {"add": 0, "replace": 1, "remove": 2, "joint": 3}


def diagnose(model: KindModel, prep, effects: tuple[str, ...] = (), start: dict | None = None,
             history: list[list[str]] | None = None, progress=None) -> dict:
    """Fit ``effects``, every move from them, and conclude (see the module docstring).
    ``history``: the effects of the study's earlier iterations, oldest first."""
    with np.errstate(all="ignore"):
        current = fit(model, prep, tuple(effects), start=start)
    moves = first_moves(model, prep, current.effects)
    fits = {}
    for i, move in enumerate(moves):
        if progress:
            progress(i / (len(moves) + 1), f"fitting {move.kind} {' '.join(move.add + move.remove)}")
        fits[move.key] = safe_fit(model, prep, current, move)
    return conclude(model, prep, current, moves, fits, history)


def follow_recommendations(model: KindModel, prep, effects: tuple[str, ...] = (), max_steps: int = 8) -> list[dict]:
    """Diagnose, apply the recommended move, repeat until there is none (or ``max_steps``):
    what a user clicking the recommendation does. Returns the diagnoses in order; the last one's
    ``current.effects`` is the final model."""
    history: list[list[str]] = []
    steps: list[dict] = []
    start = None
    for _ in range(max_steps):
        d = diagnose(model, prep, tuple(effects), start=start, history=history)
        steps.append(d)
        if d["recommended_move"] is None:
            break
        history.append(list(effects))
        effects, start = tuple(d["recommended_move"]["effects"]), d["current"]["values"]
    return steps


def safe_fit(model: KindModel, prep, current: FitResult, move: Move) -> FitResult | str:
    """The move's fit, or why it failed (one failing move must not sink the diagnosis)."""
    try:
        with np.errstate(all="ignore"):
            return fit_move(model, prep, current, move)
    except Exception as exc:
        log.warning("fitting move %s failed", move.key, exc_info=True)
        return f"{type(exc).__name__}: {exc}"


def conclude(model: KindModel, prep, current: FitResult, moves: list[Move], fits: dict[str, FitResult | str],
             history: list[list[str]] | None = None, refit=True) -> dict:
    """Score the fitted moves, add the joint move (fitted here unless ``refit`` is False) and
    return the report: ``verdict``, ``summary``, ``recommendation``, ``alternatives``, ``moves``,
    ``candidates`` (the additions, best first), ``indistinguishable``, ``evidence``."""
    moves = list(moves)
    rows = _score_all(model, prep, current, moves, fits, history)
    joint = _joint_move(rows)
    if joint is not None and refit:
        moves.append(joint)
        fits = {**fits, joint.key: safe_fit(model, prep, current, joint)}
        rows = _score_all(model, prep, current, moves, fits, history)
    return _report(model, prep, current, rows)


# ---- scoring -------------------------------------------------------------------------------------

def _score_all(model, prep, current, moves, fits, history) -> list[dict]:
    ok = [f for f in fits.values() if isinstance(f, FitResult)]
    best = min([current, *ok], key=lambda f: f.rss)
    n_eff = evidence.effective_size(best.residual, getattr(prep, "segments", None))
    rows = [_score(model, prep, current, m, fits.get(m.key, "not fitted"), n_eff, history) for m in moves]
    singles = [r["delta_bic"] for r in rows if r["move"] == "add" and r["rejected"] is None
               and r["delta_bic"] is not None]
    for r in rows:
        if r["move"] == "joint" and r["significant"] and r["delta_bic"] < max(singles, default=0) + BIC_THRESHOLD:
            r["significant"] = False
            r["explanation"] += (" Not recommended: it does not beat the best single addition by "
                                 f"{BIC_THRESHOLD:g}; add one at a time.")
    return rows


def _owned(model, prep, fitres: FitResult, effect_ids) -> tuple[list[str], dict[str, str]]:
    _, owner = parameters_for(model, prep, fitres.effects)
    return [p.name for p in fitres.parameters if owner.get(p.name) in effect_ids], owner


def _unidentifiable(fitres: FitResult, own: list[str]) -> str | None:
    names = [p.name for p in fitres.parameters]
    for i, a in enumerate(names):
        if a not in own:
            continue
        for j, b in enumerate(names):
            if i != j and abs(fitres.correlation[i, j]) > CORRELATION_LIMIT:
                return f"{a} and {b} are {fitres.correlation[i, j]:+.4f} correlated"
    return None


def _added_when(history: list[list[str]] | None, effect_id: str, current: tuple[str, ...]) -> str:
    """When ``effect_id`` entered the model, and what has been added since."""
    if not history:
        return f"{get_effect(effect_id).title.lower()} is in the model"
    for i, effects in enumerate([*history, list(current)]):
        if effect_id in effects:
            before = history[i - 1] if i > 0 else []
            since = [get_effect(e).title.lower() for e in current if e not in before and e != effect_id]
            had = ", ".join(get_effect(e).title.lower() for e in before if e != effect_id) or "the base model only"
            text = f"{get_effect(effect_id).title.lower()} was chosen at iteration {i}, while the model had {had}"
            return text + (f"; since then {', '.join(since)} joined" if since else "")
    return f"{get_effect(effect_id).title.lower()} is in the model"


def _score(model, prep, current: FitResult, move: Move, cand, n_eff: float, history) -> dict:
    titles = " + ".join(get_effect(e).title for e in move.add) or None
    effects = list(move.effects(current.effects))
    row = {"move": move.kind, "add": list(move.add), "remove": list(move.remove), "effects": effects,
           "title": titles or "remove " + " + ".join(get_effect(e).title for e in move.remove),
           "delta_bic": None, "score": None, "significant": False, "rejected": None, "doubtful": None,
           "revisits": None, "fitted": {}, "fitted_parameters": []}
    visited = [i for i, h in enumerate(history or []) if list(h) == effects]
    if visited:
        row["revisits"] = visited[-1]
    if isinstance(cand, str):
        row.update(rejected=f"fit failed: {cand}", explanation=f"The fit failed: {cand}.")
        return row
    n = current.n
    dbic = evidence.bic(current.rss, n, current.k, n_eff) - evidence.bic(cand.rss, n, cand.k, n_eff)
    share = 1.0 - cand.rss / current.rss if current.rss > 0 else 0.0
    inflate = math.sqrt(n / max(n_eff, 1.0))
    own, owner = _owned(model, prep, cand, move.add)
    rejected = None
    on_bound = [p for p in cand.at_bound if p in own]
    if on_bound:
        rejected = (f"fitted {', '.join(on_bound)} landed on the physical bound: the data do not support "
                    "this effect within physical values")
    elif (why := _unidentifiable(cand, own)) is not None:
        rejected = f"not identifiable from this data ({why})"
    if move.kind == "remove":
        significant = dbic > REMOVE_THRESHOLD
    else:
        significant = rejected is None and dbic > BIC_THRESHOLD and (move.kind == "replace" or share > SHARE_THRESHOLD)
    doubtful = next((w for e in move.add if (w := model.doubtful(prep, e))), None)
    rows_p = [dict(r, stderr=None if r["stderr"] is None else r["stderr"] * inflate)
              for r in cand.parameter_rows(owner) if r["name"] in own]
    # more parameters can only lower the least-squares optimum: a higher RMSE means the fit did not reach it
    worse = move.kind != "remove" and cand.rmse > current.rmse * (1 + 1e-9)
    row.update(delta_bic=dbic, score=dbic, explained_share=share, rmse_before=current.rmse, rmse_after=cand.rmse,
               n_effective=n_eff, significant=significant, rejected=rejected, doubtful=doubtful, worse_fit=worse,
               fitted={p: cand.values[p] for p in own}, fitted_parameters=rows_p, _fit=cand)
    row["explanation"] = _explain(model, current, move, row, n, n_eff, history)
    return row


def _value_text(p: dict) -> str:
    unit = "" if p["unit"] in ("-", "") else f" {p['unit']}"
    sd = p.get("stderr")
    return f"{p['name']} = {p['value']:.4g}" + (f" ± {sd:.2g}" if sd is not None else "") + unit


def _explain(model, current: FitResult, move: Move, row: dict, n: int, n_eff: float, history) -> str:
    fitted = ", ".join(_value_text(p) for p in row["fitted_parameters"]) or "no free parameter"
    change = (f"the RMSE goes from {current.rmse:.4g} to {row['rmse_after']:.4g} {model.y_unit}; "
              f"ΔBIC = {row['delta_bic']:.1f}. {evidence.describe(n, n_eff)}.")
    if move.kind == "add":
        effect = get_effect(move.add[0])
        text = (f"What the residual shows: {effect.signature}. The effect: {effect.physics}. Added and refitted "
                f"({fitted}), it explains {100 * row['explained_share']:.1f} % of the residual sum of squares: "
                + change)
    elif move.kind == "joint":
        text = (f"Added together ({fitted}), {' and '.join(get_effect(e).title.lower() for e in move.add)} "
                f"explain {100 * row['explained_share']:.1f} % of the residual: " + change)
    elif move.kind == "replace":
        old, new = get_effect(move.remove[0]), get_effect(move.add[0])
        verb = "fits better" if row["delta_bic"] > 0 else "does not fit better"
        text = (f"{new.title} in place of {old.title.lower()}: {_added_when(history, old.id, current.effects)}. "
                f"With the model as it is now, {new.title.lower()} {verb} ({fitted}): " + change)
    else:
        effect = get_effect(move.remove[0])
        verdict = ("it no longer earns its parameters: remove it" if row["significant"]
                   else "it still earns its parameters")
        text = f"Without {effect.title.lower()} the model is refitted: {change} {verdict[0].upper() + verdict[1:]}."
    if row.get("worse_fit"):
        text += (" This makes the fit worse: with its parameters free the model contains the current one, so "
                 "the refit stopped short (a bound or a local minimum), and the move is not offered.")
    if row["rejected"]:
        text += f" Rejected: {row['rejected']}."
    elif not row["significant"] and move.kind != "remove":
        text += " Not significant: the improvement is within what noise or correlated error would give."
    if row["doubtful"]:
        text += f" Physically doubtful here: {row['doubtful']}."
    if row["revisits"] is not None:
        text += f" This is the model of iteration {row['revisits']}, which the study has already left."
    return text


def _joint_move(rows: list[dict]) -> Move | None:
    """The best two additions together (an effect pushed to a bound while the other is missing may
    be physical beside it; unidentifiable ones are left out). Always fitted: it is the fullest model
    near the current one, so its residual is the best estimate of the noise's correlation; it is
    recommended only when it beats the best single addition clearly (:func:`_score_all`). Each of
    the two may give way to a look-alike within the tie that physics prefers (the textbook form:
    quadratic before cubic damping), as the single moves do."""
    adds = sorted((r for r in rows if r["move"] == "add" and r["delta_bic"] is not None
                   and not (r["rejected"] or "").startswith("not identifiable")), key=lambda r: -r["delta_bic"])
    if len(adds) < 2:
        return None
    members = [adds[0], adds[1]]
    ids = [r["add"][0] for r in adds]
    for i, best in enumerate(members):  # a look-alike as good by this data and preferred by physics
        other = members[1 - i]["add"][0]
        kin = [r for r in adds if r["add"][0] != other and r["delta_bic"] >= best["delta_bic"] - TIE_BIC
               and (r is best or r["add"][0] in look_alikes(best["add"][0], ids))]
        members[i] = min(kin, key=_preference)
    pair = tuple(e for e in EFFECTS if e in (members[0]["add"][0], members[1]["add"][0]))
    return Move("joint", pair, ())


# ---- the report ----------------------------------------------------------------------------------

def _preference(row: dict) -> tuple:
    order = list(EFFECTS)
    first = min((order.index(e) for e in row["add"]), default=len(order))
    return (row["doubtful"] is not None, len(row["effects"]) + len(row["fitted"]), _KIND_ORDER[row["move"]], first)


def _thin(a: np.ndarray, n: int = MAX_SIGNATURE_POINTS) -> list[float]:
    a = np.asarray(a, dtype=float)
    step = max(1, int(math.ceil(a.size / n)))
    return [float(f"{v:.6g}") for v in a[::step]]


def _separate_by(a: list[str], b: list[str]) -> str:
    """The catalog's separating measurement between any effect of ``a`` and any of ``b`` (which may
    name a base-model parameter such as ``base.linear_damping``)."""
    for x in a:
        for y in b:
            hint = EFFECTS[x].separated_by.get(y) or (EFFECTS[y].separated_by.get(x) if y in EFFECTS else None)
            if hint:
                return hint
    return "a measurement over a wider range of the regime variable, or a second record in other conditions"


def _measurable(effects: list[str]) -> list[str]:
    """Of ``effects`` (once each), those whose size can be measured directly (the catalog's ``measured_by``)."""
    return [e for e in dict.fromkeys(effects) if EFFECTS[e].measured_by]


def _apart_text(effects: list[str]) -> str:
    """How to measure each of ``effects`` apart, as clauses joined by "; or"."""
    return "; or ".join(f"measure {EFFECTS[e].title.lower()} apart ({EFFECTS[e].measured_by}) and enter it as "
                        f"conditions.measured_effects" for e in effects)


def _public(row: dict) -> dict:
    return {k: v for k, v in row.items() if not k.startswith("_")}


def _report(model: KindModel, prep, current: FitResult, rows: list[dict]) -> dict:
    x = prep.measurement.x
    eligible = [r for r in rows if r["significant"] and r["revisits"] is None]
    recommendation, alternatives = {"add": [], "remove": []}, []
    chosen = None
    if eligible:
        top = max(r["delta_bic"] for r in eligible)
        tied = [r for r in eligible if r["delta_bic"] >= top - TIE_BIC]
        chosen = min(tied, key=_preference)
        alternatives = [r for r in tied if r is not chosen]
        recommendation = {"add": list(chosen["add"]), "remove": list(chosen["remove"])}
    else:  # nothing to gain: are other forms of an included effect just as good?
        alternatives = [r for r in rows if r["move"] == "replace" and r["rejected"] is None
                        and r["revisits"] is None and r["delta_bic"] is not None and r["delta_bic"] > -TIE_BIC]

    adds = [r for r in rows if r["move"] == "add"]
    adds.sort(key=lambda r: (not r["significant"], r["rejected"] is not None, -(r["score"] or -math.inf)))
    ties = []
    for other in alternatives if chosen is not None else []:
        if chosen["move"] == "remove" or other["move"] == "remove":
            continue
        apart = float(np.sqrt(np.mean((chosen["_fit"].compared - other["_fit"].compared) ** 2)))
        ties.append({"effects": [*chosen["add"], *other["add"]], "moves": [_move_text(chosen), _move_text(other)],
                     "delta_bic_difference": chosen["delta_bic"] - other["delta_bic"],
                     "prediction_difference": apart,
                     "separate_by": _separate_by(chosen["add"] or chosen["remove"], other["add"] or other["remove"])})
    # a tie leaves the sum of look-alikes measured, not its split: what can be measured directly of
    # the tied effects and their look-alikes among the candidates settles it (conditions.measured_effects)
    unsettled = [e for t in ties for e in t["effects"]]
    if chosen is None:
        unsettled += [e for r in alternatives for e in r["add"] + r["remove"]]
    pool = [r["add"][0] for r in adds]
    measure_apart = _measurable(unsettled + [o for e in unsettled for o in look_alikes(e, pool)])
    hidden_size = [r for r in adds if r["rejected"] and r["rejected"].startswith("not identifiable")
                   and (r["delta_bic"] or 0) > BIC_THRESHOLD and r["explained_share"] > SHARE_THRESHOLD]

    if chosen is not None and chosen["move"] != "remove":
        verdict = "missing_effect_not_separable" if ties else "missing_effect"
        summary = f"Recommended: {_move_text(chosen)} (ΔBIC {chosen['delta_bic']:.0f}"
        if chosen["move"] in ("add", "joint"):
            summary += f", {100 * chosen['explained_share']:.0f} % of the residual"
        summary += ")."
        if chosen["doubtful"]:
            summary += f" Physically doubtful: {chosen['doubtful']}."
        if ties:
            summary += (" The data cannot choose between it and " + "; ".join(t["moves"][1] for t in ties)
                        + " (choose one): " + "; ".join(t["separate_by"] for t in ties)
                        + (f"; or {_apart_text(measure_apart)}" if measure_apart else "") + ".")
    elif hidden_size:
        r = hidden_size[0]
        verdict = "missing_effect_not_separable"
        summary = (f"{r['title']} ({r['add'][0]}) would explain {100 * r['explained_share']:.0f} % of the "
                   f"residual, but its size cannot be told apart from the model's other parameters "
                   f"({r['rejected'].removeprefix('not identifiable from this data ')}): "
                   f"{_separate_by(r['add'], ['base.linear_damping', *EFFECTS])}.")
    else:
        verdict = "no_significant_missing_effect"
        summary = ("No candidate effect improves the fit by more than noise or correlated error would: the residual "
                   "is consistent with the measurement's noise or with physics outside the catalog.")
        if chosen is not None:
            summary += f" Recommended: {_move_text(chosen)} (it no longer earns its parameters)."
        for r in alternatives:
            summary += (f" Just as good (ΔBIC {r['delta_bic']:+.1f}, choose by physics): {_move_text(r)}; "
                        f"to separate them, {_separate_by(r['add'], r['remove'])}.")
        if measure_apart:
            summary += f" Or {_apart_text(measure_apart)}."
    for r in adds:
        if "_fit" in r:
            r["signature"] = {"x": _thin(x), "residual": _thin(current.residual),
                              "correction": _thin(r["_fit"].compared - current.compared),
                              "x_name": model.x_name, "y_unit": model.y_unit}
        r["effect"] = r["add"][0]
        r["reference"] = get_effect(r["effect"]).reference
    n_eff = next((r["n_effective"] for r in rows if "n_effective" in r), float(current.n))
    return {
        "verdict": verdict, "summary": summary, "recommendation": recommendation,
        "current": {"effects": list(current.effects), "rmse": current.rmse, "bic": current.bic,
                    "values": dict(current.values)},
        "recommended_move": _public(chosen) if chosen else None,
        "alternatives": [_public(r) for r in alternatives],
        "moves": [_public(r) for r in sorted(rows, key=lambda r: -(r["delta_bic"] if r["delta_bic"] is not None
                                                                   else -math.inf))],
        "candidates": [_public(r) for r in adds], "indistinguishable": ties,
        "measure_apart": measure_apart,
        "evidence": {"n": current.n, "n_effective": n_eff, "criterion": "BIC on the effective sample size",
                     "meaning": evidence.describe(current.n, n_eff)},
        "thresholds": {"delta_bic": BIC_THRESHOLD, "remove_delta_bic": REMOVE_THRESHOLD,
                       "explained_share": SHARE_THRESHOLD, "tie_delta_bic": TIE_BIC,
                       "correlation": CORRELATION_LIMIT},
    }


def _move_text(row: dict) -> str:
    t = {e: get_effect(e).title.lower() for e in [*row["add"], *row["remove"]]}
    if row["move"] == "replace":
        return f"replace {t[row['remove'][0]]} by {t[row['add'][0]]}"
    if row["move"] == "remove":
        return f"remove {t[row['remove'][0]]}"
    return "add " + " and ".join(t[e] for e in row["add"])
