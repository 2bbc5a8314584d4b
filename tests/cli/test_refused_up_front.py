"""Input that would fail minutes into a run is refused before anything is simulated or stored: a
store inside the report folder, repeated levels, the held-out suite as the training suite, a Dask
scheduler nobody answers at, generator settings the generator cannot use, a pipe as a store; and
user text with square brackets is printed as it is, never read as console markup."""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys

import pytest

from rescuebots.cli.main import main
from tests.helpers import refused

EXPERIMENTS = {
    "reproduce": ["reproduce", "--preset", "quick"],
    "compare": ["compare", "--preset", "compare-quick"],
    "study": ["study", "comm-range-quick"],
    "landscape": ["landscape", "--preset", "landscape-quick"],
    "optimizers": ["optimizers", "--preset", "optimizers-quick"],
}


def listing(folder):
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*"))


@pytest.mark.parametrize("name", sorted(EXPERIMENTS))
@pytest.mark.parametrize("through_a_link", [False, True])
def test_a_store_inside_the_report_folder_is_refused_before_anything_runs(tmp_path, capsys, name, through_a_link):
    (tmp_path / "rep").mkdir()
    inside = tmp_path / "rep" / "x.db"
    if through_a_link:
        (tmp_path / "link").symlink_to(tmp_path / "rep")
        inside = tmp_path / "link" / "x.db"
    before = listing(tmp_path)
    refused(capsys, [*EXPERIMENTS[name], "--out", str(tmp_path / "rep"), "--store", str(inside)], "--store", "inside the report folder")
    assert listing(tmp_path) == before


COMPARE_REPEATS = [
    ("losses: [0, 0]\n", "losses[1]", "listed twice"),
    ("losses: [0.1, 0.1000001]\n", "losses[1]", "both are 0.1 in the report"),
    ("ranges: [null, 25, null]\n", "ranges[2]", "null is listed twice"),
    ("ranges: [25, 25.0]\n", "ranges[1]", "listed twice"),
    ("arms: [immune-intuitive, greedy, greedy]\n", "arms[2]", "'greedy' is listed twice"),
]


@pytest.mark.parametrize("text,field,said", COMPARE_REPEATS, ids=[c[1] for c in COMPARE_REPEATS])
def test_a_level_listed_twice_in_a_compare_preset_is_refused_on_loading(tmp_path, capsys, text, field, said):
    f = tmp_path / "p.yaml"
    f.write_text(text)
    refused(capsys, ["compare", "--preset", str(f), "--out", str(tmp_path / "r")], f"p.yaml: {field}: ", said)
    assert listing(tmp_path) == ["p.yaml"]


def test_a_compare_preset_that_overrides_plain_settings_still_loads(tmp_path):
    from rescuebots.experiment.compare.spec import load_compare_preset

    f = tmp_path / "p.yaml"
    f.write_text("base: compare-quick\ntrials: 3\nsuite: smoke\nga_weights: paper-ga\nlosses: [0, 0.25]\nranges: [null, 30]\n")
    got = load_compare_preset(str(f))
    assert (got["trials"], got["losses"], got["ranges"]) == (3, [0.0, 0.25], [None, 30.0])


def study_refused(tmp_path, capsys, text, field, said):
    """A study file holding ``text`` is refused with one line naming ``field``, and nothing is written."""
    f = tmp_path / "s.yaml"
    f.write_text(text)
    refused(capsys, ["study", str(f), "--out", str(tmp_path / "r")], f"s.yaml: {field}: ", said)
    assert listing(tmp_path) == ["s.yaml"]


STUDY_REPEATS = [
    ("communication.loss: [0, 0.0]", "factors.communication.loss[1]", "listed twice"),
    ("communication.loss: [0.1, 0.1000001]", "factors.communication.loss[1]", "both are 0.1 in the report"),
    ("allocator: [immune, greedy, immune]", "factors.allocator[2]", "listed twice"),
    ("team.composition: [{pusher: 1}, {pusher: 1, gripper: 0}]", "factors.team.composition[1]", "a share of 0 adds no robot"),
]


@pytest.mark.parametrize("factors,field,said", STUDY_REPEATS, ids=[c[1] for c in STUDY_REPEATS])
def test_a_level_listed_twice_in_a_study_is_refused_on_loading(tmp_path, capsys, factors, field, said):
    study_refused(tmp_path, capsys, f"name: d\nbase: {{suite: smoke}}\nfactors: {{{factors}}}\ntrials: 1\n", field, said)


