"""What the command line says: progress off a terminal, the help, the report's messages about what
a store holds, the checker's digests, and the smoke-test warning of the quick comparison."""

from __future__ import annotations

import re
import shlex
import shutil
import sqlite3
import subprocess
import sys

import pytest

from rescuebots.cli.main import main

LAUNCH = [shutil.which("rescuebots")] if shutil.which("rescuebots") else [sys.executable, "-m", "rescuebots.cli.main"]
#: A progress line: ``LABEL: WHAT; elapsed H:MM:SS, remaining H:MM:SS|unknown`` or ``LABEL: WHAT; done in H:MM:SS``.
LINE = re.compile(r"^(?P<label>[^:]+): (?P<what>.+); (?:elapsed \d+:\d\d:\d\d, remaining (?:at most )?(?:\d+:\d\d:\d\d|unknown)"
                  r"|done in (?P<took>\d+:\d\d:\d\d))$")


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    """A quick comparison run with its output into a pipe (as under nohup or in CI): (folder, stdout)."""
    d = tmp_path_factory.mktemp("cmp")
    p = subprocess.run([*LAUNCH, "compare", "--preset", "compare-quick", "--out", str(d / "cq"), "--store", str(d / "s.db")],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert p.returncode == 0, p.stderr
    return d, p.stdout


def test_progress_into_a_pipe_is_a_plain_line_per_step_with_elapsed_and_remaining_time(compared):
    from rescuebots.experiment.compare.spec import PRESETS, conditions

    _, out = compared
    lines = out.splitlines()
    assert "━" not in out and "\x1b" not in out  # no bar, no terminal codes
    assert lines[-1].startswith("report written to ")
    progress = [LINE.match(ln) for ln in lines[:-1]]
    assert all(progress), lines
    labels = [c.label for c in conditions(PRESETS["compare-quick"])]
    assert [m["label"] for m in progress if m["took"]] == labels  # every step ends with a line, in order
    n = PRESETS["compare-quick"]["trials"] * len(PRESETS["compare-quick"]["arms"])
    for label in labels:
        mine = [m for m in progress if m["label"] == label]
        assert mine[0]["what"] == f"0/{n}" and mine[-1]["what"] == f"{n}/{n}"
        took = sum(int(x) * 60**i for i, x in enumerate(reversed(mine[-1]["took"].split(":"))))
        assert len(mine) <= 2 + took // 5 + 1  # at most one line every five seconds, besides the first and the last


def test_optimize_off_a_terminal_prints_its_generations(tmp_path, capsys):
    code, out, _ = run(capsys, "optimize", "--suite", "smoke", "--runs", "2", "--population", "4", "--max-generations", "3", "--trials", "1",
                       "--store", str(tmp_path / "s.db"))
    assert code == 0
    lines = [ln for ln in out.splitlines() if ln.startswith("run ")]
    assert all(LINE.match(ln) for ln in lines), lines
    assert lines[0].startswith("run 1/2: generation 1/3, ") and "best so far" in lines[0] and "remaining" in lines[0]
    assert [ln.split(";")[0].split(",")[0] for ln in lines if "done in" in ln] == ["run 1/2: generation 3/3", "run 2/2: generation 3/3"]


def test_plain_progress_keeps_to_its_rate_and_estimates_what_remains(capsys):
    from rescuebots.cli.common import PlainProgress

    slow = PlainProgress(every=3600)
    slow.start("step", 100)
    for _ in range(100):
        slow.advance("step", 1)
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2 and lines[0].startswith("step: 0/100; elapsed") and lines[1].startswith("step: 100/100; done in")
    every = PlainProgress(every=0)
    every.start("eval", 10)
    every.advance("eval", 4)  # found done: the pace is measured from here on
    every.advance("eval", 3)
    lines = capsys.readouterr().out.splitlines()
    assert lines[1].endswith("remaining unknown") and re.search(r"7/10; elapsed 0:00:00, remaining 0:00:00$", lines[2])


COMMANDS = [["run"], ["evaluate"], ["bench"], ["check"], ["optimize"], ["reproduce"], ["report"], ["replay"], ["compare"], ["study"], ["landscape"], ["optimizers"],
            ["studies"], ["scenarios"], ["scenarios", "validate"], ["scenarios", "export"], ["runs"], ["runs", "list"], ["runs", "show"], []]


@pytest.mark.parametrize("cmd", COMMANDS, ids=lambda c: " ".join(c) or "rescuebots")
def test_the_help_shows_no_python_types_for_flags_and_lists(capsys, cmd):
    code, out, _ = run(capsys, *cmd, "--help")
    assert code == 0 and "Usage: rescuebots" in out
    assert "<bool>" not in out and "<list[" not in out, out


def _flat(text: str) -> str:
    return " ".join(text.replace("│", " ").split())


def test_the_help_lists_every_policy_arm_and_study_from_the_registries(capsys):
    from rescuebots.engine.api import ALLOCATORS
    from rescuebots.experiment.compare.spec import ARMS
    from rescuebots.experiment.study.spec import shipped

    assert {policy for policy, *_ in ARMS.values()} == set(ALLOCATORS)  # "every allocation policy of the engine"
    _, out, _ = run(capsys, "compare", "--help")
    assert f"({', '.join(ALLOCATORS)})" in _flat(out) and f"The arms: {', '.join(ARMS)}." in _flat(out)
    _, out, _ = run(capsys, "study", "--help")
    assert all(name.removesuffix("-quick") in _flat(out) for name in shipped()) and "knowledge" in _flat(out)
    _, out, _ = run(capsys, "--help")
    assert "{" not in out and "cbba" in _flat(out)


def test_report_says_what_a_store_holds_when_it_cannot_pick_one_report(compared, tmp_path, capsys):
    d, _ = compared
    db = tmp_path / "both.db"
    shutil.copy(d / "s.db", db)
    assert run(capsys, "study", "team-size-quick", "--out", str(tmp_path / "st"), "--store", str(db))[0] == 0
    con = sqlite3.connect(db)
    keys = dict(con.execute("SELECT kind, key FROM experiments"))
    con.close()
    code, _, err = run(capsys, "report", "--store", str(db), "--out", str(tmp_path / "r"))
    assert code == 2 and err.count("\n") == 1
    assert f"holds a comparison ({keys['compare']}) and a study ({keys['study']}); choose one with --experiment ID" in err
    assert "reproduction" not in err
    code, out, _ = run(capsys, "report", "--store", str(db), "--out", str(tmp_path / "r"), "--experiment", keys["study"][:6])
    assert code == 0 and (tmp_path / "r" / "report.md").read_text().startswith("#")
    code, _, err = run(capsys, "report", "--store", str(db), "--out", str(tmp_path / "r2"), "--experiment", "zz")
    assert code == 2 and "--experiment: holds no reproduction, comparison or study with an id starting 'zz'" in err
    opt = tmp_path / "opt.db"
    assert run(capsys, "optimize", "--suite", "smoke", "--population", "4", "--max-generations", "1", "--store", str(opt))[0] == 0
    code, _, err = run(capsys, "report", "--store", str(opt), "--out", str(tmp_path / "r3"))
    assert code == 2 and "holds no reproduction, comparison or study to report (it holds an optimisation (" in err
    assert f"see 'rescuebots runs list --store {opt}'" in err


def test_report_of_an_unfinished_comparison_gives_the_command_that_finishes_it(compared, tmp_path, capsys):
    d, _ = compared
    db = tmp_path / "cut.db"
    shutil.copy(d / "s.db", db)
    con = sqlite3.connect(db)
    con.execute("DELETE FROM chunks WHERE chunk = 1 AND part LIKE 'cbba/%'")  # as if stopped before those chunks
    con.commit()
    con.close()
    code, _, err = run(capsys, "report", "--store", str(db), "--out", str(tmp_path / "r"))
    assert code == 2 and err.count("\n") == 1 and "add --resume" not in err
    assert "its comparison is not finished (cbba, loss 0, range global); finish it with 'rescuebots compare " in err
    finish = err.split("finish it with '", 1)[1].rsplit("'", 1)[0]
    assert finish.endswith(f"--store {db} --resume")
    assert run(capsys, *shlex.split(finish)[1:])[0] == 0  # the command, as given, finishes it
    assert run(capsys, "report", "--store", str(db), "--out", str(tmp_path / "r"))[0] == 0


def test_the_quick_comparison_says_it_is_a_smoke_test_and_others_do_not(compared, tmp_path, capsys):
    d, _ = compared
    assert "> **A smoke test, not a result.** The compare-quick preset" in (d / "cq" / "report.md").read_text()
    preset = tmp_path / "mine.yaml"
    preset.write_text("base: compare-quick\ntrials: 2\nchunk_trials: 2\narms: [immune-intuitive, greedy]\nlosses: [0]\nranges: [null]\n")
    assert run(capsys, "compare", "--preset", str(preset), "--out", str(tmp_path / "mine"))[0] == 0
    text = (tmp_path / "mine" / "report.md").read_text()
    assert text.startswith("# Allocation policies compared (mine preset)") and "smoke test" not in text


def test_the_checkers_batch_digest_is_a_sha256_of_the_score_steps_and_counters():
    """(``rescuebots check`` prints the first 16 hex digits of each: tests/reliability/test_check.py.)"""
    from rescuebots.engine.check import _score_digest
    from rescuebots.model.weights import load_weights

    w = [float(v) for v in load_weights("intuitive")]
    alone = _score_digest("cart", w, 0, 0, True, "immune", batch=False, threads=1)
    assert re.fullmatch(r"[0-9a-f]{64}", alone)
    assert _score_digest("cart", w, 0, 0, True, "immune", batch=True, threads=2) == alone
    assert _score_digest("cart", w, 0, 1, True, "immune", batch=False, threads=1) != alone  # another trial, another digest
