"""The HTML viewer explains a mission (in a real headless Chromium): part names, priorities and the
task graph, targets, moving obstacles, messages fading, the selected robot's range and knowledge,
the timeline strip linked to the scrubber, a failed mission's cause, and two missions compared."""

from __future__ import annotations

import itertools
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from rescuebots.cli.main import main
from rescuebots.engine.api import run_mission
from rescuebots.engine.kernel import STATE_NAMES
from rescuebots.model.io import dump_scenario
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario
from rescuebots.scenarios.regimes import get_regime
from rescuebots.engine import kernel as K
from rescuebots.viz.scene import addressed, beliefs, divergence, hearing, involved, knowledge

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
W = load_weights("intuitive")
RANGE = 30.0
#: Largest viewer file of a paper50 mission (bytes).
MAX_BYTES = 10 * 2**20


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """The viewer files the tests open, each written by the command line."""
    d = tmp_path_factory.mktemp("viewer")
    cart = load_named_scenario("cart")
    ranged = cart.model_copy(update={"name": "cart-ranged", "communication": cart.communication.model_copy(update={"range": RANGE})})
    (d / "cart-ranged.yaml").write_text(dump_scenario(ranged))
    relayed = cart.model_copy(update={"name": "cart-relay", "communication": cart.communication.model_copy(update={"range": 12.0, "relay": True}),
                                      "faults": cart.faults.model_copy(update={"kind": "mute", "probability": 0.5})})
    (d / "cart-relay.yaml").write_text(dump_scenario(relayed))
    argv = {
        "paper50-03": ["replay", "paper50-03", "--out", str(d / "p03.html")],
        "ranged": ["replay", str(d / "cart-ranged.yaml"), "--out", str(d / "ranged.html"), "--seed", "1"],
        "relay": ["replay", str(d / "cart-relay.yaml"), "--out", str(d / "relay.html"), "--seed", "1"],
        "failed": ["replay", "paper50-11", "--regime", "paper", "--out", str(d / "failed.html")],
        "compare": ["replay", "paper50-11", "--out", str(d / "compare.html"), "--compare", "regime=paper", "regime=extended"],
    }
    out = {}
    for key, args in argv.items():
        assert main(args) == 0, key
        out[key] = Path(args[args.index("--out") + 1])
    out["ranged_scenario"] = ranged
    out["relay_scenario"] = relayed
    return out


@pytest.fixture(scope="module")
def browser():
    if CHROMIUM is None:
        pytest.skip(reason="Debian's chromium is not installed (.ci/run installs it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=[
            "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
            "--disable-component-update", "--disable-sync"])
        yield b
        b.close()


class Page:
    """A viewer page open in the browser, with the requests it made and the errors it raised."""

    def __init__(self, browser, path) -> None:
        self.page = browser.new_page(viewport={"width": 1400, "height": 1500})
        self.requests: list[str] = []
        self.errors: list[str] = []
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(path.as_uri())
        self.uri = path.as_uri()

    def js(self, code: str):
        return self.page.evaluate(code)

    def show_step(self, step: int) -> None:
        """Show the first drawn step at or after ``step``."""
        steps = self.js("window.viewer.steps()")
        self.js(f"window.viewer.show({min(int(np.searchsorted(steps, step)), len(steps) - 1)})")

    def close(self) -> None:
        assert not self.errors, self.errors
        assert self.requests == [self.uri], self.requests  # the page itself, and nothing else
        self.page.close()


@pytest.fixture
def open_page(browser):
    opened: list[Page] = []

    def open_(path) -> Page:
        p = Page(browser, path)
        opened.append(p)
        return p

    yield open_
    for p in opened:
        p.close()


def _overlaps(boxes: list[dict]) -> list:
    return [(a["text"], b["text"]) for a, b in itertools.combinations(boxes, 2)
            if a["x0"] < b["x1"] and b["x0"] < a["x1"] and a["y0"] < b["y1"] and b["y0"] < a["y1"]]