@pytest.mark.parametrize("how", ["by name", "a copy"])
@pytest.mark.parametrize("held", ["test50", "test50b", "test50c", "test50d", "test50e"])
def test_every_held_out_suite_as_a_reproductions_training_suite_is_refused_before_anything_runs(tmp_path, capsys, how, held):
    from rescuebots.scenarios.library import DATA, HELD_OUT

    assert held in HELD_OUT
    suite = held
    if how == "a copy":
        shutil.copytree(DATA / held, tmp_path / "mine")
        suite = str(tmp_path / "mine")
    f = tmp_path / "p.yaml"
    f.write_text(f"base: robust-quick\nsuite: {suite}\ntest_suites: [smoke]\n")  # robust-quick: a trials study would run first
    before = listing(tmp_path)
    refused(capsys, ["reproduce", "--preset", str(f), "--out", str(tmp_path / "r")], "p.yaml: suite: ", "held-out suite")
    assert listing(tmp_path) == before, "refused only after the store was made"
    refused(capsys, ["optimize", "--suite", suite, "--store", str(tmp_path / "s.db")], "--suite", "held-out suite")
    assert listing(tmp_path) == before


@pytest.mark.parametrize("text,said", [
    ("base: robust-quick\npopulation: 5\n", "must exceed the GA's five parents"),
    ("base: robust-quick\nreevaluate: 0\noptimizer_runs: 1\npopulation: 3\n", "at least 4 for NSGA-II"),
])
def test_a_population_the_optimisers_would_refuse_is_refused_on_loading(tmp_path, capsys, text, said):
    f = tmp_path / "p.yaml"
    f.write_text(text)
    refused(capsys, ["reproduce", "--preset", str(f), "--out", str(tmp_path / "r")], "p.yaml: population: ", said)
    assert listing(tmp_path) == ["p.yaml"]


