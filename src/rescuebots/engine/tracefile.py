"""Writing a mission's trace as JSON Lines (one header, then one record per step).

Format: the first line is ``{"type": "header", ...}`` (scenario, the regime it ran in, seed, trial,
conflicts (true or false for all or none of the conflict decisions, else the list of those on),
weights, states, result); then one ``{"type": "step", "step": t, ...}`` line per step with the robots
``[x, y, heading, state, target]``, parts ``[x, y, status, priority]``, moving obstacles
``[x, y]``, the events of that step (readable records, see
:meth:`~rescuebots.engine.api.Trace.event_records`), what the debris maps learnt that step
(``learnt``: ``{"map", "obstacle"}``, the map a robot's id with ``knowledge: own``, else ``team``)
and what robots came to believe of parts (``beliefs``: ``{"robot", "part", "belief", "at",
"priority"}``; ``at`` the place the robot has in mind, or null; ``priority`` null for the team's;
see :class:`~rescuebots.engine.api.Trace`).
"""

from __future__ import annotations

import json
from pathlib import Path

from rescuebots.engine.api import MissionResult
from rescuebots.engine.kernel import KNOW_NAMES, STATE_NAMES
from rescuebots.fileio import atomic_write, signature
from rescuebots.model.scenario import Scenario


def write_trace(result: MissionResult, scenario: Scenario, path: str | Path, regime: str = "extended") -> Path:
    """Write ``result.trace`` to ``path`` (atomically: a partial file is never left behind).

    Args:
        result: A mission run with ``trace=True``.
        scenario: Its scenario, as it ran (under its regime).
        path: The file to write.
        regime: The name of the regime the scenario ran in (MODEL.md 17), recorded in the header.
    """
    if result.trace is None:
        raise ValueError("the mission was run without trace=True")
    p = Path(path)
    tr = result.trace
    events: dict[int, list[dict[str, object]]] = {}
    for rec in tr.event_records(scenario):
        events.setdefault(int(rec["step"]), []).append(rec)  # type: ignore[arg-type]
    learnt: dict[int, list[dict[str, object]]] = {}
    own = tr.map_known.shape[0] > 1
    for m, row in enumerate(tr.map_known):
        for o, at in enumerate(row):
            if at >= 0:
                learnt.setdefault(int(at), []).append({"map": scenario.robots[m].id if own else "team", "obstacle": scenario.obstacles[o].id})
    beliefs: dict[int, list[dict[str, object]]] = {}
    for step, r, j, code, x, y, pr in tr.beliefs:
        beliefs.setdefault(int(step), []).append({
            "robot": scenario.robots[int(r)].id, "part": scenario.parts[int(j)].id, "belief": KNOW_NAMES[int(code)],
            "at": [round(float(x), 4), round(float(y), 4)] if int(code) in (1, 2) else None,
            "priority": round(float(pr), 6) if pr >= 0 else None})

    def write(tmp: Path) -> None:
        with open(tmp, "w", encoding="utf-8") as f:
            header = {
                "type": "header", "written_by": signature(), "states": list(STATE_NAMES), "robots": [r.id for r in scenario.robots],
                "parts": [q.id for q in scenario.parts], "regime": regime, **result.to_dict(),
            }
            f.write(json.dumps(header) + "\n")
            for t in range(tr.robots.shape[0]):
                rec = {
                    "type": "step", "step": t,
                    "robots": [[round(float(v[0]), 4), round(float(v[1]), 4), round(float(v[2]), 4), int(v[3]), int(v[4])] for v in tr.robots[t]],
                    "parts": [[round(float(v[0]), 4), round(float(v[1]), 4), int(v[2]), round(float(v[3]), 6)] for v in tr.parts[t]],
                    "dynamic": [[round(float(v[0]), 4), round(float(v[1]), 4)] for v in tr.dynamic[t]],
                    "events": events.get(t, []), "learnt": learnt.get(t, []), "beliefs": beliefs.get(t, []),
                }
                f.write(json.dumps(rec) + "\n")

    return atomic_write(p, write, option="--trace")