def test_the_map_shows_part_names_priorities_the_task_graph_targets_and_moving_obstacles(pages, open_page):
    s = load_named_scenario("paper50-03")
    r = run_mission(s, W, seed=0, trace=True)
    v = open_page(pages["paper50-03"])
    assert v.js("window.viewer.nframes()") == r.steps + 1  # every step drawn
    d0 = v.js("window.viewer.drawn()")
    assert {b["id"] for b in d0["partLabels"]} == {p.id for p in s.parts}
    assert not _overlaps(d0["partLabels"] + d0["robotLabels"] + d0["words"])
    assert sorted(map(tuple, d0["edges"])) == sorted(map(tuple, s.edges))
    assert d0["targets"] == [] and len(set(d0["partColours"])) == 1  # every robot searches; every priority P
    # the first delivery: its edges leave the graph and its neighbour's priority (and colour) rises
    ev = r.trace.event_records(s)
    first = next(e for e in ev if e["event"] == "deliver")
    raised = next(e for e in ev if e["event"] == "priority")
    v.show_step(first["step"])
    d1 = v.js("window.viewer.drawn()")
    assert d1["step"] == first["step"]
    assert len(d1["edges"]) == len(s.edges) - sum(first["part"] in e for e in s.edges)
    assert all(first["part"] not in e for e in d1["edges"])
    j, dj = [p.id for p in s.parts].index(raised["part"]), [p.id for p in s.parts].index(first["part"])
    assert d1["partColours"][j] != d0["partColours"][j] and d1["partColours"][dj] == "#ccc"
    assert v.js("window.viewer.frameData()")["parts"][j][3] == pytest.approx(raised["priority"], abs=1e-4)
    # a line from each robot to its target; moving obstacles where the trace has them
    v.show_step(60)
    fr = v.js("window.viewer.frameData()")
    d2 = v.js("window.viewer.drawn()")
    want = [[s.robots[i].id, s.parts[rb[4]].id] for i, rb in enumerate(fr["robots"]) if rb[4] >= 0]
    assert want and d2["targets"] == want
    assert d2["dynamic"] == fr["dynamic"] and d2["dynamic"] != d0["dynamic"]
    assert np.allclose(d2["dynamic"], r.trace.dynamic[60], atol=0.01)
    assert not _overlaps(d2["partLabels"] + d2["robotLabels"] + d2["words"])
    # the key: the priority scale up to the mission's highest priority; communication is global here
    key = v.page.text_content("#prioritykey")
    top = max(float(s.priority), float(r.trace.parts[:, :, 3][r.trace.parts[:, :, 2] != 2].max()))
    assert key.startswith("part priority: 0") and key.endswith(f"{top:g}"[:4])
    assert "communication: global" in v.page.text_content("#commkey")
    v.js("window.viewer.select('robot', 2)")
    assert v.js("window.viewer.drawn()")["range"] == {"robot": s.robots[2].id, "range": None, "global": True}


