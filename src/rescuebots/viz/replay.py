"""Animated replays of a mission: GIF (Pillow) or MP4 (ffmpeg), drawn with matplotlib.

Every frame shows the world, static and moving obstacles, the goal, the task graph's edges between
the parts still to deliver, each part (size by weight, colour by its priority on one scale for the
whole mission, a cross once delivered, its name beside it), each robot (heading, colour by state, a
line to its target, its label), the messages of that step (calls as rings, bids and claims as words
by the bidder), and a header with the step, the parts delivered and the score so far; beside the
site, a key to every colour and mark, the priority scale among them. Labels never overlap: each
takes the first free place around its part or robot, and one with no free place is left out of
that frame (the parts' names are placed first, then the robots', then the messages' words).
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
    ax.add_patch(patches.Circle((gx, gy), gr, color=GOAL, zorder=0))
    for o in sc["obstacles"]:
        if o["shape"] == "circle":
            ax.add_patch(patches.Circle((o["x"], o["y"]), o["r"], color=DEBRIS, zorder=1))
        else:
            ax.add_patch(patches.Rectangle((o["x0"], o["y0"]), o["x1"] - o["x0"], o["y1"] - o["y0"], color=DEBRIS, zorder=1))
    _key(ax, sc)


#: Colours of the site and the messages (the robots' come with the scene: ``state_colours``).
GOAL, DEBRIS, MOVING, CALL, AID, WORDS = "#b8e6b8", "#8c6d46", "#555555", "#ff7f0e", "#d62728", "#9467bd"
#: Size of the robots' labels and of the messages' words (points).
LABEL_SIZE = 6.0
#: Colour of the task graph's edges.
EDGE = "#9a9a9a"


def priority_colour(priority: float, top: float) -> Any:
    """A part's colour: viridis at ``priority / top`` (``top``: the scene's ``priority_max``), as the viewer draws it."""
    return plt.get_cmap("viridis")(min(1.0, max(0.0, priority / top)) if top > 0 else 0.0)


def _key(ax: Any, sc: dict[str, Any]) -> None:
    """The key beside the site: the robots' states by colour, then what every other mark is."""
    from matplotlib.lines import Line2D

    cmap = plt.get_cmap("viridis")

    def mark(label: str, **kw: Any) -> Any:
        return Line2D([], [], ls=kw.pop("ls", "none"), label=label, **kw)

    states = [mark(name, marker=">", ms=7, color=colour) for name, colour in zip(sc["states"], sc["state_colours"])]
    first = ax.legend(handles=states, title="robot states", loc="upper left", bbox_to_anchor=(1.03, 1.0), fontsize=7,
                      title_fontsize=7, frameon=False, alignment="left", handletextpad=0.4, borderaxespad=0.0)
    ax.add_artist(first)
    site = [
        mark("part (colour: priority)", marker="o", ms=7, mfc=cmap(0.5), mec="k", mew=0.5),
        mark("part delivered (crossed)", marker="o", ms=7, mfc="#cccccc", mec="k", mew=0.5),
        mark("task graph edge", color=EDGE, lw=1.0, ls="-"),
        mark("goal", marker="o", ms=9, color=GOAL),
        mark("debris", marker="s", ms=7, color=DEBRIS),
        mark("moving obstacle", marker="o", ms=7, color=MOVING, alpha=0.6),
        mark("line to a robot's target", color="k", lw=0.8, ls=":"),
        mark("call for help", marker="o", ms=9, mfc="none", mec=CALL, mew=1.2),
        mark("call for aid", marker="o", ms=9, mfc="none", mec=AID, mew=1.2),
        mark("bid or claim", marker="$b$", ms=6, color=WORDS),
    ]
    renderer = ax.figure.canvas.get_renderer()
    below = ax.transAxes.inverted().transform(first.get_window_extent(renderer).p0)[1]
    second = ax.legend(handles=site, title="parts, site, messages", loc="upper left", bbox_to_anchor=(1.03, below - 0.05), fontsize=7,
                       title_fontsize=7, frameon=False, alignment="left", handletextpad=0.4, borderaxespad=0.0)
    _priority_scale(ax, second.get_window_extent(renderer), sc["priority_max"])


def _priority_scale(ax: Any, above: Any, top: float) -> None:
    """The priority scale under the key (``above``: the key's box, in pixels): viridis from 0 to
    ``top``, the highest priority a part reaches in the mission."""
    fig = ax.figure
    to_fig = fig.transFigure.inverted()
    x0, y_top = to_fig.transform((above.x0, above.y0))
    left = x0 + 0.006
    width = min(0.2, 0.98 - left)
    height = 0.022
    bottom = max(0.03, y_top - 0.075)
    cax = fig.add_axes((left, bottom, width, height))
    cax.imshow(np.linspace(0.0, 1.0, 256)[None, :], aspect="auto", cmap="viridis", extent=(0.0, top, 0.0, 1.0))
    cax.set_yticks([])
    cax.set_xticks([0.0, top])
    cax.set_xticklabels(["0", f"{top:g}"], fontsize=6)
    cax.tick_params(length=2, pad=1)
    cax.set_title("part priority", fontsize=7, loc="left", pad=2)


