"""``hullab`` console script: ``serve`` (API + worker, embedded), ``api``, ``worker``, ``db upgrade``,
``synth`` (a synthetic measurement with hidden effects, in-process)."""

from __future__ import annotations

import argparse
import json
import logging
import os
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

from hullab.config import Settings
from hullab.physics.errors import location_of

log = logging.getLogger("hullab")

WORKER_STOP_TIMEOUT_S = 15.0


def _settings(args: argparse.Namespace) -> Settings:
    overrides = {"data_dir": Path(args.data_dir)} if getattr(args, "data_dir", None) else {}
    settings = Settings(**overrides)
    host = getattr(args, "host", None)
    if host and host not in ("0.0.0.0", "::") and host.lower() not in settings.host_names:
        settings.allowed_hosts = f"{settings.allowed_hosts},{host}"  # the address it binds answers
    return settings


def worker_command(concurrency: int = 1, loglevel: str = "info") -> list[str]:
    pool = "solo" if concurrency <= 1 else "prefork"
    command = [sys.executable, "-m", "celery", "-A", "hullab_worker.celery_app", "worker",
               f"--pool={pool}", "--without-gossip", "--without-mingle", f"--loglevel={loglevel}"]
    if pool == "prefork":
        command.append(f"--concurrency={concurrency}")
    return command


def start_worker_process(settings: Settings, concurrency: int = 1) -> subprocess.Popen:
    # Own session: a terminal's Ctrl-C goes to us only; we then stop the worker warmly, once.
    return subprocess.Popen(worker_command(concurrency), env={**os.environ, **settings.as_env()},
                            start_new_session=True)


def stop_worker_process(process: subprocess.Popen, timeout_s: float = WORKER_STOP_TIMEOUT_S) -> None:
    if process.poll() is not None:
        return
    process.terminate()  # SIGTERM: Celery's warm shutdown (finishes the current task)
    try:
        process.wait(timeout_s)
    except subprocess.TimeoutExpired:
        log.warning("worker did not stop within %.0f s; killing it", timeout_s)
        process.kill()
        process.wait()


class WorkerSupervisor:
    """Keeps ``serve``'s worker process alive: a worker that exits (killed, crashed, out of
    memory) is reaped and started again, after a back-off that doubles from 1 s to 30 s while
    restarts keep failing quickly and resets once a worker has lived a minute. The jobs it left
    running are recovered by the new worker's first heartbeat (:mod:`hullab.jobs.recovery`)."""

    MIN_BACKOFF_S, MAX_BACKOFF_S, HEALTHY_AFTER_S = 1.0, 30.0, 60.0

    def __init__(self, settings: Settings, concurrency: int):
        self._settings, self._concurrency = settings, concurrency
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self.restarts = 0
        self.process = start_worker_process(settings, concurrency)
        self._started_at = time.monotonic()
        self._thread = threading.Thread(target=self._watch, name="hullab-worker-supervisor", daemon=True)
        self._thread.start()

    def _watch(self) -> None:
        backoff = self.MIN_BACKOFF_S
        while not self._stop.wait(0.5):
            code = self.process.poll()  # reaps the child: no zombie is left behind
            if code is None:
                if time.monotonic() - self._started_at > self.HEALTHY_AFTER_S:
                    backoff = self.MIN_BACKOFF_S
                continue
            log.warning("worker process %d exited with %s; restarting in %.0f s", self.process.pid, code, backoff)
            if self._stop.wait(backoff):
                return
            with self._lock:
                if self._stop.is_set():
                    return
                self.process = start_worker_process(self._settings, self._concurrency)
                self._started_at = time.monotonic()
                self.restarts += 1
            backoff = min(2 * backoff, self.MAX_BACKOFF_S)

    def stop(self) -> None:
        with self._lock:
            self._stop.set()
        self._thread.join(timeout=5)
        stop_worker_process(self.process)


def _health(url: str) -> dict | None:
    """The health document, also when it comes with 503 (not ready); None if nothing answers."""
    try:
        with urllib.request.urlopen(f"{url}api/v1/health", timeout=2) as response:
            return json.loads(response.read())
    except urllib.error.HTTPError as exc:
        try:
            return json.loads(exc.read())
        except ValueError:
            return None
    except OSError:
        return None


def _announce_when_healthy(url: str, stop: threading.Event, timeout_s: float = 60.0) -> None:
    """Print the URL once API and worker are both ready (health ``ok``), or warn after a minute."""
    deadline = time.monotonic() + timeout_s
    while not stop.is_set() and time.monotonic() < deadline:
        health = _health(url)
        if health and health.get("status") == "ok":
            print(f"hullab running at {url}", flush=True)
            return
        stop.wait(0.2)
    if not stop.is_set():
        print(f"hullab running at {url} (no worker heartbeat yet: jobs wait in the queue)", flush=True)
        log.warning("no worker heartbeat after %.0f s", timeout_s)


