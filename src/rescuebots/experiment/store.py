"""The experiment store: one SQLite file (WAL mode) holding every optimiser run.

Tables: ``meta`` (format), ``experiments`` (settings by key), ``runs`` (one optimiser run each,
with its seed, versions, status and result), ``generations`` (best and mean score, wall time and
the optimiser's full state after each generation) and ``individuals`` (every weight set scored,
with its score and per-trial scores). A generation is written in one transaction, so a run killed
at any moment loses at most the generation in flight, and the file stays consistent.
"""

from __future__ import annotations

import csv
import json
import sqlite3
import time
from pathlib import Path
from typing import Any

from rescuebots.errors import RescueError

FORMAT = "rescuebots-store-1"
SCHEMA = """
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS experiments(key TEXT PRIMARY KEY, kind TEXT NOT NULL, settings TEXT NOT NULL, created REAL NOT NULL);
CREATE TABLE IF NOT EXISTS runs(
    id INTEGER PRIMARY KEY, experiment TEXT NOT NULL REFERENCES experiments(key), idx INTEGER NOT NULL,
    seed INTEGER NOT NULL, versions TEXT NOT NULL, status TEXT NOT NULL, started REAL NOT NULL, finished REAL,
    best_score REAL, best_weights TEXT, reason TEXT, generations INTEGER NOT NULL DEFAULT 0, UNIQUE(experiment, idx));
CREATE TABLE IF NOT EXISTS generations(
    run_id INTEGER NOT NULL REFERENCES runs(id), gen INTEGER NOT NULL, best REAL NOT NULL, mean REAL NOT NULL,
    wall_s REAL NOT NULL, state TEXT NOT NULL, bests TEXT NOT NULL, PRIMARY KEY(run_id, gen));
CREATE TABLE IF NOT EXISTS evaluations(
    experiment TEXT NOT NULL, label TEXT NOT NULL, chunk INTEGER NOT NULL, weights TEXT NOT NULL, conflicts INTEGER NOT NULL,
    seed INTEGER NOT NULL, trial_offset INTEGER NOT NULL, trials INTEGER NOT NULL, suite_scores TEXT NOT NULL,
    completed TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY(experiment, label, chunk));
CREATE TABLE IF NOT EXISTS individuals(
    run_id INTEGER NOT NULL REFERENCES runs(id), gen INTEGER NOT NULL, idx INTEGER NOT NULL, weights TEXT NOT NULL,
    score REAL NOT NULL, trial_scores TEXT NOT NULL, PRIMARY KEY(run_id, gen, idx));
"""


def versions() -> dict[str, str]:
    """Versions of what a result depends on."""
    import platform

    import numba
    import numpy

    from rescuebots import __version__

    return {"rescuebots": __version__, "numba": numba.__version__, "numpy": numpy.__version__, "python": platform.python_version()}


def _writes(method):  # noqa: ANN001, ANN201
    """Turn SQLite's failures (a full disk, a read-only file) into one-line errors naming the store."""
    import functools

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):  # noqa: ANN001, ANN002, ANN003, ANN202
        try:
            return method(self, *args, **kwargs)
        except sqlite3.Error as e:
            raise RescueError(f"cannot be written ({e}); the store keeps everything committed before", source=str(self.path)) from None

    return wrapper