#: Where a label may go around its point, in the order tried: (horizontal and vertical alignment,
#: offset in points): above right, above left, below right, below left, above, below, right, left.
_PLACES = (("left", "bottom", 3, 3), ("right", "bottom", -3, 3), ("left", "top", 3, -3), ("right", "top", -3, -3),
           ("center", "bottom", 0, 6), ("center", "top", 0, -6), ("left", "center", 7, 0), ("right", "center", -7, 0))


class Labels:
    """Places the labels of one frame so that none overlaps another (nor the marks given to avoid)."""

    def __init__(self, ax: Any) -> None:
        self.ax = ax
        self.renderer = ax.figure.canvas.get_renderer()
        self.taken: list[tuple[float, float, float, float]] = []  # labels' boxes in pixels: x0, y0, x1, y1
        self.marks: list[tuple[float, float, float, float]] = []  # the boxes of marks better left uncovered
        self._sizes: dict[tuple[str, float], tuple[float, float]] = {}

    def avoid(self, x: float, y: float, radius_px: float) -> None:
        """Keep labels off a mark of ``radius_px`` pixels at the data point (x, y), where there is room."""
        px, py = self.ax.transData.transform((x, y))
        self.marks.append((px - radius_px, py - radius_px, px + radius_px, py + radius_px))

    def _size(self, text: str, size: float) -> tuple[float, float]:
        """Width and height in pixels of the label as matplotlib lays it out (its line's full height)."""
        from matplotlib.text import Text

        if (text, size) not in self._sizes:
            t = Text(0, 0, text, fontsize=size)
            t.set_figure(self.ax.figure)
            bb = t.get_window_extent(self.renderer)
            self._sizes[text, size] = (bb.width, bb.height)
        return self._sizes[text, size]

    def place(self, x: float, y: float, text: str, size: float = LABEL_SIZE, places: tuple = _PLACES, cover: bool = True,
              **kw: Any) -> Any:
        """The label ``text`` at the first place around the data point (x, y) that is free of labels
        and marks, else (with ``cover``) of labels; None (left out) when there is no such place."""
        w, h = self._size(text, size)
        px, py = self.ax.transData.transform((x, y))
        scale = self.ax.figure.dpi / 72.0
        x0_ax, y0_ax, x1_ax, y1_ax = self.ax.bbox.extents
        boxes = []
        for ha, va, dx, dy in places:
            left = px + dx * scale - {"left": 0.0, "center": w / 2, "right": w}[ha]
            bottom = py + dy * scale - {"bottom": 0.0, "center": h / 2, "top": h}[va]
            box = (left - 1, bottom - 1, left + w + 1, bottom + h + 1)
            if x0_ax <= box[0] and box[2] <= x1_ax and y0_ax <= box[1] and box[3] <= y1_ax:  # inside the site
                boxes.append((box, ha, va, dx, dy))
        for avoid in (self.taken + self.marks, self.taken) if cover else (self.taken + self.marks,):
            for box, ha, va, dx, dy in boxes:
                if not any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3] for b in avoid):
                    self.taken.append(box)
                    over = {} if avoid is not self.taken else {"bbox": {"boxstyle": "square,pad=0.05", "fc": "white", "ec": "none",
                                                                        "alpha": 0.75}}  # over a mark: on white, to be read
                    return self.ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", ha=ha, va=va, fontsize=size,
                                            annotation_clip=False, **over, **kw)
        return None


