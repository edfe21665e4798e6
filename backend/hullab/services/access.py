"""Who is asking: workspaces, API tokens, and what a caller may see and change.

The API's access guard resolves the bearer token once per request and sets the caller here
(a context variable, so that every service and the threads FastAPI runs them in see it
without passing it through each signature). Three kinds of caller:

- open (no token, ``HULLAB_REQUIRE_AUTH`` off: the embedded single-user default) sees and
  changes everything, as before workspaces existed;
- a workspace (a valid token) sees its own rows and the shared ones (``workspace_id`` NULL:
  the demo hulls and studies), and changes only its own; another workspace's ids are 404;
- nobody else gets past the guard when auth is required.

Demo hulls are read-only for every caller (a fuzz run deleted them).
"""

from __future__ import annotations

import hashlib
import secrets
from contextvars import ContextVar
from dataclasses import dataclass

from sqlalchemy import select
from sqlalchemy.orm import Session

from hullab.db.models import ApiToken, Workspace

from .errors import ServiceError

TOKEN_PREFIX = "hlb_"
MAX_WORKSPACE_NAME = 100


@dataclass(frozen=True)
class Caller:
    workspace_id: int | None = None  # None: open mode, everything

    @property
    def scoped(self) -> bool:
        return self.workspace_id is not None


OPEN = Caller()
_caller: ContextVar[Caller] = ContextVar("hullab_caller", default=OPEN)


def current() -> Caller:
    return _caller.get()


def set_caller(caller: Caller):
    """Set the caller for this request (returns the reset token of the context variable)."""
    return _caller.set(caller)


def reset_caller(token) -> None:
    _caller.reset(token)


def owner_id() -> int | None:
    """The workspace new rows belong to (None in open mode)."""
    return current().workspace_id


def visible(row) -> bool:
    """May the caller read ``row`` (a hull, study or job)?"""
    caller = current()
    return not caller.scoped or row.workspace_id in (None, caller.workspace_id)


def visible_clause(model):
    """The WHERE clause of a listing: everything in open mode, else own and shared rows."""
    caller = current()
    if not caller.scoped:
        return True
    return (model.workspace_id == caller.workspace_id) | model.workspace_id.is_(None)


def same_owner_clause(model):
    """Rows of exactly the caller's owner (a job may be reused only by who could read it)."""
    ws = owner_id()
    return model.workspace_id.is_(None) if ws is None else model.workspace_id == ws


def check_writable(row, what: str) -> None:
    """403 unless the caller may change ``row``; a shared row is read-only for workspaces."""
    if current().scoped and row.workspace_id != current().workspace_id:
        raise ServiceError(403, f"{what} is shared (a demo) and read-only; copy it into your workspace",
                           title="Read-only")


# ---- tokens -------------------------------------------------------------------------------------

def token_digest(token: str) -> str:
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


def create_token(session: Session, workspace: str) -> str:
    """A new token for ``workspace`` (created if new); only its SHA-256 is stored."""
    name = workspace.strip()
    if not name or len(name) > MAX_WORKSPACE_NAME or not name.isprintable():
        raise ValueError(f"workspace: a printable name of 1 to {MAX_WORKSPACE_NAME} characters")
    row = session.scalar(select(Workspace).where(Workspace.name == name))
    if row is None:
        row = Workspace(name=name)
        session.add(row)
        session.flush()
    token = TOKEN_PREFIX + secrets.token_urlsafe(32)
    session.add(ApiToken(workspace_id=row.id, token_sha256=token_digest(token)))
    session.commit()
    return token


def caller_for_token(session: Session, token: str) -> Caller | None:
    """The caller a bearer token stands for, or None if it is unknown."""
    if not token or len(token) > 200:
        return None
    workspace_id = session.scalar(select(ApiToken.workspace_id).where(ApiToken.token_sha256 == token_digest(token)))
    return None if workspace_id is None else Caller(workspace_id)
