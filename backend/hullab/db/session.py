"""Engine and sessions for one database URL; schema set-up through alembic.

SQLite is configured so that the API process and a worker process can share one file: WAL
(readers never block the writer), a busy timeout (writers wait instead of failing), and
``BEGIN IMMEDIATE`` so that a read-then-write transaction takes the write lock up front
rather than failing with "database is locked" when another process committed in between.
Read-only sessions (:meth:`Database.session` with ``read_only``: every GET of the API) begin
deferred instead: under load, 50 readers each holding the single write lock for a whole
request queued behind each other until they timed out.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from sqlalchemy import Engine, create_engine, event
from sqlalchemy.orm import Session, sessionmaker

from hullab.contracts.jsonsafe import dumps_bytes, loads_stored

SQLITE_BUSY_TIMEOUT_MS = 30_000
#: Execution option marking the connections of read-only sessions.
READ_ONLY = "hullab_read_only"
#: SQLite connections are cheap: as many as the API's worker threads, so none waits for one.
SQLITE_POOL_SIZE, SQLITE_POOL_OVERFLOW = 20, 40
#: A server database's pool keeps as many connections as a process uses at once: SQLAlchemy
#: closes an overflow connection when it is returned, and with the default 5 nearly every
#: request under load opened a new PostgreSQL connection (a backend fork and a login each).
SERVER_POOL_SIZE, SERVER_POOL_OVERFLOW = 20, 10
MIGRATIONS_DIR = Path(__file__).with_name("migrations")


class Database:
    """An engine and its session factory."""

    def __init__(self, url: str):
        self.url = url
        self.engine = _create_engine(url)
        self.sessionmaker = sessionmaker(self.engine, expire_on_commit=False)
        self._readers = sessionmaker(self.engine.execution_options(**{READ_ONLY: True}), expire_on_commit=False)

    @contextmanager
    def session(self, read_only: bool = False) -> Iterator[Session]:
        """A session; ``read_only`` ones take no write lock up front (SQLite), so they never
        queue behind each other. A write in one is still possible, but may find the database
        locked by another writer."""
        with (self._readers if read_only else self.sessionmaker)() as session:
            yield session

    def init_schema(self) -> None:
        """Bring the schema to the newest revision (creates every table on an empty database)."""
        upgrade_to_head(self.engine)

    def dispose(self) -> None:
        self.engine.dispose()


def _json_text(value) -> str:
    return dumps_bytes(value).decode("utf-8")


#: The JSON columns (job params and results, study records) through orjson: decoding the job
#: list's params was a third of its time with the standard library.
JSON_CODEC = {"json_serializer": _json_text, "json_deserializer": loads_stored}


def _create_engine(url: str) -> Engine:
    if not url.startswith("sqlite"):
        return create_engine(url, pool_pre_ping=True, pool_size=SERVER_POOL_SIZE,
                             max_overflow=SERVER_POOL_OVERFLOW, **JSON_CODEC)
    memory = url.endswith(":memory:") or url == "sqlite://"
    pool = {} if memory else {"pool_size": SQLITE_POOL_SIZE, "max_overflow": SQLITE_POOL_OVERFLOW}
    engine = create_engine(url, connect_args={"check_same_thread": False}, **pool, **JSON_CODEC)

    @event.listens_for(engine, "connect")
    def _configure_sqlite(dbapi_connection, _record) -> None:
        # Let SQLAlchemy, not pysqlite, emit BEGIN (see the "begin" hook below).
        dbapi_connection.isolation_level = None
        cursor = dbapi_connection.cursor()
        cursor.execute(f"PRAGMA busy_timeout = {SQLITE_BUSY_TIMEOUT_MS}")
        if not url.endswith(":memory:") and url != "sqlite://":
            cursor.execute("PRAGMA journal_mode = WAL")
        cursor.execute("PRAGMA foreign_keys = ON")
        cursor.close()

    @event.listens_for(engine, "begin")
    def _begin_immediate(connection) -> None:
        read_only = connection.get_execution_options().get(READ_ONLY, False)
        connection.exec_driver_sql("BEGIN" if read_only else "BEGIN IMMEDIATE")

    return engine


def upgrade_to_head(engine: Engine) -> None:
    """``alembic upgrade head`` on ``engine``, without needing an alembic.ini on disk."""
    from alembic import command
    from alembic.config import Config

    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS_DIR))
    config.set_main_option("sqlalchemy.url", engine.url.render_as_string(hide_password=False))
    with engine.begin() as connection:
        config.attributes["connection"] = connection
        command.upgrade(config, "head")


_databases: dict[str, Database] = {}
_databases_lock = threading.Lock()


def database_for(url: str) -> Database:
    """One shared :class:`Database` per URL in this process (the worker's tasks use this)."""
    with _databases_lock:
        if url not in _databases:
            _databases[url] = Database(url)
        return _databases[url]


def _forget_databases_in_child() -> None:
    # A forked child (prefork pool) must not reuse the parent's pooled connections.
    _databases.clear()


os.register_at_fork(after_in_child=_forget_databases_in_child)
