"""Checks shared by the tests: the model's invariants on a traced mission, vectorised."""

from __future__ import annotations

import math

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.model.geometry import pack_obstacles
from rescuebots.model.taskgraph import TaskGraph


def obstacle_distance(x: np.ndarray, y: np.ndarray, ob: np.ndarray) -> np.ndarray:
    """point_obstacle_distance for arrays of points (same rule as the engine's)."""
    if ob[0] == 0:
        return np.sqrt((x - ob[1]) ** 2 + (y - ob[2]) ** 2) - ob[3]
    dx = np.maximum(np.maximum(ob[1] - x, 0.0), x - ob[3])
    dy = np.maximum(np.maximum(ob[2] - y, 0.0), y - ob[4])
    outside = np.sqrt(dx * dx + dy * dy)
    inside = -np.minimum(np.minimum(x - ob[1], ob[3] - x), np.minimum(y - ob[2], ob[4] - y))
    return np.where((dx > 0) | (dy > 0), outside, inside)


def check_invariants(s, res) -> None:
    """Assert the model's invariants on a traced mission (MODEL.md sections 2 to 5 and 10)."""
    tr = res.trace
    W, H = s.world.width, s.world.height
    obs = pack_obstacles(s)
    rad = np.array([r.radius for r in s.robots])
    prad = np.array([p.radius for p in s.parts])
    X, Y = tr.robots[:, :, 0], tr.robots[:, :, 1]
    assert np.all(X >= rad - 1e-9) and np.all(X <= W - rad + 1e-9)
    assert np.all(Y >= rad - 1e-9) and np.all(Y <= H - rad + 1e-9)
    PX, PY = tr.parts[:, :, 0], tr.parts[:, :, 1]
    assert np.all(PX >= prad - 1e-9) and np.all(PX <= W - prad + 1e-9) and np.all(PY >= prad - 1e-9) and np.all(PY <= H - prad + 1e-9)
    for k in range(obs.shape[0]):
        assert np.all(obstacle_distance(X, Y, obs[k]) >= rad - 1e-9), ("robot in debris", s.obstacles[k].id)
        assert np.all(obstacle_distance(PX, PY, obs[k]) >= prad - 1e-9), ("part in debris", s.obstacles[k].id)
    deliveries = [int(e[3]) for e in tr.events if int(e[1]) == K.EV_DELIVER]
    assert len(deliveries) == len(set(deliveries)), "a part delivered twice"
    caps = np.array([r.capacity for r in s.robots])
    gx, gy = s.goal.position
    for j, p in enumerate(s.parts):
        st = tr.parts[:, j, 2]
        d = res.delivered[p.id]
        if d is None:
            assert not np.any(st == K.DELIVERED)
        else:
            assert np.all(st[d:] == K.DELIVERED) and not np.any(st[:d] == K.DELIVERED)
            assert np.all(tr.parts[d:, j, :2] == tr.parts[d, j, :2]), "a delivered part moved"
            assert math.hypot(tr.parts[d, j, 0] - gx, tr.parts[d, j, 1] - gy) < s.goal.radius
        moved = np.where(np.any(np.abs(np.diff(tr.parts[:, j, :2], axis=0)) > 0, axis=1))[0] + 1
        for t in moved:
            if t == d:  # the pushers are released at the end of the delivery step
                cap = [e[4] for e in tr.events if int(e[1]) == K.EV_DELIVER and int(e[3]) == j][0]
                assert cap >= p.weight - 1e-9
                continue
            pushers = (tr.robots[t, :, 3] == K.PUSH) & (tr.robots[t, :, 4] == j)
            assert caps[pushers].sum() >= p.weight - 1e-9, ("moved without enough capacity", p.id, t)
            assert all(p.capability in s.robots[r].capabilities for r in np.where(pushers)[0])
    g = TaskGraph.from_scenario(s)
    order = sorted((d, j) for j, d in enumerate(res.delivered.values()) if d is not None)
    for i, (d, j) in enumerate(order):
        g.deliver(j)  # parts delivered in one step are taken in index order, as the engine does
        if i + 1 < len(order) and order[i + 1][0] == d:
            continue
        alive = g.remaining
        assert np.allclose(tr.parts[d, alive, 3], g.priority[alive], rtol=1e-12, atol=1e-12)
        assert math.isclose(g.total, len(s.parts) * s.priority, rel_tol=1e-9)
    assert res.score == (res.steps if res.completed else s.limits.penalty)
    assert res.steps <= s.limits.step_limit and res.steps <= res.score <= max(res.steps, s.limits.penalty)
    assert sum(sum(v.values()) for v in res.state_steps.values()) == res.steps * len(s.robots)


def kill_after_generations(proc, db, n: int, timeout: float = 120.0, table: str = "generations", sig: int | None = None) -> None:
    """SIGKILL ``proc`` (or send it ``sig``, and wait for it to end) once the store ``db`` holds
    ``n`` committed rows of ``table`` (generations, or a comparison's chunks), or fail."""
    import os
    import signal
    import sqlite3
    import time

    deadline = time.time() + timeout
    while time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
        try:
            con = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=1)  # never creates the file
            have = con.execute(f"SELECT COUNT(*) FROM {table}").fetchone()[0]  # noqa: S608 - a fixed name
            con.close()
        except sqlite3.Error:
            continue
        if have >= n:
            break
    assert proc.poll() is None, "the run ended before it could be killed"
    os.kill(proc.pid, signal.SIGKILL if sig is None else sig)
    proc.wait(timeout=timeout)


def read_csv(path) -> list[list[str]]:  # noqa: ANN001
    """The rows of a CSV table a report wrote, header first."""
    import csv

    with open(path) as f:
        return list(csv.reader(f))


def check_killed_run_resumes(cmd: list[str], tmp_path, table: str, after: int, total: int, files: list[str]) -> None:  # noqa: ANN001
    """Run the command ``cmd`` (without ``--out`` and ``--store``) whole; run it again, SIGKILL it
    once its store holds ``after`` rows of ``table``, and check that the store is sound, kept
    between ``after`` and ``total`` rows, and that the run resumed with ``--resume`` writes the
    report ``files`` (paths inside the report folder) byte for byte as the whole run did."""
    import sqlite3
    import subprocess

    whole = subprocess.run([*cmd, "--out", str(tmp_path / "whole"), "--store", str(tmp_path / "whole.db")], capture_output=True, text=True)
    assert whole.returncode == 0, whole.stderr
    db = tmp_path / "killed.db"
    proc = subprocess.Popen([*cmd, "--out", str(tmp_path / "killed"), "--store", str(db)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kill_after_generations(proc, db, after, timeout=300.0, table=table)
    assert not (tmp_path / "killed" / "report.md").exists()
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    kept = con.execute(f"SELECT COUNT(*) FROM {table}").fetchone()[0]  # noqa: S608 - a fixed name
    con.close()
    assert after <= kept < total
    again = subprocess.run([*cmd, "--out", str(tmp_path / "killed"), "--store", str(db), "--resume"], capture_output=True, text=True)
    assert again.returncode == 0, again.stderr
    for f in files:
        assert (tmp_path / "killed" / f).read_text() == (tmp_path / "whole" / f).read_text(), f
