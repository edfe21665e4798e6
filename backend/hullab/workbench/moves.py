"""The moves of the model search: from the current model to a neighbouring one.

A forward-only search (add the best candidate, never look back) keeps an effect chosen while
another was still missing: cubic damping picked while the restoring was linear stays after the
hull's GZ is added, even when quadratic damping now fits better. So the diagnosis scores every
move from the current model:

* ``add``: one candidate effect not in the model;
* ``remove``: one included effect (does it still earn its parameters?);
* ``replace``: an included effect by a look-alike (same family in the catalog, or named as a
  look-alike in its ``separated_by``): damping laws, restoring forms, the V^2-like drags;
* ``joint``: the best two additions together (two effects missing at once may each look
  insignificant while the other is still missing).

Each move is a whole model configuration, refitted from the current values.
"""

from __future__ import annotations

from dataclasses import dataclass

from .catalog import EFFECTS, get_effect
from .fitting import FitResult, fit, parameters_for
from .model import KindModel


@dataclass(frozen=True)
class Move:
    kind: str  # add | remove | replace | joint
    add: tuple[str, ...]
    remove: tuple[str, ...]

    @property
    def key(self) -> str:
        return "+".join(self.add) + "|" + "-".join(self.remove)

    def effects(self, current: tuple[str, ...]) -> tuple[str, ...]:
        """The configuration after the move, in catalog order (as the study stores it)."""
        wanted = (set(current) - set(self.remove)) | set(self.add)
        return tuple(e for e in EFFECTS if e in wanted)

    def to_dict(self) -> dict:
        return {"move": self.kind, "add": list(self.add), "remove": list(self.remove)}

    @classmethod
    def from_dict(cls, d: dict) -> "Move":
        return cls(str(d["move"]), tuple(d.get("add") or ()), tuple(d.get("remove") or ()))


def look_alikes(effect_id: str, pool: list[str]) -> list[str]:
    """Effects of ``pool`` that may replace ``effect_id``: its family, and look-alikes named
    either way in ``separated_by``."""
    e = get_effect(effect_id)
    out = []
    for other in pool:
        o = get_effect(other)
        if other == effect_id:
            continue
        if (e.family and o.family == e.family) or other in e.separated_by or effect_id in o.separated_by:
            out.append(other)
    return out


def first_moves(model: KindModel, prep, current: tuple[str, ...]) -> list[Move]:
    """Every add, remove and replace move from ``current`` (joint moves need their scores)."""
    candidates = [e.id for e in model.candidates(prep) if e.id not in current]
    moves = [Move("add", (c,), ()) for c in candidates]
    moves += [Move("remove", (), (e,)) for e in current]
    moves += [Move("replace", (y,), (x,)) for x in current for y in look_alikes(x, candidates)]
    return moves


#: Trust-region steps for a removal or a replacement: from the current optimum such a refit either
#: converges in a few steps or the model without the effect is far worse anyway (an unconverged
#: refit only understates the move, never recommends it wrongly).
REVISIT_STEPS = 60


#: Where an addition is refitted from when its first fit ends worse than the model without it: its
#: new parameters at these fractions of their ranges (the others at the current optimum).
SPREAD_STARTS = (0.15, 0.5, 0.85)


def fit_move(model: KindModel, prep, current: FitResult, move: Move) -> FitResult:
    """Refit the configuration after ``move``, starting from the current fitted values.

    An addition contains the current model (its effect at the neutral value reproduces the current
    fit), so an addition that ends with a larger residual has stopped in a local minimum (an RAO
    whose peak the added inertia must move past the measured one, for instance): it is refitted
    from ``SPREAD_STARTS`` of its new parameters and the best fit kept."""
    budget = {"max_nfev": REVISIT_STEPS} if move.kind in ("remove", "replace") else {}
    effects = move.effects(tuple(current.effects))
    res = fit(model, prep, effects, start=dict(current.values), **budget)
    if move.kind in ("add", "joint") and res.rss > current.rss * (1 + 1e-9):
        new = [p for p in parameters_for(model, prep, effects)[0] if p.name not in current.values]
        for frac in SPREAD_STARTS:
            start = {**current.values, **{p.name: p.lower + frac * (p.upper - p.lower) for p in new}}
            alt = fit(model, prep, effects, start=start)
            if alt.rss < res.rss:
                res = alt
    return res