def _exit_on_signal(signum: int, _frame) -> None:
    raise SystemExit(128 + signum)


def serve(args: argparse.Namespace) -> int:
    import uvicorn

    from hullab.api.main import create_app

    settings = _settings(args)
    app = create_app(settings)  # creates the data dir, the schema and the demo hulls first
    worker = WorkerSupervisor(settings, args.workers_concurrency)
    url = f"http://{args.host}:{args.port}/"
    stop = threading.Event()
    threading.Thread(target=_announce_when_healthy, args=(url, stop), daemon=True).start()
    server = uvicorn.Server(uvicorn.Config(app, host=args.host, port=args.port, log_level="info"))
    # uvicorn re-raises the signal that stopped it once it has shut down; with the default
    # SIGTERM action that would kill us before the worker is stopped, so make it an exit.
    signal.signal(signal.SIGTERM, _exit_on_signal)
    try:
        server.run()  # returns on Ctrl-C / SIGTERM (uvicorn handles both)
    finally:
        stop.set()
        worker.stop()
    return 0 if server.started else 1


def api(args: argparse.Namespace) -> int:
    import uvicorn

    from hullab.api.main import create_app

    settings = _settings(args)
    processes = args.processes or settings.api_processes
    app = create_app(settings)  # the schema, the demo data and the orphan recovery, once
    if processes == 1:
        uvicorn.run(app, host=args.host, port=args.port, log_level="info")
        return 0
    # uvicorn's supervisor binds the port, spawns the processes (each builds its app from the
    # environment) and restarts any that dies.
    app.state.database.dispose()
    os.environ.update(settings.as_env())
    uvicorn.run("hullab.api.main:prepared_app", factory=True, workers=processes, host=args.host,
                port=args.port, log_level="info")
    return 0


def worker(args: argparse.Namespace) -> int:
    # The worker reads its settings from the environment: hand it these (the data dir's URLs).
    os.environ.update(_settings(args).as_env())
    command = worker_command(args.concurrency)
    os.execv(command[0], command)  # the worker becomes this process: signals reach Celery directly


def token_create(args: argparse.Namespace) -> int:
    """Print a new bearer token for ``--workspace`` (only its hash is stored: keep it now)."""
    from hullab.services import access
    from hullab.services.runtime import prepare_database

    settings = _settings(args)
    settings.seed_demo_hulls = False  # a token needs no demo data (the API seeds it at start)
    database = prepare_database(settings)
    try:
        with database.session() as session:
            token = access.create_token(session, args.workspace)
    except ValueError as exc:
        print(f"hullab token create: error: {exc}", file=sys.stderr)
        return 2
    finally:
        database.dispose()
    print(f"workspace {args.workspace.strip()!r}: send it as 'Authorization: Bearer <token>'; "
          "it is shown only once", file=sys.stderr)
    print(token, flush=True)
    return 0


def db_upgrade(args: argparse.Namespace) -> int:
    from hullab.db.session import Database

    settings = _settings(args)
    if settings.database_url.startswith("sqlite"):
        settings.ensure_data_dir()
    Database(settings.database_url).init_schema()
    print("database schema is at head")
    return 0


def _sqlite_path(settings: Settings, command: str) -> Path | None:
    if not settings.database_url.startswith("sqlite:///"):
        print(f"hullab db {command}: the database is not SQLite ({settings.database_url.split(':', 1)[0]}); "
              "use pg_dump / pg_restore (see the README, Operations)", file=sys.stderr)
        return None
    return Path(settings.database_url[len("sqlite:///"):])


def db_backup(args: argparse.Namespace) -> int:
    """A consistent copy of the SQLite database while the server runs (SQLite's online backup)."""
    import sqlite3

    settings = _settings(args)
    source = _sqlite_path(settings, "backup")
    if source is None:
        return 2
    if not source.exists():
        print(f"hullab db backup: no database at {source}", file=sys.stderr)
        return 2
    target = Path(args.file)
    if target.exists():
        print(f"hullab db backup: {target} exists; choose a new file", file=sys.stderr)
        return 2
    with sqlite3.connect(source) as src, sqlite3.connect(target) as dst:
        src.backup(dst)
    print(f"backed up {source} to {target}")
    return 0


