"""The GIF replay's frames: a key to every colour beside the site (the robots' states and the parts'
priority scale), and labels (the parts' names and the robots') that never overlap."""

from __future__ import annotations

import itertools

import numpy as np
import pytest


@pytest.fixture(scope="module")
def cart_scene():
    from rescuebots.engine.api import run_mission
    from rescuebots.model.weights import load_weights
    from rescuebots.scenarios.library import load_named_scenario
    from rescuebots.viz.scene import scene

    sc = load_named_scenario("cart")
    return scene(run_mission(sc, load_weights("intuitive"), seed=1, trace=True), sc, 240)


def _hex(c: str) -> np.ndarray:
    return np.array([int(c[i:i + 2], 16) for i in (1, 3, 5)], dtype=np.int16)


def test_the_key_beside_the_site_shows_every_robot_state_colour(cart_scene):
    from rescuebots.viz.replay import render_frames

    first = dict(cart_scene, frames=cart_scene["frames"][:1])  # at step 0 every robot searches
    img = np.asarray(render_frames(first)[0], dtype=np.int16)
    h, w, _ = img.shape
    site_right = int(w * 5.0 / 6.9)  # the site takes 5 of the figure's 6.9 inches
    key, site = img[:, site_right + 5:], img[:, :site_right]

    def pixels(part: np.ndarray, colour: str) -> int:
        return int((np.abs(part - _hex(colour)).sum(axis=2) <= 12).sum())

    for colour in cart_scene["state_colours"]:
        assert pixels(key, colour) >= 10, f"no {colour} in the key"
    search, approach = cart_scene["state_colours"][:2]
    assert pixels(site, search) >= 10  # the robots themselves
    assert pixels(site, approach) == 0  # no robot approaches a part yet: its green is in the key alone


def _texts(ax, artists):
    from matplotlib.text import Text

    r = ax.figure.canvas.get_renderer()
    return [(a.get_text(), a.get_window_extent(r)) for a in artists if isinstance(a, Text)]


def _overlaps(boxes) -> list:
    return [(a, b) for (a, ba), (b, bb) in itertools.combinations(boxes, 2)
            if ba.x0 < bb.x1 and bb.x0 < ba.x1 and ba.y0 < bb.y1 and bb.y0 < ba.y1]


def test_labels_never_overlap_and_those_without_room_are_left_out(cart_scene):
    import matplotlib.pyplot as plt

    from rescuebots.viz.replay import _background, _draw

    frames = cart_scene["frames"]
    stacked = dict(frames[0], robots=[[50.0, 50.0, 0.0, 0, -1] for _ in frames[0]["robots"]])  # every robot on one spot
    in_a_row = dict(frames[0], robots=[[40.0 + 2.0 * i, 20.0, 0.0, 0, -1] for i in range(len(frames[0]["robots"]))])
    scene = dict(cart_scene, frames=[*frames[::4], in_a_row, stacked])
    fig = plt.figure(figsize=(6.9, 5.35), dpi=100)
    ax = fig.add_axes((0.01, 0.01, 0.71, 0.91))
    _background(ax, scene)
    fig.canvas.draw()
    names = {r["id"] for r in scene["robots"]}
    parts = {p["id"] for p in scene["parts"]}
    shown_at_start = None
    parts_named = []
    for k in range(len(scene["frames"])):
        artists = _draw(ax, scene, k)
        boxes = _texts(ax, artists)
        assert not _overlaps(boxes), (k, _overlaps(boxes))
        texts = {t for t, _ in boxes}
        parts_named.append(len(texts & parts))
        if k == 0:
            shown_at_start = texts
        if k == len(scene["frames"]) - 1:
            shown = texts & names
            assert shown < names and len(shown) >= 3  # as many as fit around the spot, the others left out
        for a in artists:
            a.remove()
    plt.close(fig)
    assert shown_at_start == names | parts  # spread out, every robot and every part is named
    assert np.mean(parts_named) >= 0.8 * len(parts)  # parts crowd at the goal as they arrive; most stay named


def test_the_key_shows_the_priority_scale_from_zero_to_the_missions_highest(cart_scene):
    from rescuebots.viz.replay import priority_colour, render_frames

    assert cart_scene["priority_max"] > cart_scene["initial_priority"]  # priorities flow as parts arrive
    img = np.asarray(render_frames(dict(cart_scene, frames=cart_scene["frames"][:1]))[0], dtype=np.int16)
    key = img[:, int(img.shape[1] * 5.0 / 6.9) + 5:]
    for colour in ("#440154", "#21918c", "#fde725"):  # viridis: low, middle, high
        assert (np.abs(key - _hex(colour)).sum(axis=2) <= 12).sum() >= 6, colour
    low, high = priority_colour(0.0, 4.0), priority_colour(4.0, 4.0)
    assert low != high and priority_colour(9.0, 4.0) == high
