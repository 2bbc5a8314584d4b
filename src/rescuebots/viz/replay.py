"""Animated replays of a mission: GIF (Pillow) or MP4 (ffmpeg), drawn with matplotlib.

Every frame shows the world, static and moving obstacles, the goal, each part (size by weight,
colour by current priority, a cross once delivered), each robot (heading, colour by state, a line
to its target, its label), the messages of that step (calls as rings, bids and claims as ticks on
the bidder), and a header with the step, the parts delivered and the score so far.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import Any, Callable

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import patches  # noqa: E402

from rescuebots.errors import RescueError  # noqa: E402

#: Frames at most in a GIF or MP4 (long missions are sampled).
MAX_FRAMES = 240


def _background(ax: Any, sc: dict[str, Any]) -> None:
    """What every frame shares: the site's border, the goal and the static debris."""
    W, H = sc["world"]
    ax.set_xlim(0, W)
    ax.set_ylim(0, H)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.add_patch(patches.Rectangle((0, 0), W, H, fill=False, lw=1.2))
    gx, gy, gr = sc["goal"]
    ax.add_patch(patches.Circle((gx, gy), gr, color="#b8e6b8", zorder=0))
    for o in sc["obstacles"]:
        if o["shape"] == "circle":
            ax.add_patch(patches.Circle((o["x"], o["y"]), o["r"], color="#8c6d46", zorder=1))
        else:
            ax.add_patch(patches.Rectangle((o["x0"], o["y0"]), o["x1"] - o["x0"], o["y1"] - o["y0"], color="#8c6d46", zorder=1))


def _draw(ax: Any, sc: dict[str, Any], k: int) -> list[Any]:
    """Frame ``k``'s own artists over the background (returned, to be removed before the next):
    added with ``add_artist``, so the axes' limits (fixed by the background) are not recomputed."""
    from matplotlib.lines import Line2D

    fr = sc["frames"][k]
    out: list[Any] = []

    def add(a: Any) -> None:
        out.append(ax.add_artist(a))

    for (x, y), r in zip(fr["dynamic"], sc["dynamic_radius"]):
        add(patches.Circle((x, y), r, color="#555555", alpha=0.6, zorder=2))
    cmap = plt.get_cmap("viridis")
    pmax = max([p[3] for p in fr["parts"]] + [sc["initial_priority"]])
    for (x, y, status, prio), meta in zip(fr["parts"], sc["parts"]):
        size = meta["radius"] * (0.8 + 0.2 * min(meta["weight"], 8.0))
        colour = "#cccccc" if status == 2 else cmap(min(1.0, prio / (2 * pmax)) if pmax > 0 else 0.0)
        add(patches.Circle((x, y), size, color=colour, ec="k", lw=0.5, zorder=3))
        if status == 2:
            add(Line2D([x - size, x + size], [y - size, y + size], color="k", lw=0.8, zorder=4))
            add(Line2D([x - size, x + size], [y + size, y - size], color="k", lw=0.8, zorder=4))
    for (x, y, h, state, target), meta in zip(fr["robots"], sc["robots"]):
        c = sc["state_colours"][state]
        if target >= 0:
            tx, ty = fr["parts"][target][:2]
            add(Line2D([x, tx], [y, ty], color=c, lw=0.7, ls=":", zorder=4))
        L = max(1.5, 3 * meta["radius"])
        tri = np.array([[L, 0], [-0.6 * L, 0.5 * L], [-0.6 * L, -0.5 * L]])
        rot = np.array([[np.cos(h), -np.sin(h)], [np.sin(h), np.cos(h)]])
        add(patches.Polygon(tri @ rot.T + [x, y], color=c, zorder=5))
        out.append(ax.text(x + 1.2, y + 1.2, meta["id"], fontsize=5, zorder=6))
    for i in fr["events"]:
        e = sc["events"][i]
        r = next((k for k, m in enumerate(sc["robots"]) if m["id"] == e.get("robot")), None)
        if r is None:
            continue
        x, y = fr["robots"][r][:2]
        if e["event"] == "call":
            add(patches.Circle((x, y), 4.0, fill=False, ec="#d62728" if e["call"] == "aid" else "#ff7f0e", lw=1.2, ls="--", zorder=6))
        elif e["event"] in ("bid", "claim"):
            out.append(ax.text(x, y - 2.5, e["event"], fontsize=5, color="#9467bd", zorder=6))
    status = "done" if fr["delivered"] == len(sc["parts"]) else "running"
    ax.set_title(f"{sc['scenario']}  step {fr['step']}  delivered {fr['delivered']}/{len(sc['parts'])}  "
                 f"score so far {fr['step']}  ({status})", fontsize=8)
    return out


def render_frames(sc: dict[str, Any], progress: Callable[[int, int], None] | None = None, size: float = 5.0) -> list[Any]:
    """Every frame of a scene as a PIL image (RGB): the background drawn once, each frame's
    bodies, links and messages over it."""
    from PIL import Image

    fig, ax = plt.subplots(figsize=(size, size * sc["world"][1] / sc["world"][0] + 0.3), dpi=100)
    _background(ax, sc)
    images = []
    n = len(sc["frames"])
    for k in range(n):
        artists = _draw(ax, sc, k)
        fig.canvas.draw()
        images.append(Image.frombuffer("RGBA", fig.canvas.get_width_height(), fig.canvas.buffer_rgba()).convert("RGB"))
        for a in artists:
            a.remove()
        if progress is not None:
            progress(k + 1, n)
    plt.close(fig)
    return images


from rescuebots.fileio import atomic_write, signature  # noqa: E402


def write_animation(sc: dict[str, Any], out: Path, progress: Callable[[int, int], None] | None = None, fps: int = 12) -> Path:
    """Write a scene as ``.gif`` or ``.mp4`` (atomically)."""
    suffix = out.suffix.lower()
    if suffix == ".mp4" and shutil.which("ffmpeg") is None:
        raise RescueError("writing .mp4 needs ffmpeg, which is not installed (apt-get install ffmpeg); or write .gif or .html",
                          source=str(out))
    frames = render_frames(sc, progress)

    def write(tmp: Path) -> None:
        if suffix == ".gif":
            frames[0].save(tmp, save_all=True, append_images=frames[1:], duration=int(1000 / fps), loop=0, format="GIF",
                           comment=signature().encode())
        else:
            w, h = frames[0].size
            w2, h2 = w - w % 2, h - h % 2
            cmd = ["ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w2}x{h2}", "-r", str(fps),
                   "-i", "-", "-pix_fmt", "yuv420p", "-vcodec", "libx264", "-metadata", f"comment={signature()}", "-f", "mp4", str(tmp)]
            p = subprocess.Popen(cmd, stdin=subprocess.PIPE)
            assert p.stdin is not None
            for f in frames:
                p.stdin.write(f.crop((0, 0, w2, h2)).tobytes())
            p.stdin.close()
            if p.wait() != 0:
                raise OSError("ffmpeg failed to write the video")

    return atomic_write(out, write, suffix=suffix, option="--out")
