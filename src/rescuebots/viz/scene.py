"""What a replay shows, as plain data: the site, the bodies, and sampled frames of a trace.

Shared by the animated replays (:mod:`.replay`) and the HTML viewer (:mod:`.viewer`), so both
show the same thing.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rescuebots.engine import kernel as K
from rescuebots.engine.api import MissionResult
from rescuebots.model.scenario import Scenario

#: Colours of the robot states (search, approach, help, wait, push, failed).
STATE_COLOURS = ("#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#d62728", "#7f7f7f")
#: Events drawn as messages of their step.
MESSAGE_EVENTS = (K.EV_CALL, K.EV_BID, K.EV_CLAIM)


def sample_steps(steps: int, max_frames: int) -> np.ndarray:
    """Steps to draw: all of 0..steps when they fit, else evenly spaced ones, the last included."""
    if steps + 1 <= max_frames:
        return np.arange(steps + 1)
    return np.unique(np.round(np.linspace(0, steps, max_frames)).astype(int))


def scene(result: MissionResult, s: Scenario, max_frames: int) -> dict[str, Any]:
    """The site, bodies and sampled frames of a traced mission, as JSON-ready data."""
    tr = result.trace
    if tr is None:
        raise ValueError("the mission was run without trace=True")
    frames = sample_steps(result.steps, max_frames)
    events = tr.event_records(s)
    ev_steps = np.array([e["step"] for e in events], dtype=np.int64)
    out_frames = []
    prev = -1
    for t in frames:
        lo, hi = np.searchsorted(ev_steps, prev, side="right"), np.searchsorted(ev_steps, t, side="right")
        out_frames.append({
            "step": int(t),
            "robots": [[round(float(v[0]), 3), round(float(v[1]), 3), round(float(v[2]), 3), int(v[3]), int(v[4])] for v in tr.robots[t]],
            "parts": [[round(float(v[0]), 3), round(float(v[1]), 3), int(v[2]), round(float(v[3]), 4)] for v in tr.parts[t]],
            "dynamic": [[round(float(v[0]), 3), round(float(v[1]), 3)] for v in tr.dynamic[t]],
            "delivered": int(np.sum(tr.parts[t, :, 2] == K.DELIVERED)),
            "events": [int(i) for i in range(lo, hi)],
        })
        prev = t
    obstacles = []
    for o in s.obstacles:
        obstacles.append({"shape": "circle", "x": o.position[0], "y": o.position[1], "r": o.radius} if o.shape == "circle"
                         else {"shape": "rect", "x0": o.min[0], "y0": o.min[1], "x1": o.max[0], "y1": o.max[1]})
    return {
        "scenario": s.name, "seed": result.seed, "trial": result.trial, "conflicts": result.conflicts,
        "steps": result.steps, "score": result.score, "completed": result.completed,
        "world": [s.world.width, s.world.height], "goal": [s.goal.position[0], s.goal.position[1], s.goal.radius],
        "obstacles": obstacles, "dynamic_radius": [d.radius for d in s.dynamic_obstacles],
        "robots": [{"id": r.id, "radius": r.radius, "capacity": r.capacity, "capabilities": r.capabilities, "speed": r.speed}
                   for r in s.robots],
        "parts": [{"id": p.id, "radius": p.radius, "weight": p.weight, "effort": p.effort, "capability": p.capability} for p in s.parts],
        "states": list(K.STATE_NAMES), "state_colours": list(STATE_COLOURS), "initial_priority": s.priority,
        "events": events, "frames": out_frames,
    }
