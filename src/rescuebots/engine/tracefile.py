"""Writing a mission's trace as JSON Lines (one header, then one record per step).

Format: the first line is ``{"type": "header", ...}`` (scenario, the regime it ran in, seed, trial,
conflicts (true or false for all or none of the conflict decisions, else the list of those on),
weights, states, result); then one ``{"type": "step", "step": t, ...}`` line per step with the robots
``[x, y, heading, state, target]``, parts ``[x, y, status, priority]``, moving obstacles
``[x, y]`` and the events of that step (readable records, see
:meth:`~rescuebots.engine.api.Trace.event_records`).
"""

from __future__ import annotations

import json
from pathlib import Path

from rescuebots.engine.api import MissionResult
from rescuebots.engine.kernel import STATE_NAMES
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
                    "events": events.get(t, []),
                }
                f.write(json.dumps(rec) + "\n")

    return atomic_write(p, write, option="--trace")