def _draw(ax: Any, sc: dict[str, Any], k: int) -> list[Any]:
    """Frame ``k``'s own artists over the background (returned, to be removed before the next):
    added with ``add_artist``, so the axes' limits (fixed by the background) are not recomputed."""
    from matplotlib.lines import Line2D

    fr = sc["frames"][k]
    out: list[Any] = []

    def add(a: Any) -> None:
        out.append(ax.add_artist(a))

    for (x, y), r in zip(fr["dynamic"], sc["dynamic_radius"]):
        add(patches.Circle((x, y), r, color=MOVING, alpha=0.6, zorder=2))
    labels = Labels(ax)
    px_per_unit = ax.transData.transform((1.0, 0.0))[0] - ax.transData.transform((0.0, 0.0))[0]
    pmax = sc.get("priority_max", max([p[3] for p in fr["parts"]] + [sc["initial_priority"]]))
    for a, b in sc.get("edges", []):
        pa, pb = fr["parts"][a], fr["parts"][b]
        if pa[2] != 2 and pb[2] != 2:
            add(Line2D([pa[0], pb[0]], [pa[1], pb[1]], color=EDGE, lw=0.8, zorder=2.5))
    for (x, y, status, prio), meta in zip(fr["parts"], sc["parts"]):
        size = meta["radius"] * (0.8 + 0.2 * min(meta["weight"], 8.0))
        colour = "#cccccc" if status == 2 else priority_colour(prio, pmax)
        add(patches.Circle((x, y), size, color=colour, ec="k", lw=0.5, zorder=3))
        labels.avoid(x, y, size * px_per_unit)
        if status == 2:
            c = 0.7 * size  # the cross inside the disc
            add(Line2D([x - c, x + c], [y - c, y + c], color="k", lw=0.8, zorder=4))
            add(Line2D([x - c, x + c], [y + c, y - c], color="k", lw=0.8, zorder=4))
    for (x, y, h, state, target), meta in zip(fr["robots"], sc["robots"]):
        c = sc["state_colours"][state]
        if target >= 0:
            tx, ty = fr["parts"][target][:2]
            add(Line2D([x, tx], [y, ty], color=c, lw=0.7, ls=":", zorder=4))
        L = max(1.5, 3 * meta["radius"])
        tri = np.array([[L, 0], [-0.6 * L, 0.5 * L], [-0.6 * L, -0.5 * L]])
        rot = np.array([[np.cos(h), -np.sin(h)], [np.sin(h), np.cos(h)]])
        add(patches.Polygon(tri @ rot.T + [x, y], color=c, zorder=5))
        labels.avoid(x, y, 0.6 * L * px_per_unit)  # no label over a robot
    for (x, y, *_), meta in zip(fr["parts"], sc["parts"]):  # the parts' names first: they matter most
        t = labels.place(x, y, meta["id"], size=LABEL_SIZE - 0.5, color="#333333", zorder=6)
        if t is not None:
            out.append(t)
    for (x, y, *_), meta in zip(fr["robots"], sc["robots"]):
        t = labels.place(x, y, meta["id"], zorder=6)
        if t is not None:
            out.append(t)
    words: dict[int, list[str]] = {}  # by robot: its bids and claims of the step
    for i in fr["events"]:
        e = sc["events"][i]
        r = next((k for k, m in enumerate(sc["robots"]) if m["id"] == e.get("robot")), None)
        if r is None:
            continue
        x, y = fr["robots"][r][:2]
        if e["event"] == "call":
            add(patches.Circle((x, y), 4.0, fill=False, ec=AID if e["call"] == "aid" else CALL, lw=1.2, ls="--", zorder=6))
        elif e["event"] in ("bid", "claim") and e["event"] not in words.setdefault(r, []):
            words[r].append(e["event"])
    for r, said in words.items():  # after the names, and only where they cover nothing: left out first
        x, y = fr["robots"][r][:2]
        t = labels.place(x, y, "/".join(said), size=LABEL_SIZE - 0.5, cover=False, color=WORDS, zorder=6)
        if t is not None:
            out.append(t)
    status = "done" if fr["delivered"] == len(sc["parts"]) else "running"
    ax.set_title(f"{sc['scenario']}  step {fr['step']}  delivered {fr['delivered']}/{len(sc['parts'])}  "
                 f"score so far {fr['step']}  ({status})", fontsize=8)
    return out


def render_frames(sc: dict[str, Any], progress: Callable[[int, int], None] | None = None, size: float = 5.0) -> list[Any]:
    """Every frame of a scene as a PIL image (RGB): the background (the site and the key) drawn
    once, and each frame's bodies, links, labels, messages and header drawn over a copy of it."""
    from PIL import Image

    key = 1.9  # inches beside the site for the key
    height = size * sc["world"][1] / sc["world"][0]
    fig = plt.figure(figsize=(size + key, height + 0.35), dpi=100)
    ax = fig.add_axes((0.01 * size / (size + key), 0.01, 0.98 * size / (size + key), height / (height + 0.35) - 0.02))
    _background(ax, sc)
    ax.set_title(" ", fontsize=8)  # the header is drawn with each frame
    fig.canvas.draw()
    base = fig.canvas.copy_from_bbox(fig.bbox)
    images = []
    n = len(sc["frames"])
    for k in range(n):
        fig.canvas.restore_region(base)
        artists = _draw(ax, sc, k)
        for a in sorted([*artists, ax.title], key=lambda a: a.get_zorder()):  # every one lies above the background
            ax.draw_artist(a)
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
