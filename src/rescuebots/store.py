"""The experiment store: one SQLite file holding every experiment, whole.

It sits below both the optimiser (:mod:`rescuebots.optim`) and the experiments
(:mod:`rescuebots.experiment`): both write into it, and the report reads only from it.

Tables: ``meta`` (format, the current writer), ``experiments`` (settings by key), ``suites`` (the
full data of every scenario an experiment ran, by suite hash: a report needs no scenario file),
``runs`` (one optimiser run each, with its seed, versions, status and result), ``generations``
(best and mean score, wall time and the optimiser's full state after each generation),
``individuals`` (every weight set scored, with its per-trial scores), ``evaluations`` (chunks of
trials of a weight set, with every mission's score, steps and completion), ``comparisons`` (chunks
of trials of one policy under one condition of a comparison, with every mission's score, steps,
completion, failure, messages and bytes, and the versions that made them), ``study_chunks``
(chunks of trials of one cell of a study, with its levels and every mission's score, steps,
completion, failure and engine counters) and ``sessions`` (each
process that worked on an experiment and for how long: wall time survives a resume).

A generation or a chunk is written in one transaction, so a run killed at any moment loses at most
the work in flight, and the file stays consistent.

Opening:

* ``Store(path)`` for writing: a new file, or an existing store. One writer at a time: a second
  one stops at once with a line naming the first (its process id, command and start time). A file
  that is not a store (a 0-byte file included) is refused and never written.
* ``Store(path, readonly=True)`` for reading (``runs``, ``report``): never writes, works on
  read-only media.

On closing, a writer folds the write-ahead log back into the file, so the store is one
self-contained file that can be copied to another machine or onto read-only media.
"""

from __future__ import annotations

import contextlib
import csv
import json
import os
import socket
import sqlite3
import sys
import time
from pathlib import Path
from typing import Any, Iterator, Sequence

from rescuebots.errors import RescueError

FORMAT = "rescuebots-store-3"
SCHEMA = """
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS experiments(key TEXT PRIMARY KEY, kind TEXT NOT NULL, settings TEXT NOT NULL, created REAL NOT NULL);
CREATE TABLE IF NOT EXISTS suites(hash TEXT NOT NULL, idx INTEGER NOT NULL, name TEXT NOT NULL, data TEXT NOT NULL,
    PRIMARY KEY(hash, idx));
CREATE TABLE IF NOT EXISTS runs(
    id INTEGER PRIMARY KEY, experiment TEXT NOT NULL REFERENCES experiments(key), idx INTEGER NOT NULL,
    seed INTEGER NOT NULL, versions TEXT NOT NULL, status TEXT NOT NULL, started REAL NOT NULL, finished REAL,
    best_score REAL, best_weights TEXT, reason TEXT, generations INTEGER NOT NULL DEFAULT 0, UNIQUE(experiment, idx));
CREATE TABLE IF NOT EXISTS generations(
    run_id INTEGER NOT NULL REFERENCES runs(id), gen INTEGER NOT NULL, best REAL NOT NULL, mean REAL NOT NULL,
    wall_s REAL NOT NULL, state TEXT NOT NULL, bests TEXT NOT NULL, PRIMARY KEY(run_id, gen));
CREATE TABLE IF NOT EXISTS validations(
    run_id INTEGER NOT NULL REFERENCES runs(id), gen INTEGER NOT NULL, weights TEXT NOT NULL, score REAL NOT NULL,
    trial_scores TEXT NOT NULL, PRIMARY KEY(run_id, gen));
CREATE TABLE IF NOT EXISTS evaluations(
    experiment TEXT NOT NULL, label TEXT NOT NULL, chunk INTEGER NOT NULL, weights TEXT NOT NULL, conflicts INTEGER NOT NULL,
    seed INTEGER NOT NULL, trial_offset INTEGER NOT NULL, trials INTEGER NOT NULL, suite_scores TEXT NOT NULL,
    completed TEXT NOT NULL, mission_scores TEXT NOT NULL, mission_steps TEXT NOT NULL, mission_done TEXT NOT NULL,
    mission_failures TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY(experiment, label, chunk));
CREATE TABLE IF NOT EXISTS individuals(
    run_id INTEGER NOT NULL REFERENCES runs(id), gen INTEGER NOT NULL, idx INTEGER NOT NULL, weights TEXT NOT NULL,
    score REAL NOT NULL, trial_scores TEXT NOT NULL, PRIMARY KEY(run_id, gen, idx));
CREATE TABLE IF NOT EXISTS comparisons(
    experiment TEXT NOT NULL, arm TEXT NOT NULL, condition TEXT NOT NULL, chunk INTEGER NOT NULL, allocator TEXT NOT NULL,
    weights TEXT NOT NULL, conflicts INTEGER NOT NULL, loss REAL NOT NULL, range REAL, seed INTEGER NOT NULL,
    trial_offset INTEGER NOT NULL, trials INTEGER NOT NULL, mission_scores TEXT NOT NULL, mission_steps TEXT NOT NULL,
    mission_done TEXT NOT NULL, mission_failures TEXT NOT NULL, mission_messages TEXT NOT NULL, mission_bytes TEXT NOT NULL,
    versions TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY(experiment, arm, condition, chunk));
CREATE TABLE IF NOT EXISTS study_chunks(
    experiment TEXT NOT NULL, cell INTEGER NOT NULL, chunk INTEGER NOT NULL, levels TEXT NOT NULL, allocator TEXT NOT NULL,
    weights TEXT NOT NULL, conflicts INTEGER NOT NULL, seed INTEGER NOT NULL, trial_offset INTEGER NOT NULL, trials INTEGER NOT NULL,
    mission_scores TEXT NOT NULL, mission_steps TEXT NOT NULL, mission_done TEXT NOT NULL, mission_failures TEXT NOT NULL,
    mission_counters TEXT NOT NULL, versions TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY(experiment, cell, chunk));
CREATE TABLE IF NOT EXISTS sessions(
    id INTEGER PRIMARY KEY, experiment TEXT NOT NULL, command TEXT NOT NULL, started REAL NOT NULL, elapsed REAL NOT NULL);
"""
_TABLES = ("experiments", "suites", "runs", "generations", "individuals", "validations", "evaluations", "comparisons", "study_chunks",
           "sessions")


