"""The server's session store: SQLite (stdlib ``sqlite3``, WAL), one file, safe across ``kill -9``.

A turn is committed in one transaction: its messages, its reply and tick events, the session's plain-data
state (blackboard values and the plan the user was shown) and the transcript's length after it. Before the
turn runs, a ``pending`` row records the message; a server killed mid-turn leaves only that row, the turn is
re-run when the same ``message_id`` is sent again, and a finished turn sent again is answered from the store
(no message is lost or duplicated). WAL with ``synchronous=NORMAL`` keeps every committed turn through a
crash of the process (a power cut may lose the last ones).
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    id TEXT PRIMARY KEY, created REAL NOT NULL, updated REAL NOT NULL, tree TEXT NOT NULL, domain TEXT NOT NULL,
    state TEXT NOT NULL, transcript TEXT, transcript_pos INTEGER NOT NULL DEFAULT 0,
    turns INTEGER NOT NULL DEFAULT 0);
CREATE TABLE IF NOT EXISTS messages (
    session TEXT NOT NULL, seq INTEGER NOT NULL, turn INTEGER NOT NULL, role TEXT NOT NULL, content TEXT NOT NULL,
    time REAL NOT NULL, PRIMARY KEY (session, seq));
CREATE TABLE IF NOT EXISTS turns (
    session TEXT NOT NULL, turn INTEGER NOT NULL, message_id TEXT NOT NULL, text TEXT NOT NULL,
    status TEXT NOT NULL CHECK (status IN ('pending', 'done')), reply TEXT, ticks TEXT, started REAL NOT NULL,
    finished REAL, PRIMARY KEY (session, turn), UNIQUE (session, message_id));
"""


@dataclass
class Record:
    """A stored session: enough to re-create and continue it."""

    id: str
    created: float
    tree: str
    domain: str
    state: dict[str, Any]  # blackboard, shown
    history: list[list[Any]]  # [role, content, time] per message
    transcript: str | None
    transcript_pos: int
    turns: int
    pending: dict[str, Any] | None  # the turn a crash interrupted: message_id, text


class Store:
    """Sessions in one SQLite file; every method is safe to call from any thread."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None)
        self._lock = threading.Lock()
        with self._lock:
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.executescript(SCHEMA)

    def close(self) -> None:
        """Close the database."""
        with self._lock:
            self._db.close()

    def _write(self, statements: list[tuple[str, tuple]]) -> None:
        with self._lock:
            self._db.execute("BEGIN IMMEDIATE")
            try:
                for sql, params in statements:
                    self._db.execute(sql, params)
            except BaseException:
                self._db.execute("ROLLBACK")
                raise
            self._db.execute("COMMIT")

    def _rows(self, sql: str, params: tuple = ()) -> list[tuple]:
        with self._lock:
            return self._db.execute(sql, params).fetchall()

    @staticmethod
    def _message_rows(session: str, start: int, turn: int, history: list[list[Any]]) -> list[tuple[str, tuple]]:
        return [("INSERT INTO messages VALUES (?, ?, ?, ?, ?, ?)", (session, start + i, turn, role, content, at))
                for i, (role, content, at) in enumerate(history[start:])]

    def create(self, session: str, tree: str, domain: str, snapshot: dict[str, Any], transcript: str | None,
               transcript_pos: int) -> None:
        """A new session with its greeting (``snapshot`` from ``Session.snapshot()``)."""
        now = time.time()
        state = {k: v for k, v in snapshot.items() if k != "history"}
        self._write([("INSERT INTO sessions VALUES (?, ?, ?, ?, ?, ?, ?, ?, 0)",
                      (session, now, now, tree, domain, json.dumps(state), transcript, transcript_pos)),
                     *self._message_rows(session, 0, 0, snapshot["history"])])

    def load(self, session: str) -> Record | None:
        """The stored session with its history and pending turn, or None."""
        rows = self._rows("SELECT id, created, tree, domain, state, transcript, transcript_pos, turns FROM sessions "
                          "WHERE id = ?", (session,))
        if not rows:
            return None
        sid, created, tree, domain, state, transcript, pos, turns = rows[0]
        history = [list(r) for r in self._rows("SELECT role, content, time FROM messages WHERE session = ? "
                                               "ORDER BY seq", (session,))]
        pending = self._rows("SELECT message_id, text FROM turns WHERE session = ? AND status = 'pending'", (session,))
        return Record(sid, created, tree, domain, json.loads(state), history, transcript, pos, turns,
                      {"message_id": pending[0][0], "text": pending[0][1]} if pending else None)

    def exists(self, session: str) -> bool:
        """Whether the session is stored."""
        return bool(self._rows("SELECT 1 FROM sessions WHERE id = ?", (session,)))

    def ids(self) -> list[str]:
        """The stored session ids, oldest first."""
        return [r[0] for r in self._rows("SELECT id FROM sessions ORDER BY created")]

    def done_turn(self, session: str, message_id: str) -> dict[str, Any] | None:
        """The stored reply of a finished turn with this message id, if any."""
        rows = self._rows("SELECT reply FROM turns WHERE session = ? AND message_id = ? AND status = 'done'",
                          (session, message_id))
        return json.loads(rows[0][0]) if rows else None

    def begin_turn(self, session: str, turn: int, message_id: str, text: str) -> None:
        """Record the message of a turn about to run (replacing a turn a crash interrupted)."""
        self._write([("DELETE FROM turns WHERE session = ? AND status = 'pending'", (session,)),
                     ("INSERT INTO turns VALUES (?, ?, ?, ?, 'pending', NULL, NULL, ?, NULL)",
                      (session, turn, message_id, text, time.time()))])

    def commit_turn(self, session: str, turn: int, reply: dict[str, Any], ticks: list[dict[str, Any]],
                    snapshot: dict[str, Any], stored_messages: int, transcript_pos: int) -> None:
        """Everything a finished turn changed, in one transaction."""
        state = {k: v for k, v in snapshot.items() if k != "history"}
        self._write([
            ("UPDATE turns SET status = 'done', reply = ?, ticks = ?, finished = ? WHERE session = ? AND turn = ?",
             (json.dumps(reply), json.dumps(ticks), time.time(), session, turn)),
            ("UPDATE sessions SET state = ?, transcript_pos = ?, turns = ?, updated = ? WHERE id = ?",
             (json.dumps(state), transcript_pos, turn, time.time(), session)),
            *self._message_rows(session, stored_messages, turn, snapshot["history"])])

    def ticks(self, session: str) -> list[dict[str, Any]]:
        """Every tick event of the session's finished turns, in order."""
        rows = self._rows("SELECT ticks FROM turns WHERE session = ? AND status = 'done' ORDER BY turn", (session,))
        return [tick for (ticks,) in rows for tick in json.loads(ticks)]

    def messages(self, session: str) -> list[dict[str, Any]]:
        """The session's messages in order, with their turn."""
        rows = self._rows("SELECT seq, turn, role, content, time FROM messages WHERE session = ? ORDER BY seq",
                          (session,))
        return [{"seq": s, "turn": t, "role": r, "content": c, "time": at} for s, t, r, c, at in rows]

    def delete(self, session: str) -> None:
        """Delete the session with its messages and turns."""
        self._write([(f"DELETE FROM {table} WHERE {column} = ?", (session,))
                     for table, column in (("turns", "session"), ("messages", "session"), ("sessions", "id"))])
