"""Kombu's SQLAlchemy transport, tuned for the embedded (SQLite) broker.

Tweaks the stock transport cannot take as options (it forwards every transport option to
``create_engine``, so ``polling_interval`` there crashes the worker):

- poll every 0.2 s instead of 1 s, so a job starts promptly after it is submitted;
- WAL and a busy timeout on the broker file, so the API publishing and the worker polling from
  two processes wait for each other instead of failing with "database is locked";
- redelivery, as Redis does with its visibility timeout: the stock transport hides a message
  when a worker takes it and never shows it again, so a worker killed while holding messages
  (the one it runs, and those prefetched) lost them for good. Here a taken message is deleted
  when it is acknowledged (or rejected, or restored at a warm shutdown), and one still hidden
  ``HULLAB_VISIBILITY_TIMEOUT_S`` (60 s) after it was taken is handed out again. A
  redelivery of a job that is still running is turned away by the job's lease.
"""

from __future__ import annotations

import datetime
import threading

from kombu.transport.sqlalchemy import Channel as _SqlaChannel
from kombu.transport.sqlalchemy import Transport as _SqlaTransport
from kombu.transport.virtual import Empty
from kombu.utils.encoding import bytes_to_str
from kombu.utils.json import loads
from sqlalchemy import event, or_, text

from .queue import visibility_timeout_s

POLLING_INTERVAL_S = 0.2


class Channel(_SqlaChannel):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._taken: dict[str, int] = {}  # delivery tag -> message row, until acknowledged
        # Rows to delete, queued by whichever thread acknowledges (Celery acks from the pool's
        # result thread) and deleted by the polling thread in its next _get: the channel's
        # session is not thread-safe (used from two threads it broke the broker connection).
        self._done: list[int] = []
        self._done_lock = threading.Lock()

    def _engine_from_config(self):
        engine = super()._engine_from_config()
        if engine.url.get_backend_name() == "sqlite":
            @event.listens_for(engine, "connect")
            def _configure_sqlite(dbapi_connection, _record) -> None:
                cursor = dbapi_connection.cursor()
                cursor.execute("PRAGMA busy_timeout = 30000")
                cursor.execute("PRAGMA journal_mode = WAL")
                cursor.close()
        return engine

    def _get(self, queue):
        obj = self._get_or_create(queue)
        message = self.message_cls
        if self.session.bind.name == "sqlite":
            self.session.execute(text("BEGIN IMMEDIATE TRANSACTION"))
        try:
            with self._done_lock:
                done, self._done = self._done, []
            if done:
                self.session.query(message).filter(message.id.in_(done)).delete(synchronize_session=False)
            # The model stamps ``timestamp`` (sent_at) with local time when a message is hidden.
            expired = datetime.datetime.now() - datetime.timedelta(seconds=visibility_timeout_s())
            msg = self.session.query(message).with_for_update() \
                .filter(message.queue_id == obj.id) \
                .filter(or_(message.visible != False, message.sent_at < expired)) \
                .order_by(message.sent_at).order_by(message.id).limit(1).first()  # noqa: E712
            if msg is None:
                raise Empty()
            msg.visible = False
            payload = loads(bytes_to_str(msg.payload))
            tag = (payload.get("properties") or {}).get("delivery_tag")
            if tag:
                with self._done_lock:
                    self._taken[tag] = msg.id
            return payload
        finally:
            self.session.commit()

    def _forget(self, delivery_tag) -> None:
        """Delete the taken message with the next poll (from any thread)."""
        with self._done_lock:
            row = self._taken.pop(delivery_tag, None)
            if row is not None:
                self._done.append(row)

    def basic_ack(self, delivery_tag, multiple=False):
        super().basic_ack(delivery_tag, multiple)
        self._forget(delivery_tag)

    def basic_reject(self, delivery_tag, requeue=False):
        super().basic_reject(delivery_tag, requeue)  # a requeue stores a fresh copy
        self._forget(delivery_tag)

    def _restore(self, message):
        super()._restore(message)  # the fresh copy replaces the hidden one
        self._forget(message.delivery_tag)


class Transport(_SqlaTransport):
    Channel = Channel
    polling_interval = POLLING_INTERVAL_S
