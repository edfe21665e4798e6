"""The door of the API (pure ASGI, before any route): Host check, cross-origin writes refused,
bearer tokens resolved to a workspace (:mod:`hullab.services.access`).

- **Host.** A request whose Host is not one of ``HULLAB_ALLOWED_HOSTS`` is a 400: a page on
  ``evil.example`` that re-resolves its name to 127.0.0.1 (DNS rebinding) sends its own Host.
- **Origin.** A write (POST, PUT, PATCH, DELETE) from a page of another origin is a 403 unless
  that origin is in ``HULLAB_CORS_ORIGINS``. Browsers send Origin with every cross-origin
  write, plain HTML form posts included (CSRF); ``Sec-Fetch-Site: cross-site`` without an
  Origin is refused too. Clients outside a browser (curl, scripts) send neither and pass.
- **Token.** ``Authorization: Bearer <token>`` sets the caller's workspace; an unknown token is
  a 401. Without a token the caller is open (sees everything) unless ``HULLAB_REQUIRE_AUTH``,
  when every ``/api/`` request but ``/api/v1/health`` is a 401.
"""

from __future__ import annotations

from urllib.parse import urlsplit

from starlette.concurrency import run_in_threadpool
from starlette.types import ASGIApp, Receive, Scope, Send

from hullab.services import access
from hullab.services.runtime import Database

from .errors import problem_response

UNSAFE = {"POST", "PUT", "PATCH", "DELETE"}
PUBLIC_API_PATHS = {"/api/v1/health"}


def hostname(host_header: str) -> str:
    """``example.org:8000`` -> ``example.org``; ``[::1]:8000`` -> ``::1``."""
    host = host_header.strip().lower()
    if host.startswith("["):
        return host[1:].split("]", 1)[0]
    return host.rsplit(":", 1)[0] if host.count(":") == 1 else host


class AccessGuard:
    def __init__(self, app: ASGIApp, *, database: Database, require_auth: bool,
                 allowed_hosts: frozenset[str], cors_origins: frozenset[str]):
        self.app, self.database, self.require_auth = app, database, require_auth
        self.allowed_hosts, self.cors_origins = allowed_hosts, cors_origins

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        refusal = self._refusal(scope, headers)
        if refusal is None:
            caller, refusal = await self._caller(scope, headers)
        if refusal is not None:
            status, detail, extra = refusal
            await problem_response(status, detail, headers=extra)(scope, receive, send)
            return
        reset = access.set_caller(caller)
        try:
            await self.app(scope, receive, send)
        finally:
            access.reset_caller(reset)

    def _refusal(self, scope: Scope, headers: dict[str, str]):
        host = headers.get("host", "")
        if "*" not in self.allowed_hosts and hostname(host) not in self.allowed_hosts:
            return 400, (f"Host {host[:100]!r} is not a name this server answers to; "
                         "add it to HULLAB_ALLOWED_HOSTS"), None
        if scope["method"] in UNSAFE:
            origin = headers.get("origin")
            if origin is not None:
                if urlsplit(origin).netloc.lower() != host.strip().lower() and origin not in self.cors_origins:
                    return 403, f"a write from another origin ({origin[:100]}) is refused", None
            elif headers.get("sec-fetch-site") == "cross-site":
                return 403, "a write from another site is refused", None
        return None

    async def _caller(self, scope: Scope, headers: dict[str, str]):
        if not scope["path"].startswith("/api/"):
            return access.OPEN, None
        scheme, _, token = headers.get("authorization", "").partition(" ")
        if scheme.lower() == "bearer" and token.strip():
            caller = await run_in_threadpool(self._lookup, token.strip())
            if caller is None:
                return None, (401, "the bearer token is not valid (hullab token create --workspace NAME)",
                              {"WWW-Authenticate": 'Bearer error="invalid_token"'})
            return caller, None
        if self.require_auth and scope["path"].rstrip("/") not in PUBLIC_API_PATHS:
            return None, (401, "this server requires a token: send Authorization: Bearer <token> "
                               "(hullab token create --workspace NAME prints one)",
                          {"WWW-Authenticate": "Bearer"})
        return access.OPEN, None

    def _lookup(self, token: str):
        with self.database.session() as session:
            return access.caller_for_token(session, token)