def test_messages_are_drawn_as_sent_and_fade_out(pages, open_page):
    s = load_named_scenario("paper50-03")
    r = run_mission(s, W, seed=0, trace=True)
    ev = r.trace.event_records(s)
    i, call = next((i, e) for i, e in enumerate(ev) if e["event"] == "call")
    v = open_page(pages["paper50-03"])
    fade = v.js("window.viewer.fade")
    assert fade >= 2

    def drawn_call():
        return [m for m in v.js("window.viewer.drawn()")["messages"] if m["i"] == i]

    v.show_step(call["step"] - 1)
    assert drawn_call() == []
    v.show_step(call["step"])
    (m,) = drawn_call()
    assert m["alpha"] == 1 and m["event"] == "call" and m["call"] == call["call"] and m["robot"] == call["robot"]
    v.show_step(call["step"] + fade // 2)
    (m,) = drawn_call()
    assert 0 < m["alpha"] < 1
    v.show_step(call["step"] + fade)
    assert drawn_call() == []
    kinds = set()
    for step in range(0, r.steps, 3):
        v.show_step(step)
        kinds |= {m["event"] for m in v.js("window.viewer.drawn()")["messages"]}
    assert {"call", "bid", "claim"} <= kinds


def test_selecting_a_robot_shows_its_range_state_target_capacity_events_and_the_parts_it_knows_of(pages, open_page):
    s = pages["ranged_scenario"]
    r = run_mission(s, W, seed=1, trace=True)
    _, heard = hearing(r.trace, s, "immune")
    knows = knowledge(r.trace, s, heard)
    v = open_page(pages["ranged"])
    assert f"communication range {RANGE:g} units" in v.page.text_content("#commkey")
    rb = max(range(len(s.robots)), key=lambda q: len(knows[q]))  # the robot that learns most
    late = max(row[1] for row in knows[rb])
    early = min(row[1] for row in knows[rb])
    v.show_step(late)
    x, y = v.js(f"window.viewer.screenPos('robot', {rb})")
    v.page.mouse.click(x, y)
    assert v.js("window.viewer.selected()") == {"kind": "robot", "i": rb, "pane": 0}
    fr = v.js("window.viewer.frameData()")
    details = v.page.text_content("#details")
    m = s.robots[rb]
    target = "none" if fr["robots"][rb][4] < 0 else s.parts[fr["robots"][rb][4]].id
    assert details.startswith(f"robot {m.id}\nstate: {STATE_NAMES[int(r.trace.robots[fr['step'], rb, 3])]}\n")
    assert f"target: {target}\n" in details and f"capacity: {m.capacity:g}" in details and "recent (step: what):" in details
    d = v.js("window.viewer.drawn()")
    assert d["range"]["robot"] == m.id and d["range"]["radius_px"] == pytest.approx(RANGE * v.js("window.viewer.scale()"))

    def known_at(step):
        return sorted(s.parts[row[0]].id for row in knows[rb] if row[1] <= step)

    assert sorted(d["known"]) == known_at(fr["step"]) and len(d["known"]) >= 2
    assert f"knows of {len(d['known'])}/{len(s.parts)} parts" in details
    v.show_step(early - 1)
    d = v.js("window.viewer.drawn()")
    assert d["known"] == [] and "knows of 0/" in v.page.text_content("#details")
    v.show_step(early)
    assert sorted(v.js("window.viewer.drawn()")["known"]) == known_at(early) != []
    # its last events: the latest ones of the robot itself are listed, newest first
    own = [e for e in r.trace.event_records(s) if e.get("robot") == m.id and e["step"] <= late]
    v.show_step(late)
    lines = v.page.text_content("#details").split("recent (step: what):\n")[1].splitlines()
    assert f"  {own[-1]['step']}:" in "\n".join(lines[:8])
    # clicking a part shows who knows of it
    v.js("window.viewer.select('part', 0)")
    assert v.page.text_content("#details").startswith(f"part {s.parts[0].id}") and "known to:" in v.page.text_content("#details")


def test_the_timeline_strip_shows_states_and_events_and_moves_the_scrubber(pages, open_page):
    s = load_named_scenario("paper50-03")
    r = run_mission(s, W, seed=0, trace=True)
    ev = r.trace.event_records(s)
    v = open_page(pages["paper50-03"])
    tl = v.js("window.viewer.timeline()")
    assert tl["rows"] == len(s.robots) and tl["maxStep"] == r.steps and tl["failure"] == ""
    kinds = [m["kind"] for m in tl["markers"]]
    assert kinds.count("deliver") == len(s.parts) == sum(e["event"] == "deliver" for e in ev)
    assert kinds.count("conflict") == sum(e["event"] == "conflict" for e in ev) >= 1
    assert kinds.count("aid") == sum(e["event"] == "call" and e["call"] == "aid" for e in ev) >= 1
    assert kinds.count("giveup") == sum(e["event"] == "drop" or e.get("reason") in ("gave up", "out of patience") for e in ev)
    assert "failure" not in kinds and "divergence" not in kinds
    # a click on the strip moves the scrubber there, the cursor with it
    x, y = v.js("window.viewer.stripPos(200)")
    v.page.mouse.click(x, y)
    assert abs(v.js("window.viewer.step()") - 200) <= 1
    assert v.js("+document.getElementById('scrub').value") == v.js("window.viewer.frame()")
    assert v.js("window.viewer.timeline()")["cursor"]["step"] == v.js("window.viewer.step()")
    # a click on a mark moves it to that event's step
    delivered = sorted(e["step"] for e in ev if e["event"] == "deliver")
    x, y = v.js("window.viewer.markerPos('deliver', 3)")
    v.page.mouse.click(x, y)
    assert v.js("window.viewer.step()") == sorted(m["step"] for m in tl["markers"] if m["kind"] == "deliver")[3] in delivered
    conflict = next(e for e in ev if e["event"] == "conflict")
    x, y = v.js("window.viewer.markerPos('conflict', 0)")
    v.page.mouse.click(x, y)
    assert v.js("window.viewer.step()") == conflict["step"]
    assert v.page.text_content("#stepnum") == f"step {conflict['step']}"
    # the rows' colours are the robots' states
    v.page.mouse.click(*v.js("window.viewer.stripPos(0)"))
    assert v.js("window.viewer.step()") == 0
    shot = v.page.locator("#strip").screenshot()
    from io import BytesIO

    from PIL import Image

    img = np.asarray(Image.open(BytesIO(shot)).convert("RGB"), dtype=int)
    colours = {tuple(int(c[i:i + 2], 16) for i in (1, 3, 5)) for c in ("#1f77b4", "#d62728", "#ff7f0e")}  # search, push, wait
    for c in colours:
        assert (np.abs(img - np.array(c)).sum(axis=2) <= 6).sum() > 50, c


def test_a_failed_mission_shows_its_failure_cause_on_the_timeline(pages, open_page):
    s = get_regime("paper").apply(load_named_scenario("paper50-11"))
    r = run_mission(s, W, seed=0, trace=True)
    assert not r.completed and r.failure == "deadlock"
    v = open_page(pages["failed"])
    tl = v.js("window.viewer.timeline()")
    (f,) = [m for m in tl["markers"] if m["kind"] == "failure"]
    assert f["cause"] == "deadlock" and "deadlock" in f["label"]
    assert tl["failure"].startswith("failed (deadlock: every robot able to help waits at a part, from step ")
    assert v.page.text_content("#failure") == tl["failure"]
    since = int(re.search(r"from step (\d+) on", tl["failure"]).group(1))
    assert 0 < since < r.steps and f["step"] == since
    left = [p for p, d in r.delivered.items() if d is None]
    who = involved(r.trace, s)
    assert who and all(int(r.trace.robots[-1, q, 3]) == K.WAIT for q in who)  # a deadlock's robots wait
    assert tl["failure"].endswith("not delivered: " + ", ".join(left) + "; robots at them at the end: "
                                  + ", ".join(s.robots[q].id for q in who))
    assert v.js("window.viewer.nframes()") <= 2000 < r.steps  # sampled
    x, y = v.js("window.viewer.markerPos('failure')")
    v.page.mouse.click(x, y)
    assert since <= v.js("window.viewer.step()") <= since + r.steps / 1999 + 1
    # the click selects the robot the failure involves, and shows what it knew then
    assert v.js("window.viewer.selected()") == {"kind": "robot", "i": who[0], "pane": 0}
    details = v.page.text_content("#details")
    assert details.startswith(f"robot {s.robots[who[0]].id}\nstate: wait\n") and "its own map: " in details
    assert "beliefs (part: what, where; priority):" in details and ": target at " in details


def test_a_selected_robot_shows_its_own_map_and_where_it_believes_the_parts_lie(pages, open_page):
    s = load_named_scenario("paper50-03")
    r = run_mission(s, W, seed=0, trace=True)
    tr = r.trace
    bel = beliefs(tr)
    R, P = len(s.robots), len(s.parts)

    def belief_at(q, j, t):
        rows = [row for row in bel[q] if row[1] == j and row[0] <= t]
        return rows[-1] if rows and rows[-1][2] != 0 else None

    def off(row, t):
        return float(np.hypot(row[3] - tr.parts[t, row[1], 0], row[4] - tr.parts[t, row[1], 1]))

    def apart():  # a robot, a step and a part it believes lies somewhere the part no longer is
        for q in range(R):
            for n, row in enumerate(bel[q]):
                nxt = next((o[0] for o in bel[q][n + 1:] if o[1] == row[1]), r.steps + 1)
                for t in range(row[0], nxt):
                    if row[2] in (1, 2) and off(row, t) > 0.5:
                        return q, t, row[1]
        raise AssertionError("no robot believes a part is where it is not")

    q, t, j = apart()
    v = open_page(pages["paper50-03"])
    v.js(f"window.viewer.select('robot', {q})")
    v.show_step(t)
    assert v.js("window.viewer.step()") == t  # every step of this mission is drawn
    d = v.js("window.viewer.drawn()")
    n_known = int(np.sum((tr.map_known[q] >= 0) & (tr.map_known[q] <= t)))
    unknown = [o.id for o, at in zip(s.obstacles, tr.map_known[q]) if not 0 <= at <= t]
    assert d["map"] == {"robot": s.robots[q].id, "own": True, "known": n_known, "of": len(s.obstacles), "unknown": unknown}
    expect = {s.parts[jj].id: belief_at(q, jj, t) for jj in range(P) if belief_at(q, jj, t)}
    assert {b["part"] for b in d["beliefs"]} == set(expect)
    for b in d["beliefs"]:
        row = expect[b["part"]]
        assert b["belief"] == K.KNOW_NAMES[row[2]]
        if row[2] in (1, 2):
            assert b["at"] == [row[3], row[4]] and b["off"] == pytest.approx(off(row, t), abs=0.01)
    mine = next(b for b in d["beliefs"] if b["part"] == s.parts[j].id)
    assert mine["off"] > 0.5  # drawn apart from the part, dashed to it
    assert v.js(f"window.viewer.belief({q}, {j})") == belief_at(q, j, t)
    details = v.page.text_content("#details")
    assert f"its own map: {n_known}/{len(s.obstacles)} debris known" in details
    assert f"{s.parts[j].id}: {K.KNOW_NAMES[belief_at(q, j, t)[2]]} at " in details and "from where it is)" in details
    # at the start it knows less of the map; the part's pane says who believes what of it
    v.show_step(0)
    assert v.js("window.viewer.drawn()")["map"]["known"] <= n_known
    v.show_step(t)
    v.js(f"window.viewer.select('part', {j})")
    assert f"{s.robots[q].id} ({K.KNOW_NAMES[belief_at(q, j, t)[2]]}, {mine['off']:.1f} off)" in v.page.text_content("#details")


def test_two_missions_side_by_side_step_together_and_their_divergence_is_marked(pages, open_page):
    s = load_named_scenario("paper50-11")
    a = run_mission(get_regime("paper").apply(s), W, seed=0, trace=True)
    b = run_mission(s, W, seed=0, trace=True)
    first = divergence(a.trace, b.trace)
    assert first is not None and b.steps < a.steps
    v = open_page(pages["compare"])
    assert v.js("window.viewer.panes()") == 2 and v.js("window.viewer.divergence") == first
    heads = [v.page.text_content(f"#pane{p} .head") for p in (0, 1)]
    assert heads[0].startswith("regime=paper: paper50-11") and heads[1].startswith("regime=extended: paper50-11")
    for p in (0, 1):
        marks = [m for m in v.js(f"window.viewer.timeline({p})")["markers"] if m["kind"] == "divergence"]
        assert [m["step"] for m in marks] == [first]
    assert "failure" in [m["kind"] for m in v.js("window.viewer.timeline(0)")["markers"]]
    assert "failure" not in [m["kind"] for m in v.js("window.viewer.timeline(1)")["markers"]]
    steps = v.js("window.viewer.steps()")
    assert first in steps and first - 1 in steps and steps[-1] == a.steps
    # one scrubber: both panes show the same step; the same robots until the divergence, not at it
    v.show_step(first - 1)
    assert v.js("window.viewer.paneStep(0)") == v.js("window.viewer.paneStep(1)") == first - 1
    fa, fb = v.js("window.viewer.frameData(0)"), v.js("window.viewer.frameData(1)")
    assert fa["robots"] == fb["robots"]
    v.show_step(first)
    fa, fb = v.js("window.viewer.frameData(0)"), v.js("window.viewer.frameData(1)")
    assert fa["step"] == fb["step"] == first and fa["robots"] != fb["robots"]
    v.page.fill("#scrub", str(len(steps) - 1))
    v.page.dispatch_event("#scrub", "input")
    assert v.js("window.viewer.paneStep(0)") == a.steps and v.js("window.viewer.paneStep(1)") == b.steps  # B has ended
    x, y = v.js("window.viewer.markerPos('divergence', 0, 1)")
    v.page.mouse.click(x, y)
    assert v.js("window.viewer.step()") == first
    assert v.page.text_content("#score") == f"the missions differ from step {first}"


def test_the_files_are_self_contained_and_a_paper50_mission_stays_small(pages):
    for key in ("paper50-03", "ranged", "failed", "compare"):
        text = pages[key].read_text(encoding="utf-8")
        assert not re.search(r"https?://", text), key
        assert not re.search(r"<(link|img|iframe|object|embed)\b|\bsrc\s*=|@import|url\(", text, re.IGNORECASE), key
        assert pages[key].stat().st_size < MAX_BYTES, key
    # the failed mission runs to the step limit (5000 steps): the most frames a paper50 viewer holds
    assert pages["failed"].stat().st_size < MAX_BYTES / 4
    assert pages["compare"].stat().st_size < MAX_BYTES / 2


BAD_COMPARE = [
    (["--compare", "allocator=nope", "immune"], "--compare: unknown allocator 'nope' in 'allocator=nope'; choose one of immune"),
    (["--compare", "colour=red", "greedy"], "--compare: unknown setting 'colour' in 'colour=red'; use allocator=, weights=, regime="),
    (["--compare", "banana", "greedy"], "--compare: 'banana' is not an allocation policy"),
    (["--compare", "greedy", "allocator=greedy"], "--compare: A and B are the same mission (allocator=greedy,"),
    (["--compare", "greedy,allocator=immune", "immune"], "--compare: 'greedy,allocator=immune' sets allocator twice"),
    (["--compare", "greedy,", "immune"], "--compare: 'greedy,' has an empty setting"),
    (["--compare", "weights=no-such.yaml", "immune"], "--compare: "),
    (["--compare", "conflicts=maybe", "immune"], "--compare: unknown conflicts 'maybe' in 'conflicts=maybe'; choose one of on, off"),
]


@pytest.mark.parametrize("extra,message", BAD_COMPARE, ids=[" ".join(a[1:]) for a, _ in BAD_COMPARE])
def test_bad_compare_input_is_refused_in_one_line(tmp_path, capsys, extra, message):
    out = tmp_path / "x.html"
    code = main(["replay", "cart", "--out", str(out), *extra])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err, err
    assert message in err, err
    assert not out.exists()


def test_compare_needs_an_html_viewer_and_two_values(tmp_path, capsys):
    code = main(["replay", "cart", "--out", str(tmp_path / "x.gif"), "--compare", "greedy", "immune"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--compare: draws two missions in the HTML viewer only; give --out x.html" in err
    code = main(["replay", "cart", "--out", str(tmp_path / "x.html"), "--compare", "greedy"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--compare" in err and "2 arguments" in err, err


def test_compare_takes_bare_names_and_settings_joined(tmp_path, capsys):
    out = tmp_path / "c.html"
    assert main(["replay", "cart", "--out", str(out), "--compare", "greedy", "paper-ga,conflicts=off", "--seed", "1"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("cart (allocator=greedy,weights=intuitive,conflicts=on): ")
    assert lines[1].startswith("cart (allocator=immune,weights=paper-ga,conflicts=off): ")
    assert re.fullmatch(rf"they first differ at step \d+; written to {re.escape(str(out))}", lines[2])
    assert '"label":"allocator=greedy,weights=intuitive,conflicts=on"' in out.read_text()


@pytest.mark.parametrize("key", ["ranged", "relay"])
def test_the_selected_robot_s_links_reach_whom_the_engine_addresses(pages, open_page, key):
    """Within range, and with relay through robots in range (a mute robot relays nothing): the
    robots the viewer links to the selected one are those its message would reach, step by step."""
    s = pages[f"{key}_scenario"]
    r = run_mission(s, W, seed=1, trace=True)
    v = open_page(pages[key])
    steps = v.js("window.viewer.steps()")
    differ = 0
    for rb in range(len(s.robots)):
        v.js(f"window.viewer.select('robot', {rb})")
        seen = set()
        for i in range(0, len(steps), max(1, len(steps) // 25)):
            v.js(f"window.viewer.show({i})")
            t = steps[i]
            want = [s.robots[q].id for q in addressed(r.trace, s, t, rb)]
            assert v.js("window.viewer.drawn()")["links"] == {"robot": s.robots[rb].id, "reaches": want}, (rb, t)
            seen.add(tuple(want))
        differ += len(seen) > 1
    assert differ >= 2  # the links change as the robots move
    assert "its messages reach now: " in v.page.text_content("#details")
