"""The experiment store: one SQLite file holding every experiment, whole.

It sits below both the optimiser (:mod:`rescuebots.optim`) and the experiments
(:mod:`rescuebots.experiment`): both write into it, and the report reads only from it.

Tables: ``meta`` (format, the current writer), ``experiments`` (settings by key), ``suites`` (the
full data of every scenario an experiment ran, by suite hash: a report needs no scenario file),
``runs`` (one optimiser run each, with its seed, versions, status and result), ``generations``
(best and mean score, wall time and the optimiser's full state after each generation),
``individuals`` (every weight set scored, with its per-trial scores), ``chunks`` (a chunk of
trials of one part of an experiment, whatever its kind: a reproduction's evaluation, a
comparison's arm under a condition, a study's cell; with what ran, every mission's numbers and
the versions that made them) and ``sessions`` (each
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

FORMAT = "rescuebots-store-4"
#: The one table of chunks, whatever the experiment's kind (see :meth:`Store.add_chunk`).
CHUNKS = """CREATE TABLE IF NOT EXISTS {schema}chunks(
    experiment TEXT NOT NULL, part TEXT NOT NULL, chunk INTEGER NOT NULL, run TEXT NOT NULL, seed INTEGER NOT NULL,
    trial_offset INTEGER NOT NULL, trials INTEGER NOT NULL, missions TEXT NOT NULL, versions TEXT NOT NULL, wall_s REAL NOT NULL,
    PRIMARY KEY(experiment, part, chunk));"""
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
CREATE TABLE IF NOT EXISTS individuals(
    run_id INTEGER NOT NULL REFERENCES runs(id), gen INTEGER NOT NULL, idx INTEGER NOT NULL, weights TEXT NOT NULL,
    score REAL NOT NULL, trial_scores TEXT NOT NULL, PRIMARY KEY(run_id, gen, idx));
CREATE TABLE IF NOT EXISTS sessions(
    id INTEGER PRIMARY KEY, experiment TEXT NOT NULL, command TEXT NOT NULL, started REAL NOT NULL, elapsed REAL NOT NULL);
""" + CHUNKS.format(schema="")
_TABLES = ("experiments", "suites", "runs", "generations", "individuals", "validations", "chunks", "sessions")


def _chunks_of_store_3(db: sqlite3.Connection, schema: str) -> None:
    """Copy the chunk tables of a ``rescuebots-store-3`` store (``evaluations``, ``comparisons``,
    ``study_chunks``: one per kind) into the table ``chunks`` of ``schema`` (``main``, or ``temp`` to
    read a store it may not write), each row as :meth:`Store.add_chunk` would have written it."""
    db.execute(CHUNKS.format(schema=f"{schema}."))
    tables = {r[0] for r in db.execute("SELECT name FROM main.sqlite_master WHERE type='table'")}

    def arrays(**cols: str) -> str:  # the stored JSON arrays, joined as they are (no parse, no dump)
        return "{" + ",".join(f'"{k}":{v}' for k, v in cols.items()) + "}"

    rows: list[tuple[Any, ...]] = []
    if "evaluations" in tables:
        for e, label, ch, w, cf, seed, off, n, ms, mt, md, mf, wall in db.execute(
                "SELECT experiment, label, chunk, weights, conflicts, seed, trial_offset, trials, mission_scores, mission_steps, "
                "mission_done, mission_failures, wall_s FROM main.evaluations"):
            run = {"weights": json.loads(w), "conflicts": _conflicts_value(cf)}
            rows.append((e, label, ch, _dumps(run), seed, off, n, arrays(scores=ms, steps=mt, done=md, failures=mf), "{}", wall))
    if "comparisons" in tables:
        for (e, arm, cond, ch, alloc, w, cf, loss, rng, seed, off, n, ms, mt, md, mf, mm, mb, ver, wall) in db.execute(
                "SELECT * FROM main.comparisons"):
            run = {"arm": arm, "condition": cond, "allocator": alloc, "weights": json.loads(w), "conflicts": bool(cf), "loss": loss,
                   "range": rng}
            rows.append((e, f"{arm}/{cond}", ch, _dumps(run), seed, off, n,
                         arrays(scores=ms, steps=mt, done=md, failures=mf, messages=mm, bytes=mb), ver, wall))
    if "study_chunks" in tables:
        for e, cell, ch, lv, alloc, w, cf, seed, off, n, ms, mt, md, mf, mc, ver, wall in db.execute("SELECT * FROM main.study_chunks"):
            run = {"cell": cell, "levels": json.loads(lv), "allocator": alloc, "weights": json.loads(w), "conflicts": bool(cf)}
            rows.append((e, str(cell), ch, _dumps(run), seed, off, n, arrays(scores=ms, steps=mt, done=md, failures=mf, counters=mc),
                         ver, wall))
    db.executemany(f"INSERT INTO {schema}.chunks VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", rows)