def db_restore(args: argparse.Namespace) -> int:
    """Put a backup in place of the SQLite database (stop the server first), then bring it to
    the current schema: a backup from an older hullab is upgraded."""
    import sqlite3

    settings = _settings(args)
    target = _sqlite_path(settings, "restore")
    if target is None:
        return 2
    source = Path(args.file)
    try:
        with sqlite3.connect(f"file:{source}?mode=ro", uri=True) as check:
            ok = check.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
            ok = ok and check.execute("SELECT count(*) FROM sqlite_master WHERE name = 'hulls'").fetchone()[0] == 1
    except sqlite3.Error:
        ok = False
    if not ok:
        print(f"hullab db restore: {source} is not a hullab SQLite backup", file=sys.stderr)
        return 2
    settings.ensure_data_dir()
    with sqlite3.connect(source) as src, sqlite3.connect(target) as dst:
        src.backup(dst)
    from hullab.db.session import Database

    Database(settings.database_url).init_schema()
    print(f"restored {target} from {source}; schema at head")
    return 0


class SynthError(Exception):
    """A bad ``hullab synth`` option: ``option`` names it, the message says why."""

    def __init__(self, option: str, message: str):
        super().__init__(f"{option}: {message}")


#: Demo hulls that ``--demo`` can name by their factory in hullab.physics.hull.library (cheap).
DEMO_FACTORIES = ("box_barge", "containership", "wigley_demo", "wigley_i_demo", "tc60", "kvlcc2")


def _demo_hull(name: str):
    from hullab.physics.hull import library

    key = name.strip().lower()
    if key in DEMO_FACTORIES:
        return getattr(library, key)()
    hulls = library.demo_hulls()
    exact = [h for h in hulls if h.name.lower() == key]
    matches = exact or [h for h in hulls if h.name.lower().startswith(key)]
    if len(matches) == 1:
        return matches[0]
    names = ", ".join(repr(h.name) for h in hulls)
    raise SynthError("--demo", f"{'ambiguous' if matches else 'no'} demo hull {name!r}; "
                               f"names: {names} (or {', '.join(DEMO_FACTORIES)})")


def _stored_hull(args: argparse.Namespace, hull_id: int):
    from hullab.db.hulls import load_hull
    from hullab.db.session import Database

    settings = Settings(**({"data_dir": Path(args.data_dir)} if args.data_dir else {}))  # no env side effects
    url = settings.database_url
    if url.startswith("sqlite:///") and not Path(url.removeprefix("sqlite:///")).exists():
        raise SynthError("--hull-id", f"no database at {url.removeprefix('sqlite:///')} (see --data-dir)")
    database = Database(url)
    try:
        with database.session() as session:
            hull = load_hull(session, hull_id)
    except Exception as exc:  # no schema, unreachable server...
        raise SynthError("--hull-id", f"cannot read the database {url}: {type(exc).__name__}") from None
    finally:
        database.dispose()
    if hull is None:
        raise SynthError("--hull-id", f"hull {hull_id} does not exist in {url}")
    return hull


def _json_option(text: str | None, option: str, default):
    if text is None:
        return default
    try:
        value = json.loads(text)
    except ValueError as exc:
        raise SynthError(option, f"not valid JSON: {exc}") from None
    if not isinstance(value, dict):
        raise SynthError(option, "must be a JSON object")
    return value


def _synth_option(loc: str) -> str:
    head = loc.split(".", 1)[0]
    return {"conditions": "--conditions", "hidden": "--hidden", "kind": "--kind", "noise_relative": "--noise-relative",
            "noise_std": "--noise-std", "seed": "--seed"}.get(head, "--conditions")


def synth_csv(args: argparse.Namespace) -> str:
    """The synthetic measurement CSV for the parsed ``hullab synth`` options (raises SynthError)."""
    import numpy as np

    from hullab.workbench.conditions import ConditionsError, validate_conditions
    from hullab.workbench.synth import synthesize, to_csv

    conditions = _json_option(args.conditions, "--conditions", None)
    hidden = _json_option(args.hidden, "--hidden", {})
    try:
        conditions = validate_conditions(args.kind, conditions, synth=True)
    except ConditionsError as exc:
        loc, msg = exc.errors[0]
        raise SynthError(_synth_option(loc), f"{loc}: {msg}") from None
    hull = _demo_hull(args.demo) if args.demo is not None else _stored_hull(args, args.hull_id)
    noise = {"noise_relative": 0.01 if args.noise_relative is None else args.noise_relative,
             "noise_std": args.noise_std}
    try:
        with np.errstate(all="ignore"):
            measurement = synthesize(hull, args.kind, conditions, hidden, seed=args.seed, **noise)
    except ValueError as exc:
        loc, _ = location_of(exc, "conditions")
        raise SynthError(_synth_option(loc), str(exc)) from None
    return to_csv(measurement)


def synth(args: argparse.Namespace) -> int:
    try:
        text = synth_csv(args)
    except SynthError as exc:
        print(f"hullab synth: error: {exc}", file=sys.stderr)
        return 2
    if args.output in (None, "-"):
        sys.stdout.write(text)
    else:
        try:
            Path(args.output).write_text(text)
        except OSError as exc:
            print(f"hullab synth: error: -o: cannot write {args.output}: {exc.strerror}", file=sys.stderr)
            return 2
    return 0


