"""What the tests share: the model's invariants on a traced mission (vectorised), the small scenarios
built for one behaviour each that several modules use, and the checks of killed and resumed runs."""

from __future__ import annotations

import copy
import math
from typing import Any

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.cli.main import main
from rescuebots.model.geometry import pack_obstacles
from rescuebots.model.io import scenario_from_data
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


# Scenarios and checks shared by several test modules (one home for each).


def base_data(**over: Any) -> dict[str, Any]:
    """A minimal valid scenario as plain data: one pusher, one part, goal at the right."""
    d: dict[str, Any] = {
        "name": "t",
        "goal": {"position": [80.0, 50.0], "radius": 5.0},
        "robots": [{"id": "a", "position": [20.0, 50.0], "heading": 0.0, "speed": 1.0, "capabilities": ["push"], "capacity": 2.0}],
        "parts": [{"id": "p", "position": [30.0, 50.0], "radius": 1.0, "weight": 1.0, "effort": 1.0, "capability": "push"}],
        "communication": {"loss": 0.0},
    }
    d.update(copy.deepcopy(over))
    return d


def events(res, kind):
    return [e for e in res.trace.events if int(e[1]) == kind]


def heavy_scenario(loss: float, step_limit: int = 800):
    d = base_data()
    d["parts"][0]["weight"] = 5.0
    d["robots"][0]["capacity"] = 3.0
    d["robots"].append({"id": "b", "position": [10.0, 90.0], "capabilities": ["push"], "capacity": 3.0, "detection_range": 0.0})
    d["communication"] = {"loss": loss}
    d["limits"] = {"step_limit": step_limit}
    return scenario_from_data(d, "heavy")


def incapable_finder(weights_far_wins: bool, loss: float = 0.0, step_limit: int = 5000):
    d = base_data()
    d["parts"][0]["capability"] = "grip"
    d["robots"] += [
        {"id": "far", "position": [10.0, 90.0], "capabilities": ["grip"], "capacity": 2.0, "detection_range": 0.0},
        {"id": "near", "position": [45.0, 60.0], "capabilities": ["grip"], "capacity": 2.0, "detection_range": 0.0},
    ]
    d["communication"] = {"loss": loss}
    d["limits"] = {"step_limit": step_limit}
    return scenario_from_data(d, "incapable")


def two_heavy_parts(patience, *, step_limit: int = 5000, mirrored: bool = True):
    """Two robots of capacity 1, each beside a part of weight 2 it finds at once, far from the
    other: each waits at its part for a helper who is waiting too (the paper's protocol deadlocks).
    Mirrored about x = 50, so that the two robots would also leave their parts in step."""
    d = base_data()
    d["world"] = {"width": 100.0, "height": 100.0}
    d["goal"] = {"position": [50.0, 90.0], "radius": 5.0}
    d["robots"] = [
        {"id": "a", "position": [10.0, 20.0], "heading": 0.0, "capabilities": ["push"], "capacity": 1.0, "detection_range": 6.0},
        {"id": "b", "position": [90.0, 20.0], "heading": np.pi, "capabilities": ["push"], "capacity": 1.0, "detection_range": 6.0},
    ]
    d["parts"] = [
        {"id": "p", "position": [14.0, 20.0], "radius": 1.0, "weight": 2.0, "capability": "push"},
        {"id": "q", "position": [86.0 if mirrored else 80.0, 20.0], "radius": 1.0, "weight": 2.0, "capability": "push"},
    ]
    d["protocol"] = {"wait_patience": patience}
    d["limits"] = {"step_limit": step_limit}
    return scenario_from_data(d, "deadlock")


def refused(capsys, argv, *needles):
    assert main(argv) == 2, argv
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    for n in needles:
        assert n in err, (n, err)
    return err


TINY_PRESET = ("base: quick\nregime: extended\ntest_suites: []\ndecisions: 0\nga_runs: 1\npopulation: 4\nmax_generations: 2\n"
               "final_trials: 4\nchunk_trials: 4\n")
