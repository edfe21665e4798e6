"""The list reads under load (issue 12, "Load"): the study list of one kind is that kind's
newest studies, its entries equal what the study itself says, and health answers while another
connection holds SQLite's write lock. References: the study's own view (GET /studies/{id}) and
SQLite's locking (a deferred transaction reads beside a held RESERVED lock); exact equality.
"""

from __future__ import annotations

import sqlite3
import threading
import time

import pytest

from hullab.physics.hull.library import box_barge
from hullab.workbench.synth import synthesize, to_csv
from tests.conftest import store_hull

BARGE = {"loading": {"draft_m": 1.5, "KG_m": 2.0, "kxx_m": 2.1}}
GZ_CSV = "heel_deg,gz_m\n0,0\n10,0.14\n20,0.30\n30,0.42\n40,0.45\n"


@pytest.fixture
def barge_id(database) -> int:
    return store_hull(database, box_barge(), "test:library")


def _create(client, body: dict) -> int:
    r = client.post("/api/v1/studies", json=body)
    assert r.status_code == 201, r.text
    return r.json()["id"]


def test_kind_filter_applies_before_the_limit(client_without_worker, barge_id):
    """One old GZ study, then three roll-decay studies: ``?kind=gz&limit=1`` is the GZ study (the
    list once took the newest ``limit`` studies and filtered them after: an empty list)."""
    c = client_without_worker
    decay = to_csv(synthesize(box_barge(), "roll_decay", BARGE, {}, noise_relative=0.01, seed=2))
    gz_id = _create(c, {"hull_id": barge_id, "kind": "gz", "conditions": BARGE, "measurements_csv": GZ_CSV,
                        "name": "heel test"})
    decay_ids = [_create(c, {"hull_id": barge_id, "kind": "roll_decay", "conditions": BARGE,
                             "measurements_csv": decay, "name": f"decay {i}"}) for i in range(3)]
    only_gz = c.get("/api/v1/studies", params={"kind": "gz", "limit": 1}).json()["studies"]
    assert [s["id"] for s in only_gz] == [gz_id]
    newest_two = c.get("/api/v1/studies", params={"kind": "roll_decay", "limit": 2}).json()["studies"]
    assert [s["id"] for s in newest_two] == decay_ids[::-1][:2]

    # each entry says what the study says (the list reads its data summary from a cache)
    for entry in c.get("/api/v1/studies").json()["studies"]:
        study = c.get(f"/api/v1/studies/{entry['id']}").json()
        assert entry["name"] == study["name"] and entry["kind"] == study["kind"]
        assert entry["record_labels"] == [r["label"] for r in study["records"]]
        assert entry["measurement_summary"]["n"] == sum(r["measurement_summary"]["n"] for r in study["records"])
        assert entry["latest"]["job_id"] == study["iterations"][-1]["job_id"]
        assert entry["hull_name"] == box_barge().name


def test_health_and_reads_answer_while_the_write_lock_is_held(client_without_worker, settings):
    """A worker committing a result holds SQLite's write lock; health and the lists must read
    beside it, not wait for it (health took the lock itself, and under load waited seconds)."""
    c = client_without_worker
    c.get("/api/v1/health")
    holder = sqlite3.connect(settings.database_url.removeprefix("sqlite:///"), isolation_level=None)
    holder.execute("BEGIN IMMEDIATE")
    answers: dict = {}

    def read() -> None:
        started = time.monotonic()
        answers["health"] = c.get("/api/v1/health").json()
        answers["hulls"] = c.get("/api/v1/hulls").status_code
        answers["seconds"] = time.monotonic() - started

    reader = threading.Thread(target=read)
    try:
        reader.start()
        reader.join(10)
    finally:
        holder.execute("ROLLBACK")
        holder.close()
    reader.join(40)
    assert answers["health"]["database"] == "ok" and answers["hulls"] == 200
    assert answers["seconds"] < 10  # the busy timeout is 30 s: a wait for the lock shows plainly