def _one_line_error(prog: str):
    def error(message: str):
        print(f"{prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)
    return error


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="hullab", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)

    def add_common(sub: argparse.ArgumentParser, http: bool) -> None:
        sub.add_argument("--data-dir", help="where the SQLite database and broker live "
                                            "(default ./.hullab or $HULLAB_DATA_DIR)")
        if http:
            sub.add_argument("--host", default="127.0.0.1")
            sub.add_argument("--port", type=int, default=8000)

    serve_parser = commands.add_parser("serve", help="API and a Celery worker, embedded (SQLite)")
    add_common(serve_parser, http=True)
    serve_parser.add_argument("--workers-concurrency", type=int, default=1,
                              help="worker processes (1 = solo pool)")
    serve_parser.set_defaults(func=serve)

    api_parser = commands.add_parser("api", help="only the API (workers run elsewhere)")
    add_common(api_parser, http=True)
    api_parser.add_argument("--processes", type=int, choices=range(1, 65), metavar="N", default=None,
                            help="API processes sharing the port (default $HULLAB_API_PROCESSES or 1)")
    api_parser.set_defaults(func=api)

    worker_parser = commands.add_parser("worker", help="only a Celery worker")
    add_common(worker_parser, http=False)
    worker_parser.add_argument("--concurrency", type=int, default=1)
    worker_parser.set_defaults(func=worker)

    db_parser = commands.add_parser("db", help="database maintenance")
    db_commands = db_parser.add_subparsers(dest="db_command", required=True)
    upgrade_parser = db_commands.add_parser("upgrade", help="alembic upgrade head")
    add_common(upgrade_parser, http=False)
    upgrade_parser.set_defaults(func=db_upgrade)
    backup_parser = db_commands.add_parser("backup", help="copy the SQLite database (safe while serving)")
    add_common(backup_parser, http=False)
    backup_parser.add_argument("file", help="the backup file to write (must not exist)")
    backup_parser.set_defaults(func=db_backup)
    restore_parser = db_commands.add_parser("restore", help="replace the SQLite database by a backup (server stopped)")
    add_common(restore_parser, http=False)
    restore_parser.add_argument("file", help="a file written by hullab db backup")
    restore_parser.set_defaults(func=db_restore)

    token_parser = commands.add_parser("token", help="API tokens of workspaces (access control)")
    token_commands = token_parser.add_subparsers(dest="token_command", required=True)
    create_parser = token_commands.add_parser(
        "create", help="a new token for a workspace (created if new); the token is the last line printed")
    add_common(create_parser, http=False)
    create_parser.add_argument("--workspace", required=True, help="workspace name")
    create_parser.set_defaults(func=token_create)

    from hullab.workbench.catalog import KINDS

    synth_parser = commands.add_parser(
        "synth", help="a synthetic measurement CSV with hidden effects (in-process, no server)",
        description="Write a synthetic measurement (truth simulator with hidden effects + Gaussian noise) as CSV "
                    "with the canonical columns of its kind. Runs in-process; --hull-id reads the configured "
                    "database, --demo builds a library demo hull.")
    add_common(synth_parser, http=False)
    hull = synth_parser.add_mutually_exclusive_group(required=True)
    hull.add_argument("--hull-id", type=int, help="a hull stored in the database")
    hull.add_argument("--demo", metavar="NAME", help="a demo hull by name (or box_barge, containership, ...)")
    synth_parser.add_argument("--kind", required=True, choices=KINDS, help="measurement kind")
    synth_parser.add_argument("--conditions", required=True, metavar="JSON",
                              help='study conditions plus the simulator\'s keys, e.g. \'{"loading": {"draft_m": '
                                   '1.5, "KG_m": 2.0, "kxx_m": 2.1}}\'')
    synth_parser.add_argument("--hidden", metavar="JSON",
                              help='hidden effects, e.g. \'{"roll.quadratic_damping": {"b2": 0.3}}\' (default none)')
    noise = synth_parser.add_mutually_exclusive_group()
    noise.add_argument("--noise-relative", type=float, metavar="X", help="noise std / max |y| (default 0.01)")
    noise.add_argument("--noise-std", type=float, metavar="X", help="noise std in the measured unit")
    synth_parser.add_argument("--seed", type=int, default=0, help="random seed of the noise (default 0)")
    synth_parser.add_argument("-o", "--output", metavar="FILE", help="write here instead of stdout")
    synth_parser.error = _one_line_error("hullab synth")
    synth_parser.set_defaults(func=synth)
    return parser


def main(argv: list[str] | None = None) -> int:
    from hullab.jobs import log_context

    log_context.configure(Settings().log_format)
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