def versions() -> dict[str, str]:
    """Versions of what a result depends on."""
    import platform

    import numba
    import numpy

    from rescuebots import __version__
    from rescuebots._jitcache import source_hash

    # ``model``: a digest of the engine's and the model's sources (a model changed on purpose keeps
    # its version number until a release, so the number alone cannot tell two models apart)
    return {"rescuebots": __version__, "model": source_hash(), "numba": numba.__version__, "numpy": numpy.__version__,
            "python": platform.python_version()}


def _writes(method):  # noqa: ANN001, ANN201
    """Turn SQLite's failures (a full disk, a read-only file) into one-line errors naming the store."""
    import functools

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):  # noqa: ANN001, ANN002, ANN003, ANN202
        if self.readonly:
            raise RescueError("is open for reading only", source=str(self.path))
        try:
            return method(self, *args, **kwargs)
        except sqlite3.Error as e:
            raise RescueError(f"cannot be written ({e}); the store keeps everything committed before", source=str(self.path)) from None

    return wrapper


def _conflicts_column(conflicts: Any) -> int | str:
    """The conflict switch as stored: 1 or 0 for all or none (as before the decisions were taken
    apart), else the names of the decisions that are on, joined by ``+``."""
    if isinstance(conflicts, (bool, int)):
        return int(bool(conflicts))
    return "+".join(conflicts)


def _conflicts_value(column: int | str) -> bool | list[str]:
    """What :func:`_conflicts_column` stored, back: True, False, or the list of decisions on."""
    return bool(column) if isinstance(column, int) else [d for d in column.split("+") if d]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _dumps(v: Any) -> str:
    return json.dumps(v, separators=(",", ":"))


