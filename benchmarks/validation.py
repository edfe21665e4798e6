"""Speed of the validation workbench (issue 6 target: a roll-decay diagnosis with 2000 samples end
to end with one worker under 5 s).

Case: the seed 001 containership at 5 m/s, a synthetic 15-deg decay of 500 s sampled every 0.25 s
(2001 samples) with hidden quadratic damping and 1 % noise. The diagnosis tests every roll-decay
effect of the catalog that applies at speed (7 candidates; the catalog has no eighth for this
kind). Timed: (1) in one process — model preparation, the iteration fit, the candidate fits and
the ranking — from the base model, then from an iteration with two effects included, by the
issue-10 move search (adds, removes, replacements, joint; the shared ``diagnose()``) beside a
forward-only search (adds only); (2) the ``study_diagnose`` job through the job system (SQLite
broker, real Celery worker processes, one part per move) with one and with two workers.

Issue 10's case follows: three decays at 0, 4 and 8 m/s (2001 samples each; quadratic and lift
damping hidden) diagnosed together (RecordsModel), move search beside forward-only. The
roll-decay integrator is compiled (numba); its first call in a fresh machine compiles it once.

Run: .venv/bin/python benchmarks/validation.py [--repeat N] [--skip-workers]
Prints medians; nothing is asserted.
"""

from __future__ import annotations

import statistics
import time

from timing import arguments

from hullab.physics.hull.library import containership
from hullab.workbench.diagnosis import conclude, diagnose, safe_fit
from hullab.workbench.fitting import fit
from hullab.workbench.kinds import model_for
from hullab.workbench.moves import first_moves
from hullab.workbench.records import Record, RecordsModel
from hullab.workbench.synth import synthesize

HULL = containership()
CONDITIONS = {"loading": {"draft_m": 10.3, "KG_m": 13.678, "LCG_m": 130.287, "kxx_m": 11.4}, "speed_mps": 5.0}
SYNTH = {**CONDITIONS, "initial_roll_deg": 15.0, "duration_s": 500.0, "sample_dt_s": 0.25}
HIDDEN = {"roll.quadratic_damping": {"b2": 0.3}}


INCLUDED = ("roll.cubic_damping", "roll.added_inertia")
#: Issue 10's case: three records x 2000 samples, decays at three speeds (lift and quadratic damping hidden).
SPEEDS = (0.0, 4.0, 8.0)
RECORDS_HIDDEN = {"roll.quadratic_damping": {"b2": 0.3}, "roll.speed_lift_damping": {"c_lift": 1.0}}


def three_records():
    out = []
    for i, speed in enumerate(SPEEDS):
        cond = {**CONDITIONS, "speed_mps": speed}
        m = synthesize(HULL, "roll_decay", {**cond, "initial_roll_deg": 15.0, "duration_s": 500.0,
                                           "sample_dt_s": 0.25}, RECORDS_HIDDEN, noise_relative=0.01, seed=20 + i)
        out.append(Record(f"{speed:g} m/s", cond, m))
    return out


def records_in_process(records, forward_only=False) -> tuple[float, dict]:
    t0 = time.perf_counter()
    model = RecordsModel(model_for("roll_decay"))
    prep = model.prepare_records(HULL, records)
    if not forward_only:
        return _timed(t0, diagnose(model, prep))
    current = fit(model, prep, ())
    moves = [m for m in first_moves(model, prep, current.effects) if m.kind == "add"]
    fits = {m.key: safe_fit(model, prep, current, m) for m in moves}
    return _timed(t0, conclude(model, prep, current, moves, fits, refit=False))


def in_process(measurement, effects=(), forward_only=False) -> tuple[float, dict]:
    t0 = time.perf_counter()
    model = model_for("roll_decay")
    prep = model.prepare(HULL, CONDITIONS, measurement)
    if not forward_only:
        return _timed(t0, diagnose(model, prep, effects))
    current = fit(model, prep, effects)
    moves = [m for m in first_moves(model, prep, current.effects) if m.kind == "add"]
    fits = {m.key: safe_fit(model, prep, current, m) for m in moves}
    return _timed(t0, conclude(model, prep, current, moves, fits, refit=False))


def _timed(t0: float, result: dict) -> tuple[float, dict]:
    return time.perf_counter() - t0, result


def main() -> None:
    args = arguments(__doc__, 3, ("workers", "leave out the runs through the job engine's workers"))
    m = synthesize(HULL, "roll_decay", SYNTH, HIDDEN, noise_relative=0.01, seed=1)
    print(f"Roll-decay diagnosis: {m.x.size} samples, {args.repeat} repetitions")
    print(f"{'path':58s} {'moves':>5s} {'median s':>9s}")
    for effects in ((), INCLUDED):
        for forward in (True, False):
            runs = [in_process(m, effects, forward) for _ in range(args.repeat)]
            label = (f"{'forward-only' if forward else 'move search'}, in one process, from "
                     f"{'+'.join(e.split('.')[1] for e in effects) or 'the base model'}")
            print(f"{label:58s} {len(runs[0][1]['moves']):5d} {statistics.median(r[0] for r in runs):9.2f}")
    records = three_records()
    print(f"\nThree records ({', '.join(r.label for r in records)}) x {records[0].measurement.x.size} samples, "
          f"one process")
    for forward in (True, False):
        runs = [records_in_process(records, forward) for _ in range(args.repeat)]
        label = f"{'forward-only' if forward else 'move search'}, 3 records, from the base model"
        print(f"{label:58s} {len(runs[0][1]['moves']):5d} {statistics.median(r[0] for r in runs):9.2f}")
    if args.skip_workers:
        return
    from fanout import time_fanout_job

    params = {"kind": "roll_decay", "conditions": CONDITIONS, "measurement": m.to_columns(), "effects": []}
    for workers in (1, 2):
        out = time_fanout_job("study_diagnose", dict(params), workers, hull=HULL)
        label = f"study_diagnose job from the base model, {workers} worker(s)"
        print(f"{label:58s} {out['parts']:5d} {out['seconds']:9.2f}")
    params = {"kind": "roll_decay", "effects": [],
              "records": [{"label": r.label, "conditions": r.conditions, "measurement": r.measurement.to_columns()}
                          for r in records]}
    out = time_fanout_job("study_diagnose", params, 1, hull=HULL)
    label = "study_diagnose job, 3 records, from the base model, 1 worker"
    print(f"{label:58s} {out['parts']:5d} {out['seconds']:9.2f}")


if __name__ == "__main__":
    main()
