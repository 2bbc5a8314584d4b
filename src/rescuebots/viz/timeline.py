"""One figure of a mission over time: a row per robot coloured by state, deliveries and decision
conflicts marked, and the priorities of the remaining parts below."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from rescuebots.engine import kernel as K  # noqa: E402
from rescuebots.engine.api import MissionResult  # noqa: E402
from rescuebots.model.scenario import Scenario  # noqa: E402
from rescuebots.viz.scene import STATE_COLOURS  # noqa: E402


def _switch(conflicts: bool | list[str]) -> str:
    """A result's conflict switch in words: on, off, or the decisions on."""
    return "on" if conflicts is True else "off" if conflicts is False else ", ".join(conflicts) + " only"


def draw_timeline(result: MissionResult, s: Scenario, out: Path) -> Path:
    """Draw the timeline of a traced mission to ``out`` (PNG)."""
    tr = result.trace
    if tr is None:
        raise ValueError("the mission was run without trace=True")
    R = len(s.robots)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(10, 2.2 + 0.35 * R + 2.5), sharex=True,
                                 gridspec_kw={"height_ratios": [max(1.5, 0.35 * R), 2.5]})
    states = tr.robots[:, :, 3].T.astype(int)
    a1.imshow(states, aspect="auto", interpolation="nearest", cmap=ListedColormap(STATE_COLOURS), vmin=0, vmax=len(STATE_COLOURS) - 1,
              extent=(-0.5, result.steps + 0.5, R - 0.5, -0.5))
    a1.set_yticks(range(R))
    a1.set_yticklabels([r.id for r in s.robots], fontsize=7)
    for e in tr.events:
        step, kind, r, j = int(e[0]), int(e[1]), int(e[2]), int(e[3])
        if kind == K.EV_DELIVER:
            a1.axvline(step, color="k", lw=0.6, alpha=0.5)
            a1.text(step, -0.6, s.parts[j].id, fontsize=6, rotation=60, ha="left", va="bottom")
        elif kind == K.EV_CONFLICT:
            a1.plot(step, r, marker="*", color="gold", mec="k", mew=0.4, ms=9)
    a1.legend(handles=[Patch(color=c, label=n) for c, n in zip(STATE_COLOURS, K.STATE_NAMES)] +
              [plt.Line2D([], [], marker="*", color="gold", mec="k", ls="", label="conflict decision")],
              fontsize=6, ncol=7, loc="upper center", bbox_to_anchor=(0.5, -0.02), frameon=False)
    a1.set_title(f"{s.name}: {'completed' if result.completed else 'not completed'} in {result.steps} steps "
                 f"(seed {result.seed}, conflicts {_switch(result.conflicts)})", fontsize=9, pad=28)
    t = np.arange(result.steps + 1)
    for j, p in enumerate(s.parts):
        pr = tr.parts[:, j, 3].copy()
        pr[tr.parts[:, j, 2] == K.DELIVERED] = np.nan
        a2.plot(t, pr, lw=1, label=p.id)
    a2.set_ylabel("priority")
    a2.set_xlabel("step")
    a2.legend(fontsize=6, ncol=6)
    a2.grid(alpha=0.3)
    fig.tight_layout()
    from rescuebots.fileio import atomic_write, signature

    try:
        atomic_write(out, lambda tmp: fig.savefig(tmp, dpi=110, format="png", metadata={"Software": signature()}), option="--timeline")
    finally:
        plt.close(fig)
    return out