#: The earlier formats this version opens, each with what brings its chunks to this format's table.
_EARLIER = {"rescuebots-store-3": ("evaluations", "comparisons", "study_chunks")}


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


def _conflicts_value(column: int | str) -> bool | list[str]:
    """The conflict switch as a ``rescuebots-store-3`` store kept it, back: 1 or 0 for all or none,
    else the names of the decisions on joined by ``+``; as True, False or the list of decisions on."""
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
        if fmt in _EARLIER:
            self._open_earlier(fmt)
        elif fmt != FORMAT:
            self._release()
            raise RescueError(f"is a store of another format ({fmt}; this version reads {FORMAT} and "
                              f"{', '.join(_EARLIER)}); run again into a new store", source=str(self.path))

    def _open_earlier(self, fmt: str) -> None:
        """A store of an earlier format (:data:`_EARLIER`): a writer brings it to this format in one
        transaction (its chunks moved into ``chunks``, the old tables dropped: killed half-way, it
        is left as it was); a reader, which never writes, reads its chunks from a copy in memory."""
        if self.readonly:
            _chunks_of_store_3(self.db, "temp")
            return
        self.db.execute("BEGIN IMMEDIATE")
        try:
            _chunks_of_store_3(self.db, "main")
            for t in _EARLIER[fmt]:
                self.db.execute(f"DROP TABLE IF EXISTS {t}")
            self.db.execute("UPDATE meta SET value=? WHERE key='format'", (FORMAT,))
            self.db.execute("COMMIT")
        except BaseException:
            self.db.execute("ROLLBACK")
            raise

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
        return self.db.execute("SELECT 1 FROM sqlite_master WHERE type='table' AND name=? UNION ALL "
                               "SELECT 1 FROM sqlite_temp_master WHERE type='table' AND name=?", (name, name)).fetchone() is not None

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
    def add_chunk(self, experiment: str, part: str, chunk: int, *, run: dict[str, Any], seed: int, trial_offset: int,
                  missions: dict[str, Any], wall_s: float) -> None:
        """Store chunk ``chunk`` of trials of one part of an experiment, in one transaction.

        Args:
            experiment: The experiment's key.
            part: What of the experiment the trials are of (a reproduction's evaluation label, a
                comparison's ``arm/condition``, a study's cell number).
            run: What ran, as JSON (the policy, weights, conflict switch, a condition's loss and
                range, a cell's levels, ...); read back as fields of the chunk.
            seed, trial_offset: The missions' seed and first trial.
            missions: Each mission's numbers by name (``scores``, ``steps``, ``done``, ``failures``, and
                ``messages``, ``bytes`` or the engine's ``counters``), each of shape (trials, scenarios,
                ...), stored as int64 lists; read back as fields of the chunk.
            wall_s: Its wall time (s).
        """
        import numpy as np

        arrays = {k: np.asarray(v, dtype=np.int64).tolist() for k, v in missions.items()}
        trials = len(next(iter(arrays.values()))) if arrays else 0
        with self._transaction():
            self.db.execute("INSERT INTO chunks VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                            (experiment, str(part), chunk, _dumps(run), seed, trial_offset, trials, _dumps(arrays), _dumps(versions()),
                             wall_s))
            self._tick()

    def chunks(self, experiment: str, part: str | None = None, *, arrays: bool = True) -> list[dict[str, Any]]:
        """The stored chunks of ``experiment`` (of one ``part``, or all), by part and chunk: each a dict of
        ``part``, ``chunk``, ``seed``, ``trial_offset``, ``trials``, ``versions``, ``wall_s``, the fields of
        its ``run`` and, with ``arrays``, each mission's numbers (nested lists, (trials, scenarios, ...))."""
        cols = "part, chunk, run, seed, trial_offset, trials, versions, wall_s" + (", missions" if arrays else "")
        where, args = ("experiment=?", (experiment,)) if part is None else ("experiment=? AND part=?", (experiment, str(part)))
        out = []
        for row in self.db.execute(f"SELECT {cols} FROM chunks WHERE {where} ORDER BY part, chunk", args):  # noqa: S608 - fixed names
            d = {"part": row[0], "chunk": row[1], "seed": row[3], "trial_offset": row[4], "trials": row[5],
                 "versions": json.loads(row[6]), "wall_s": row[7]}
            d.update(json.loads(row[2]))
            if arrays:
                d.update(json.loads(row[8]))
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