class Store:
    """An experiment store file.

    Args:
        path: The SQLite file; created if missing (its folder must exist).
        create: Whether a missing file may be created.

    Raises:
        RescueError: when the file exists but is not a rescuebots store, or cannot be opened.
    """

    def __init__(self, path: str | Path, create: bool = True) -> None:
        self.path = Path(path)
        exists = self.path.exists()
        if not exists and not create:
            raise RescueError("no such store; check the path", source=str(self.path))
        if exists:
            if self.path.is_dir():
                raise RescueError("is a folder, not a store file", source=str(self.path))
            with open(self.path, "rb") as f:
                head = f.read(16)
            if head and head != b"SQLite format 3\x00":
                raise RescueError("is not a rescuebots store (not an SQLite file); give a new file name", source=str(self.path))
        elif not self.path.parent.is_dir():
            raise RescueError("its folder does not exist; create it first", source=str(self.path))
        try:
            self.db = sqlite3.connect(self.path, timeout=30, isolation_level=None)
            if exists and self.path.stat().st_size > 0:
                tables = {r[0] for r in self.db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
                if "meta" not in tables or self._meta("format") != FORMAT:
                    self.db.close()
                    raise RescueError("is an SQLite file but not a rescuebots store; give a new file name", source=str(self.path))
            self.db.execute("PRAGMA journal_mode=WAL")
            self.db.execute("PRAGMA synchronous=FULL")
            self.db.execute("PRAGMA foreign_keys=ON")
            self.db.executescript(SCHEMA)
            self.db.execute("INSERT OR IGNORE INTO meta VALUES ('format', ?)", (FORMAT,))
        except sqlite3.DatabaseError as e:
            raise RescueError(f"cannot be used as a store ({e})", source=str(self.path)) from None

    def _meta(self, key: str) -> str | None:
        row = self.db.execute("SELECT value FROM meta WHERE key=?", (key,)).fetchone()
        return row[0] if row else None

    def close(self) -> None:
        """Close the file."""
        self.db.close()

    # ---- experiments and runs -------------------------------------------------------------------
    def experiments(self, kind: str) -> dict[str, dict[str, Any]]:
        """Settings of the stored experiments of ``kind``, by key."""
        return {k: json.loads(s) for k, s in self.db.execute("SELECT key, settings FROM experiments WHERE kind=?", (kind,))}

    @_writes
    def add_experiment(self, key: str, kind: str, settings: dict[str, Any]) -> None:
        """Record an experiment's settings (once)."""
        self.db.execute("INSERT OR IGNORE INTO experiments VALUES (?, ?, ?, ?)", (key, kind, json.dumps(settings, sort_keys=True), time.time()))

    @_writes
    def run(self, experiment: str, idx: int, seed: int) -> dict[str, Any]:
        """The run ``idx`` of an experiment, created if new."""
        self.db.execute(
            "INSERT OR IGNORE INTO runs(experiment, idx, seed, versions, status, started) VALUES (?, ?, ?, ?, 'running', ?)",
            (experiment, idx, seed, json.dumps(versions()), time.time()),
        )
        return self.get_run_by(experiment, idx)

    def get_run_by(self, experiment: str, idx: int) -> dict[str, Any]:
        row = self.db.execute("SELECT id FROM runs WHERE experiment=? AND idx=?", (experiment, idx)).fetchone()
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

    def runs(self) -> list[dict[str, Any]]:
        """Every run, in order."""
        return [self.get_run(r[0]) for r in self.db.execute("SELECT id FROM runs ORDER BY id")]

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

    @_writes
    def commit_generation(self, run_id: int, gen: int, weights: Any, scores: Any, trial_scores: Any, state: dict[str, Any],
                          bests: list[float], wall_s: float) -> None:
        """Write one generation, its weight sets and the optimiser's state, atomically."""
        self.db.execute("BEGIN IMMEDIATE")
        try:
            self.db.executemany(
                "INSERT INTO individuals VALUES (?, ?, ?, ?, ?, ?)",
                [(run_id, gen, i, json.dumps([float(v) for v in w]), float(s), json.dumps([int(v) for v in ts]))
                 for i, (w, s, ts) in enumerate(zip(weights, scores, trial_scores))],
            )
            self.db.execute("INSERT INTO generations VALUES (?, ?, ?, ?, ?, ?, ?)",
                            (run_id, gen, float(min(scores)), float(sum(scores) / len(scores)), wall_s, json.dumps(state), json.dumps(bests)))
            self.db.execute("UPDATE runs SET generations=? WHERE id=?", (gen + 1, run_id))
            self.db.execute("COMMIT")
        except BaseException:
            self.db.execute("ROLLBACK")
            raise

    @_writes
    def finish_run(self, run_id: int, best_weights: list[float], best_score: float, reason: str) -> None:
        """Mark a run finished with its result."""
        self.db.execute("UPDATE runs SET status='finished', finished=?, best_score=?, best_weights=?, reason=? WHERE id=?",
                        (time.time(), best_score, json.dumps(best_weights), reason, run_id))

    @_writes
    def add_evaluation(self, experiment: str, label: str, chunk: int, weights: list[float], conflicts: bool, seed: int,
                       trial_offset: int, suite_scores: list[int], completed: list[int], wall_s: float) -> None:
        """Store one chunk of trials of a weight set (``suite_scores`` and ``completed`` per trial)."""
        self.db.execute("INSERT INTO evaluations VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                        (experiment, label, chunk, json.dumps(weights), int(conflicts), seed, trial_offset, len(suite_scores),
                         json.dumps([int(v) for v in suite_scores]), json.dumps([int(v) for v in completed]), wall_s))

    def evaluation_chunks(self, experiment: str, label: str) -> list[dict[str, Any]]:
        """The stored chunks of one evaluation, in order."""
        cur = self.db.execute("SELECT chunk, weights, conflicts, seed, trial_offset, trials, suite_scores, completed, wall_s "
                              "FROM evaluations WHERE experiment=? AND label=? ORDER BY chunk", (experiment, label))
        return [{"chunk": c, "weights": json.loads(w), "conflicts": bool(cf), "seed": sd, "trial_offset": to, "trials": n,
                 "suite_scores": json.loads(ss), "completed": json.loads(cp), "wall_s": ws} for c, w, cf, sd, to, n, ss, cp, ws in cur]

    @_writes
    def add_wall_time(self, key: str, seconds: float) -> float:
        """Add ``seconds`` to the wall time recorded for experiment ``key``; returns the total."""
        row = self.db.execute("SELECT value FROM meta WHERE key=?", (f"wall:{key}",)).fetchone()
        total = (float(row[0]) if row else 0.0) + seconds
        self.db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)", (f"wall:{key}", str(total)))
        return total

    def wall_time(self, key: str) -> float:
        """The wall time recorded for experiment ``key`` (0 if none)."""
        row = self.db.execute("SELECT value FROM meta WHERE key=?", (f"wall:{key}",)).fetchone()
        return float(row[0]) if row else 0.0

    def integrity(self) -> str:
        """``PRAGMA integrity_check``'s answer (``ok`` when sound)."""
        return self.db.execute("PRAGMA integrity_check").fetchone()[0]

    def export_csv(self, out: Path) -> list[Path]:
        """Write every table as CSV into ``out``; returns the files."""
        out.mkdir(parents=True, exist_ok=True)
        files = []
        for table in ("experiments", "runs", "generations", "individuals", "evaluations"):
            cur = self.db.execute(f"SELECT * FROM {table}")  # noqa: S608 - fixed names
            p = out / f"{table}.csv"
            with open(p, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow([d[0] for d in cur.description])
                w.writerows(cur)
            files.append(p)
        return files