def closed_port() -> int:
    """A port on this machine nothing listens at (one just let go of)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_an_unreachable_dask_scheduler_is_refused_before_any_store_is_made(tmp_path, capsys):
    from rescuebots.store import Store

    dask = ["--dask", f"tcp://127.0.0.1:{closed_port()}"]
    for name, argv in EXPERIMENTS.items():
        refused(capsys, [*argv, "--out", str(tmp_path / name), *dask], "--dask", "cannot reach the Dask scheduler")
    refused(capsys, ["optimize", "--suite", "smoke", "--store", str(tmp_path / "s.db"), *dask], "--dask", "cannot reach")
    assert listing(tmp_path) == []
    Store(tmp_path / "mine.db").close()  # a store the user had before: left as it was
    before = (tmp_path / "mine.db").read_bytes()
    refused(capsys, ["optimize", "--suite", "smoke", "--store", str(tmp_path / "mine.db"), *dask], "cannot reach")
    refused(capsys, [*EXPERIMENTS["compare"], "--out", str(tmp_path / "c"), "--store", str(tmp_path / "mine.db"), *dask], "cannot reach")
    assert listing(tmp_path) == ["mine.db"] and (tmp_path / "mine.db").read_bytes() == before


def test_a_port_where_no_scheduler_answers_is_refused_after_a_bounded_wait():
    from rescuebots.cli.common import reach_dask
    from rescuebots.errors import RescueError

    with socket.socket() as silent:  # accepts connections (the kernel's backlog) and never says a word
        silent.bind(("127.0.0.1", 0))
        silent.listen()
        with pytest.raises(RescueError, match="no Dask scheduler answered there within 2 s"):
            reach_dask(f"tcp://127.0.0.1:{silent.getsockname()[1]}", wait=2)  # Dask's own handshake would wait for ever


GENERATE = [
    ("shapes: []", "base.generate.shapes", "non-empty list of task-graph shapes"),
    ("shapes: [chain, blob]", "base.generate.shapes", "non-empty list of task-graph shapes"),
    ("team: [5, 2]", "base.generate.team", "the least first"),
    ("team: [0, 2]", "base.generate.team", "from 1 to 1000"),
    ("world: [3, 3]", "base.generate.world", "from 20 to 2000"),
    ("world: [20, 20]", "base.generate", "the generator cannot make these scenarios"),
    ('parts: "abc"', "base.generate.parts", "two whole numbers"),
    ("parts: [4]", "base.generate.parts", "two whole numbers"),
    ("detection: [9, 3]", "base.generate.detection", "the least first"),
    ("heavy_share: 2", "base.generate.heavy_share", "a share from 0 to 1"),
]


@pytest.mark.parametrize("setting,field,said", GENERATE, ids=[g[0] for g in GENERATE])
def test_generator_settings_the_generator_cannot_use_are_refused_with_one_line(tmp_path, capsys, setting, field, said):
    study_refused(tmp_path, capsys, f"name: g\nbase:\n  generate: {{seed: 1, count: 2, {setting}}}\n"
                  "factors: {communication.loss: [0, 0.1]}\ntrials: 1\n", field, said)


@pytest.mark.parametrize("file,body,field,said", [
    ("s.yaml", "name: my study\n", "name", "no spaces"),
    ("my study.yaml", "", "name", "its file's name is used: add one"),
    ("s.yaml", "name: " + "n" * 60 + "\n", "name", "at most 59"),
    ("s.yaml", "name: s\nseries: [communication.loss]\n", "series", "must be one of the factors"),
    ("s.yaml", "name: s\ndescription: {a: 1}\n", "description", "must be text"),
], ids=["space", "file name", "too long", "series a list", "description a mapping"])
def test_study_names_and_texts_that_would_break_later_are_refused(tmp_path, capsys, file, body, field, said):
    f = tmp_path / file
    f.write_text(body + "base:\n  generate: {seed: 1, count: 2}\nfactors: {communication.loss: [0, 0.1]}\ntrials: 1\n")
    refused(capsys, ["study", str(f), "--out", str(tmp_path / "r")], f"{file}: {field}: ", said)


@pytest.mark.parametrize("section", ["communication: 5", "limits: [1, 2]", "protocol: fast", "faults: {count: -1}"])
def test_scenario_sections_of_a_studys_base_are_checked_as_mappings_within_bounds(tmp_path, capsys, section):
    f = tmp_path / "s.yaml"
    f.write_text(f"name: s\nbase: {{suite: smoke, scenario: {{{section}}}}}\nfactors: {{communication.loss: [0, 0.1]}}\ntrials: 1\n")
    refused(capsys, ["study", str(f), "--out", str(tmp_path / "r")], f"s.yaml: base.scenario.{section.split(':')[0]}")


def run_cli(*argv, cwd=None):
    return subprocess.run([sys.executable, "-m", "rescuebots.cli.main", *argv], capture_output=True, text=True, timeout=120, cwd=cwd)


def test_a_named_pipe_as_a_store_or_a_spec_file_is_refused_not_waited_on(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    for argv in (["optimize", "--suite", "smoke", "--store", str(fifo)], ["runs", "list", "--store", str(fifo)],
                 ["study", str(fifo), "--out", str(tmp_path / "r")], ["compare", "--preset", str(fifo), "--out", str(tmp_path / "r")],
                 ["scenarios", "validate", str(fifo)], ["run", str(fifo)], ["run", "cart", "--weights", str(fifo)]):
        p = run_cli(*argv)  # before the fix, each of these waited for a writer for ever
        assert p.returncode == 2 and p.stderr.count("\n") == 1 and "is not a regular file" in p.stderr, (argv, p.stderr)
    assert listing(tmp_path) == ["pipe"]


BRACKETS = "[/b] [bold]x"


def test_square_brackets_in_a_study_and_its_paths_are_printed_as_they_are(tmp_path, capsys, monkeypatch):
    f = tmp_path / "s.yaml"
    f.write_text(f'name: "{BRACKETS}"\ndescription: "[/red] a study"\nbase: {{suite: smoke}}\n'
                 "factors: {communication.loss: [0, 0.1]}\ntrials: 1\n")
    (tmp_path / "a[").mkdir()
    store = tmp_path / "a[" / "x].db"  # a store path holding [/x]
    assert main(["study", str(f), "--out", str(tmp_path / "r"), "--store", str(store)]) == 0
    out = capsys.readouterr().out
    assert f"study {BRACKETS}" in out and f"in store {store}" in out, out
    assert (tmp_path / "r" / "report.md").is_file()

    from rescuebots.experiment.study import spec as study

    shipped = tmp_path / "studies"
    shipped.mkdir()
    (shipped / "odd.yaml").write_text('question: "Which [/i] is best? [x]"\n')
    monkeypatch.setattr(study, "STUDY_DIR", shipped)
    assert main(["studies"]) == 0
    assert "Which [/i] is best? [x]" in capsys.readouterr().out


def test_square_brackets_in_a_weights_path_and_a_scenario_description_are_printed_as_they_are(tmp_path, capsys):
    (tmp_path / "w[").mkdir()
    w = tmp_path / "w[" / "x].yaml"
    w.write_text("[1, 0, 0, 0, 0, 0, 0]\n")
    assert main(["run", "cart", "--weights", str(w)]) == 0
    assert f"weights {w}" in capsys.readouterr().out
    from rescuebots.model.io import save_scenario
    from rescuebots.scenarios.generator import make_cart

    sc = tmp_path / "w[" / "s].yaml"  # a path holding [/s]
    save_scenario(make_cart().model_copy(update={"description": "rubble [/red] everywhere"}), sc)
    assert main(["scenarios", "show", str(sc)]) == 0
    assert "rubble [/red] everywhere" in capsys.readouterr().out
    assert main(["scenarios", "validate", str(sc)]) == 0
    assert f"ok: {sc}" in capsys.readouterr().out