class Store:
    """An experiment store file.

    Args:
        path: The SQLite file; created when writing and missing (its folder must exist).
        create: Whether a missing file may be created.
        readonly: Open for reading only (never writes anything, works on read-only media).
        command: What is writing (shown to a second writer); default: this process's command line.

    Raises:
        RescueError: the file is missing (reading), not a rescuebots store, of another format,
            being written by another process, or cannot be opened; or missing, with the write-ahead
            log of a deleted store left beside it (which SQLite would replay into a new one).
    """

    def __init__(self, path: str | Path, create: bool = True, *, readonly: bool = False, command: str | None = None) -> None:
        self.path = Path(path)
        self.readonly = readonly
        self._lock: Any = None
        self._session: tuple[int, float] | None = None
        if len(self.path.name.encode()) > 255 - len("-journal"):  # SQLite's journal beside it needs a name too
            raise RescueError("has a name too long for a store (at most 247 bytes, for SQLite's journal files beside it); "
                              "give a shorter --store name", source=str(self.path))
        exists = os.path.lexists(self.path)
        if not exists and (readonly or not create):
            raise RescueError("no such store; check the path", source=str(self.path))
        if exists:
            self._check_file()
        elif not self.path.parent.is_dir():
            raise RescueError("its folder does not exist; create it first", source=str(self.path))
        elif (wal := self.path.with_name(self.path.name + "-wal")).exists():
            # SQLite would replay a log left by a deleted store into the new file: the old store's
            # experiments would come back, half of them perhaps
            raise RescueError(f"no store here, but its write-ahead log {wal.name} is left from one that was deleted: "
                              "restore the store, or move the log (and any -shm file) away; both are left untouched",
                              source=str(self.path))
        else:
            self._create()
            exists = True
        try:
            if readonly:
                self.db = self._connect_readonly()
            else:
                self.db = sqlite3.connect(self.path, timeout=30, isolation_level=None)
                self._take_lock(command)
            if exists:
                self._check_format()
            if not readonly:
                self.db.execute("PRAGMA journal_mode=WAL")
                self.db.execute("PRAGMA synchronous=FULL")
                self.db.execute("PRAGMA foreign_keys=ON")
                self.db.executescript(SCHEMA)
                self.db.execute("INSERT OR IGNORE INTO meta VALUES ('format', ?)", (FORMAT,))
                self.db.execute("INSERT OR REPLACE INTO meta VALUES ('writer', ?)", (_dumps(self._writer_info(command)),))
        except sqlite3.DatabaseError as e:
            self._release()
            raise RescueError(f"cannot be used as a store ({e})", source=str(self.path)) from None
        except BaseException:
            self._release()
            raise

    # ---- opening ----------------------------------------------------------------------------------
    def _check_file(self) -> None:
        import stat

        if self.path.is_dir():
            raise RescueError("is a folder, not a store file", source=str(self.path))
        try:
            mode = os.stat(self.path).st_mode
        except OSError as e:
            raise RescueError(f"cannot be read ({e.strerror})", source=str(self.path)) from None
        if not stat.S_ISREG(mode):
            # a named pipe would block the open below for ever, a device would be read or written
            raise RescueError("is not a regular file (a pipe, a device or a socket); give a store file name", source=str(self.path))
        try:
            with open(self.path, "rb") as f:
                head = f.read(16)
        except OSError as e:
            raise RescueError(f"cannot be read ({e.strerror})", source=str(self.path)) from None
        if not head:
            raise RescueError("is an empty file, not a rescuebots store; give a new file name (it is left untouched)", source=str(self.path))
        if head != b"SQLite format 3\x00":
            raise RescueError("is not a rescuebots store (not an SQLite file); give a new file name", source=str(self.path))

    def _create(self) -> None:
        """Make a new store beside the path, then link it into place: the path never holds a
        half-made file (a 0-byte file there would be refused as not a store)."""
        import tempfile

        try:
            fd, name = tempfile.mkstemp(prefix=".rescuebots-store-", suffix=".new", dir=self.path.parent)  # short: any store name fits
            os.close(fd)
            os.unlink(name)
            db = sqlite3.connect(name, isolation_level=None)
            db.executescript(SCHEMA)
            db.execute("INSERT INTO meta VALUES ('format', ?)", (FORMAT,))
            db.close()
            os.chmod(name, 0o666 & ~_umask())
            try:
                os.link(name, self.path)  # fails if another process made the store meanwhile: use theirs
            except FileExistsError:
                pass
            finally:
                os.unlink(name)
        except (OSError, sqlite3.Error) as e:
            raise RescueError(f"cannot be created ({getattr(e, 'strerror', None) or e})", source=str(self.path)) from None

    def _connect_readonly(self) -> sqlite3.Connection:
        uri = self.path.resolve().as_uri()
        db = sqlite3.connect(f"{uri}?mode=ro", uri=True, timeout=30, isolation_level=None)
        try:
            db.execute("SELECT COUNT(*) FROM sqlite_master").fetchone()
            return db
        except sqlite3.OperationalError:
            db.close()
        # A store left in WAL mode (its writer was killed) on read-only media: nothing can write
        # there, so reading it as immutable is exact.
        db = sqlite3.connect(f"{uri}?immutable=1", uri=True, timeout=30, isolation_level=None)
        db.execute("SELECT COUNT(*) FROM sqlite_master").fetchone()
        return db

    def _check_format(self) -> None:
        tables = {r[0] for r in self.db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        fmt = self._meta("format") if "meta" in tables else None
        if fmt is None:
            self._release()
            raise RescueError("is an SQLite file but not a rescuebots store; give a new file name", source=str(self.path))
        if fmt != FORMAT:
            self._release()
            raise RescueError(f"is a store of another format ({fmt}; this version reads {FORMAT}); run again into a new store",
                              source=str(self.path))

    def _writer_info(self, command: str | None) -> dict[str, Any]:
        cmd = command or " ".join([Path(sys.argv[0]).name if sys.argv and sys.argv[0] else "python", *sys.argv[1:]])
        return {"pid": os.getpid(), "host": socket.gethostname(), "command": cmd[:200], "since": time.time()}

    def _take_lock(self, command: str | None) -> None:
        """One writer at a time: an advisory lock on the file (released when the process ends)."""
        import fcntl

        self._lock = open(self.path, "rb")  # noqa: SIM115 - held for the store's life
        try:
            fcntl.flock(self._lock.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            other = "another process"
            try:
                row = self.db.execute("SELECT value FROM meta WHERE key='writer'").fetchone()
                if row:
                    w = json.loads(row[0])
                    other = (f"process {w['pid']} on {w['host']} ('{w['command']}', since "
                             f"{time.strftime('%Y-%m-%d %H:%M:%S', time.localtime(w['since']))})")
            except (sqlite3.Error, ValueError, KeyError):
                pass
            self._release()
            raise RescueError(f"is being written by {other}; wait for it to finish, or use another store", source=str(self.path)) from None

    def _release(self) -> None:
        for thing in ("db", "_lock"):
            obj = getattr(self, thing, None)
            if obj is not None:
                try:
                    obj.close()
                except Exception:  # noqa: BLE001 - closing on an error path
                    pass
                setattr(self, thing, None)

    def _meta(self, key: str) -> str | None:
        row = self.db.execute("SELECT value FROM meta WHERE key=?", (key,)).fetchone()
        return row[0] if row else None

    def close(self) -> None:
        """Close the file; a writer first folds its log back in (one self-contained file)."""
        if self.db is None:
            return
        if not self.readonly:
            try:
                self.db.execute("PRAGMA wal_checkpoint(TRUNCATE)")
                self.db.execute("PRAGMA journal_mode=DELETE")
            except sqlite3.Error:
                pass  # a reader still has it open: the log stays, and is folded in next time
        self._release()

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @contextlib.contextmanager
    def _transaction(self) -> Iterator[None]:
        """One write transaction: everything inside is committed together, or (on any exception,
        a kill included) none of it."""
        self.db.execute("BEGIN IMMEDIATE")
        try:
            yield
            self.db.execute("COMMIT")
        except BaseException:
            self.db.execute("ROLLBACK")
            raise

    # ---- sessions: the wall time of every process that worked on an experiment ----------------
    @_writes
    def begin_session(self, experiment: str, command: str) -> None:
        """Count this process's time toward ``experiment`` (updated with every commit)."""
        cur = self.db.execute("INSERT INTO sessions(experiment, command, started, elapsed) VALUES (?, ?, ?, 0)",
                              (experiment, command, time.time()))
        self._session = (int(cur.lastrowid), time.perf_counter())

    def _tick(self) -> None:
        if self._session is not None:
            sid, t0 = self._session
            self.db.execute("UPDATE sessions SET elapsed=? WHERE id=?", (time.perf_counter() - t0, sid))

    @_writes
    def end_session(self) -> None:
        """Record the session's final time."""
        self._tick()
        self._session = None

    def sessions(self, experiment: str) -> list[dict[str, Any]]:
        """Every session of ``experiment``: command, started (epoch s), elapsed (s)."""
        return [{"command": c, "started": s, "elapsed": e} for c, s, e in
                self.db.execute("SELECT command, started, elapsed FROM sessions WHERE experiment=? ORDER BY id", (experiment,))]

    # ---- experiments, suites and runs -----------------------------------------------------------
    def wall_time(self, experiment: str) -> tuple[float, int]:
        """The wall time (s) the sessions of an experiment took together, and how many there were."""
        sessions = self.sessions(experiment)
        return float(sum(x["elapsed"] for x in sessions)), len(sessions)

    def experiments(self, kind: str | None = None) -> dict[str, dict[str, Any]]:
        """Settings of the stored experiments (of ``kind``, or all), by key, oldest first."""
        if kind is None:
            cur = self.db.execute("SELECT key, settings FROM experiments ORDER BY created, key")
        else:
            cur = self.db.execute("SELECT key, settings FROM experiments WHERE kind=? ORDER BY created, key", (kind,))
        return {k: json.loads(s) for k, s in cur}

    def experiment_list(self) -> list[dict[str, Any]]:
        """Every experiment: key, kind, settings, created (epoch s), oldest first."""
        return [{"key": k, "kind": kd, "settings": json.loads(s), "created": c}
                for k, kd, s, c in self.db.execute("SELECT key, kind, settings, created FROM experiments ORDER BY created, key")]

    def find_experiment(self, kind: str, prefix: str | None) -> str:
        """The key of the one experiment of ``kind`` (or the one whose key starts with ``prefix``).

        Raises:
            RescueError: none, or several without a prefix that picks one (listing them).
        """
        keys = list(self.experiments(kind))
        if prefix is not None:
            keys = [k for k in keys if k.startswith(prefix)]
        if len(keys) == 1:
            return keys[0]
        name = {"reproduce": "reproduction"}.get(kind, f"{kind} experiment")
        if not keys:
            what = f"no {name}" + (f" with id {prefix!r}" if prefix else "")
            raise RescueError(f"holds {what}; see 'rescuebots runs list --store {self.path}'", source=str(self.path),
                              field="--experiment" if prefix else None)
        raise RescueError(f"holds {len(keys)} {name}s ({', '.join(keys)}); choose one with --experiment ID",
                          source=str(self.path), field="--experiment")

    @_writes
    def add_experiment(self, key: str, kind: str, settings: dict[str, Any]) -> None:
        """Record an experiment's settings and the model that runs it (once).

        Raises:
            RescueError: when the store holds this experiment from another model (the engine's and
                the model's sources differ, :func:`versions`' ``model``): resuming would mix the two.
        """
        now = versions()["model"]
        with self._transaction():
            fresh = self.db.execute("SELECT 1 FROM experiments WHERE key=?", (key,)).fetchone() is None
            row = self.db.execute("SELECT value FROM meta WHERE key=?", (f"model:{key}",)).fetchone()
            if not fresh and (row is None or row[0] != now):
                made = f"model {row[0]}" if row else "a model it did not record (an older rescuebots)"
                raise RescueError(f"holds experiment {key} from {made}, and this is model {now}: resuming would mix results of two "
                                  "models; run it into a new store (--store), or only report on this one", source=str(self.path))
            self.db.execute("INSERT OR IGNORE INTO experiments VALUES (?, ?, ?, ?)", (key, kind, json.dumps(settings, sort_keys=True), time.time()))
            self.db.execute("INSERT OR IGNORE INTO meta VALUES (?, ?)", (f"model:{key}", now))

    @_writes
    def add_suite(self, suite_hash: str, scenarios: Sequence[Any]) -> None:
        """Keep the full data of a suite's scenarios (once per hash)."""
        from rescuebots.model.io import to_data

        if self.db.execute("SELECT 1 FROM suites WHERE hash=? LIMIT 1", (suite_hash,)).fetchone():
            return
        with self._transaction():
            self.db.executemany("INSERT INTO suites VALUES (?, ?, ?, ?)",
                                [(suite_hash, i, s.name, json.dumps(to_data(s) | {"name": s.name}, sort_keys=True))
                                 for i, s in enumerate(scenarios)])

    def suite(self, suite_hash: str) -> list[Any]:
        """The stored scenarios of a suite, validated again, in order.

        Raises:
            RescueError: when the store does not hold them.
        """
        from rescuebots.model.io import scenario_from_data

        rows = self.db.execute("SELECT name, data FROM suites WHERE hash=? ORDER BY idx", (suite_hash,)).fetchall()
        if not rows:
            raise RescueError(f"does not hold the scenarios of suite {suite_hash}", source=str(self.path))
        return [scenario_from_data(json.loads(d), f"{self.path}:{n}") for n, d in rows]

    @_writes
    def run(self, experiment: str, idx: int, seed: int) -> dict[str, Any]:
        """The run ``idx`` of an experiment, created if new."""
        self.db.execute(
            "INSERT OR IGNORE INTO runs(experiment, idx, seed, versions, status, started) VALUES (?, ?, ?, ?, 'running', ?)",
            (experiment, idx, seed, json.dumps(versions()), time.time()),
        )
        return self.get_run_by(experiment, idx)

    def get_run_by(self, experiment: str, idx: int) -> dict[str, Any]:
        """The run ``idx`` of ``experiment``."""
        row = self.db.execute("SELECT id FROM runs WHERE experiment=? AND idx=?", (experiment, idx)).fetchone()
        if row is None:
            raise RescueError(f"holds no run {idx} of experiment {experiment}", source=str(self.path))
        return self.get_run(row[0])

    def get_run(self, run_id: int) -> dict[str, Any]:
        """One run as a mapping (``settings`` included)."""
        cur = self.db.execute(
            "SELECT r.id, r.experiment, r.idx, r.seed, r.versions, r.status, r.started, r.finished, r.best_score, r.best_weights,"
            " r.reason, r.generations, e.settings FROM runs r JOIN experiments e ON e.key = r.experiment WHERE r.id=?", (run_id,))
        row = cur.fetchone()
        if row is None:
            raise RescueError(f"no run {run_id} in this store; see 'rescuebots runs list'", source=str(self.path))
        keys = [d[0] for d in cur.description]
        rec = dict(zip(keys, row))
        rec["versions"] = json.loads(rec["versions"])
        rec["settings"] = json.loads(rec["settings"])
        rec["best_weights"] = json.loads(rec["best_weights"]) if rec["best_weights"] else None
        return rec

    def runs(self, experiment: str | None = None) -> list[dict[str, Any]]:
        """Every run (of ``experiment``, or all), in order."""
        if experiment is None:
            ids = self.db.execute("SELECT id FROM runs ORDER BY id")
        else:
            ids = self.db.execute("SELECT id FROM runs WHERE experiment=? ORDER BY idx", (experiment,))
        return [self.get_run(r[0]) for r in ids.fetchall()]

    def last_generation(self, run_id: int) -> dict[str, Any] | None:
        """The last committed generation of a run (its state and the bests so far)."""
        row = self.db.execute("SELECT gen, state, bests FROM generations WHERE run_id=? ORDER BY gen DESC LIMIT 1", (run_id,)).fetchone()
        if row is None:
            return None
        return {"gen": row[0], "state": json.loads(row[1]), "bests": json.loads(row[2])}

    def generations(self, run_id: int) -> list[dict[str, Any]]:
        """Every generation of a run: gen, best, mean, wall_s."""
        return [{"gen": g, "best": b, "mean": m, "wall_s": w} for g, b, m, w in
                self.db.execute("SELECT gen, best, mean, wall_s FROM generations WHERE run_id=? ORDER BY gen", (run_id,))]

    def validations(self, run_id: int) -> list[dict[str, Any]]:
        """Each generation's champion of a run and its score on the validation batch, by generation
        (none for a run without validation, or in a store written before validation existed)."""
        if not self._has_table("validations"):
            return []
        return [{"gen": g, "weights": json.loads(w), "score": s, "trial_scores": json.loads(t)} for g, w, s, t in
                self.db.execute("SELECT gen, weights, score, trial_scores FROM validations WHERE run_id=? ORDER BY gen", (run_id,))]

    def _has_table(self, name: str) -> bool:
        return self.db.execute("SELECT 1 FROM sqlite_master WHERE type='table' AND name=?", (name,)).fetchone() is not None

    @_writes
    def commit_generation(self, run_id: int, gen: int, weights: Any, scores: Any, trial_scores: Any, state: dict[str, Any],
                          bests: list[float], wall_s: float, *, champion: Any = None,
                          validated: tuple[float, list[int]] | None = None) -> None:
        """Write one generation, its weight sets and the optimiser's state, atomically; with
        ``champion`` and ``validated`` (score, suite scores of the validation trials), its
        champion's validation too."""
        with self._transaction():
            if champion is not None and validated is not None:
                self.db.execute("INSERT INTO validations VALUES (?, ?, ?, ?, ?)",
                                (run_id, gen, json.dumps([float(v) for v in champion]), float(validated[0]), json.dumps(validated[1])))
            self.db.executemany(
                "INSERT INTO individuals VALUES (?, ?, ?, ?, ?, ?)",
                [(run_id, gen, i, json.dumps([float(v) for v in w]), float(s), json.dumps([int(v) for v in ts]))
                 for i, (w, s, ts) in enumerate(zip(weights, scores, trial_scores))],
            )
            self.db.execute("INSERT INTO generations VALUES (?, ?, ?, ?, ?, ?, ?)",
                            (run_id, gen, float(min(scores)), float(sum(scores) / len(scores)), wall_s, json.dumps(state), json.dumps(bests)))
            self.db.execute("UPDATE runs SET generations=? WHERE id=?", (gen + 1, run_id))
            self._tick()

    @_writes
    def finish_run(self, run_id: int, best_weights: list[float], best_score: float, reason: str) -> None:
        """Mark a run finished with its result."""
        self.db.execute("UPDATE runs SET status='finished', finished=?, best_score=?, best_weights=?, reason=? WHERE id=?",
                        (time.time(), best_score, json.dumps(best_weights), reason, run_id))

    @_writes
    def add_evaluation(self, experiment: str, label: str, chunk: int, weights: list[float], conflicts: bool, seed: int,
                       trial_offset: int, scores: Any, steps: Any, done: Any, failures: Any, wall_s: float) -> None:
        """Store one chunk of trials of a weight set.

        Args:
            scores, steps, done, failures: Each mission's score, steps, completion and failure cause
                (-1 completed, else an index of :data:`rescuebots.engine.api.FAILURE_CAUSES`),
                shape (trials, scenarios).
        """
        import numpy as np

        sc = np.asarray(scores, dtype=np.int64)
        st = np.asarray(steps, dtype=np.int64)
        dn = np.asarray(done, dtype=bool)
        fl = np.asarray(failures, dtype=np.int64)
        with self._transaction():
            self.db.execute("INSERT INTO evaluations VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                            (experiment, label, chunk, json.dumps(weights), _conflicts_column(conflicts), seed, trial_offset, int(sc.shape[0]),
                             _dumps(sc.sum(axis=1).tolist()), _dumps(dn.sum(axis=1).tolist()), _dumps(sc.tolist()),
                             _dumps(st.tolist()), _dumps(dn.astype(int).tolist()), _dumps(fl.tolist()), wall_s))
            self._tick()

    def evaluation_chunks(self, experiment: str, label: str) -> list[dict[str, Any]]:
        """The stored chunks of one evaluation, in order (per-mission arrays as nested lists)."""
        cur = self.db.execute("SELECT chunk, weights, conflicts, seed, trial_offset, trials, suite_scores, completed, mission_scores, "
                              "mission_steps, mission_done, mission_failures, wall_s FROM evaluations WHERE experiment=? AND label=? ORDER BY chunk",
                              (experiment, label))
        return [{"chunk": c, "weights": json.loads(w), "conflicts": _conflicts_value(cf), "seed": sd, "trial_offset": to, "trials": n,
                 "suite_scores": json.loads(ss), "completed": json.loads(cp), "scores": json.loads(ms), "steps": json.loads(mt),
                 "done": json.loads(md), "failures": json.loads(mf), "wall_s": ws}
                for c, w, cf, sd, to, n, ss, cp, ms, mt, md, mf, ws in cur]

    @_writes
    def add_comparison(self, experiment: str, arm: str, condition: str, chunk: int, *, allocator: str, weights: list[float],
                       conflicts: bool, loss: float, crange: float | None, seed: int, trial_offset: int, missions: Sequence[Any],
                       wall_s: float) -> None:
        """Store one chunk of trials of one arm (policy and weights) under one condition of a comparison.

        Args:
            missions: Each mission's score, steps, completion, failure cause, messages and bytes,
                six arrays of shape (trials, scenarios).
        """
        import numpy as np

        arrays = [np.asarray(a, dtype=np.int64).tolist() for a in missions]
        with self._transaction():
            self.db.execute("INSERT INTO comparisons VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                            (experiment, arm, condition, chunk, allocator, json.dumps(weights), int(conflicts), float(loss),
                             None if crange is None else float(crange), seed, trial_offset, len(arrays[0]),
                             *(_dumps(a) for a in arrays), _dumps(versions()), wall_s))
            self._tick()

    def comparison_chunks(self, experiment: str) -> list[dict[str, Any]]:
        """Every stored chunk of a comparison, by arm, condition and chunk (per-mission arrays as nested lists)."""
        cur = self.db.execute("SELECT arm, condition, chunk, allocator, weights, conflicts, loss, range, seed, trial_offset, trials, "
                              "mission_scores, mission_steps, mission_done, mission_failures, mission_messages, mission_bytes, "
                              "versions, wall_s FROM comparisons WHERE experiment=? ORDER BY arm, condition, chunk", (experiment,))
        keys = ("arm", "condition", "chunk", "allocator", "weights", "conflicts", "loss", "range", "seed", "trial_offset", "trials",
                "scores", "steps", "done", "failures", "messages", "bytes", "versions", "wall_s")
        out = []
        for row in cur:
            d = dict(zip(keys, row))
            for k in ("weights", "scores", "steps", "done", "failures", "messages", "bytes", "versions"):
                d[k] = json.loads(d[k])
            d["conflicts"] = bool(d["conflicts"])
            out.append(d)
        return out

    @_writes
    def add_study_chunk(self, experiment: str, cell: int, chunk: int, *, levels: dict[str, Any], allocator: str, weights: list[float],
                        conflicts: bool, seed: int, trial_offset: int, missions: Sequence[Any], wall_s: float) -> None:
        """Store one chunk of trials of one cell of a study.

        Args:
            missions: Each mission's score, steps, completion and failure cause, four arrays of
                shape (trials, scenarios), and its engine counters (trials, scenarios, counters;
                :data:`rescuebots.engine.kernel.COUNTER_NAMES`).
        """
        import numpy as np

        arrays = [np.asarray(a, dtype=np.int64).tolist() for a in missions]
        with self._transaction():
            self.db.execute("INSERT INTO study_chunks VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                            (experiment, cell, chunk, json.dumps(levels), allocator, json.dumps(weights), int(conflicts), seed, trial_offset,
                             len(arrays[0]), *(_dumps(a) for a in arrays), _dumps(versions()), wall_s))
            self._tick()

    def study_chunks(self, experiment: str, arrays: bool = True) -> list[dict[str, Any]]:
        """Every stored chunk of a study, by cell and chunk (per-mission arrays as nested lists; none with ``arrays=False``)."""
        if not self._has_table("study_chunks"):
            return []
        cols = ["cell", "chunk", "levels", "allocator", "weights", "conflicts", "seed", "trial_offset", "trials", "versions", "wall_s"]
        names = {"mission_scores": "scores", "mission_steps": "steps", "mission_done": "done", "mission_failures": "failures",
                 "mission_counters": "counters"}
        if arrays:
            cols += list(names)
        cur = self.db.execute(f"SELECT {', '.join(cols)} FROM study_chunks WHERE experiment=? ORDER BY cell, chunk",  # noqa: S608
                              (experiment,))
        out = []
        for row in cur:
            d = {names.get(k, k): v for k, v in zip(cols, row)}
            for k in ("levels", "weights", "versions", *(names.values() if arrays else ())):
                d[k] = json.loads(d[k])
            d["conflicts"] = bool(d["conflicts"])
            out.append(d)
        return out

    def integrity(self) -> str:
        """``PRAGMA integrity_check``'s answer (``ok`` when sound)."""
        return self.db.execute("PRAGMA integrity_check").fetchone()[0]

    def export_csv(self, out: Path) -> list[Path]:
        """Write every table as CSV into the folder ``out`` (created); returns the files."""
        files = []
        for table in (t for t in _TABLES if self._has_table(t)):
            cur = self.db.execute(f"SELECT * FROM {table}")  # noqa: S608 - fixed names
            p = out / f"{table}.csv"
            with open(p, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow([d[0] for d in cur.description])
                w.writerows(cur)
            files.append(p)
        return files
