"""The embedded broker redelivers (issue 12): a message taken by a consumer that dies without
acknowledging it is handed out again once HULLAB_VISIBILITY_TIMEOUT_S has passed; an
acknowledged one is deleted and never comes back. Stock kombu hid a taken message for good, so
a worker killed while holding one (running or prefetched) lost that job.

Reference: the visibility-timeout semantics of Redis and SQS, which this transport follows.
"""

from __future__ import annotations

import time

import pytest
from kombu import Connection

TIMEOUT_S = 1.0


@pytest.fixture
def broker_url(tmp_path, monkeypatch):
    monkeypatch.setenv("HULLAB_VISIBILITY_TIMEOUT_S", str(TIMEOUT_S))
    return f"sqlite:///{tmp_path / 'broker.sqlite'}"


def _connection(url: str) -> Connection:
    return Connection(url, transport="hullab.jobs.sqla_transport:Transport")


def test_an_unacknowledged_message_comes_back_and_an_acknowledged_one_does_not(broker_url):
    with _connection(broker_url) as producer:
        queue = producer.SimpleQueue("jobs")
        queue.put({"job": "a"})
        queue.put({"job": "b"})
        queue.close()

    dying = _connection(broker_url)  # takes "a" and dies holding it (never acks, never restores)
    held = dying.SimpleQueue("jobs").get(timeout=5)
    assert held.payload == {"job": "a"}

    with _connection(broker_url) as survivor:
        queue = survivor.SimpleQueue("jobs")
        first = queue.get(timeout=5)
        assert first.payload == {"job": "b"}  # "a" is hidden while its consumer may still run it
        first.ack()
        time.sleep(TIMEOUT_S + 0.5)
        again = queue.get(timeout=5)
        assert again.payload == {"job": "a"}  # handed out again after the visibility timeout
        again.ack()
        time.sleep(TIMEOUT_S + 0.5)
        with pytest.raises(queue.Empty):
            queue.get(timeout=1)  # both acknowledged: deleted, nothing comes back
        queue.close()
    dying.release()
