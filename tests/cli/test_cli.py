"""The command line: results, repeatability, and one-line errors with exit code 2."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from rescuebots.cli.main import main


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_run_cart_json_repeats_exactly(capsys):
    code, a, _ = run(capsys, "run", "cart", "--json", "--seed", "4")
    assert code == 0
    code, b, _ = run(capsys, "run", "cart", "--json", "--seed", "4")
    ra, rb = json.loads(a), json.loads(b)
    assert ra == rb
    assert {"steps", "score", "completed", "delivered"} <= set(ra)
    assert ra["completed"] and ra["score"] == ra["steps"]


def test_evaluate_repeats_exactly_and_reports_the_distribution(capsys):
    argv = ("evaluate", "--suite", "smoke", "--weights", "intuitive", "--trials", "4", "--json")
    code, a, _ = run(capsys, *argv)
    assert code == 0
    _, b, _ = run(capsys, *argv)
    ra = json.loads(a)
    assert ra["scores"] == json.loads(b)["scores"] and len(ra["scores"]) == 4
    assert {"mean", "median", "std", "completed_share"} <= set(ra)
    code, text, _ = run(capsys, "evaluate", "--suite", "smoke", "--trials", "2", "--no-conflicts")
    assert code == 0 and "suite score S: mean" in text and "conflicts off" in text


def test_the_allocation_policy_is_a_setting_of_run_and_evaluate(capsys):
    code, a, _ = run(capsys, "evaluate", "--suite", "paper50", "--trials", "2", "--allocator", "greedy", "--json")
    assert code == 0
    g = json.loads(a)
    _, b, _ = run(capsys, "evaluate", "--suite", "paper50", "--trials", "2", "--json")
    i = json.loads(b)
    assert g["allocator"] == "greedy" and i["allocator"] == "immune" and g["scores"] != i["scores"]
    code, a, _ = run(capsys, "run", "paper50-03", "--allocator", "greedy", "--json")
    r = json.loads(a)
    assert code == 0 and r["allocator"] == "greedy" and r["counters"]["bids"] == 0


def test_run_writes_a_trace(tmp_path, capsys):
    out = tmp_path / "cart.jsonl"
    code, text, _ = run(capsys, "run", "cart", "--trace", str(out))
    assert code == 0 and "trace written" in text
    lines = [json.loads(line) for line in out.read_text().splitlines()]
    head, steps = lines[0], lines[1:]
    assert head["type"] == "header" and head["scenario"] == "cart"
    assert len(steps) == head["steps"] + 1 and steps[-1]["step"] == head["steps"]
    kinds = {e["event"] for s in steps for e in s["events"]}
    assert {"found", "deliver", "priority"} <= kinds
    # what the robots know: each obstacle a map learnt once at most, and beliefs that name a robot and a part
    learnt = [(x["map"], x["obstacle"]) for s in steps for x in s["learnt"]]
    assert len(learnt) == len(set(learnt)) and {m for m, _ in learnt} <= set(head["state_steps"]) | {"team"}
    beliefs = [b for s in steps for b in s["beliefs"]]
    assert beliefs and {b["belief"] for b in beliefs} >= {"target"}
    assert all((b["at"] is None) == (b["belief"] not in ("in mind", "target")) for b in beliefs)


def test_scenario_commands(tmp_path, capsys):
    assert run(capsys, "scenarios", "list")[1].count("paper50-") == 50
    code, text, _ = run(capsys, "scenarios", "export", "smoke", "--out", str(tmp_path / "smoke"))
    assert code == 0 and len(list((tmp_path / "smoke").glob("*.yaml"))) == 4
    code, text, _ = run(capsys, "scenarios", "validate", str(tmp_path / "smoke"))
    assert code == 0 and text.count("ok:") == 4
    code, _, _ = run(capsys, "scenarios", "generate", "--count", "3", "--seed", "9", "--out", str(tmp_path / "gen"))
    assert code == 0 and len(list((tmp_path / "gen").glob("gen-9-*.yaml"))) == 3
    code, text, _ = run(capsys, "scenarios", "show", "cart")
    assert code == 0 and "wheel-1" in text
    code, text, _ = run(capsys, "scenarios", "schema")
    assert json.loads(text)["title"] == "rescuebots scenario"


@pytest.mark.parametrize(
    "argv, expect",
    [
        (["run", "nope"], "nope: no such scenario"),
        (["run", "cart", "--weights", "nope"], "unknown weight set"),
        (["evaluate", "--suite", "nope"], "nope: unknown suite"),
        (["evaluate", "--suite", "smoke", "--trials", "0"], "--trials"),
        (["evaluate", "--suite", "smoke", "--allocator", "market"], "--allocator: unknown allocation policy 'market'; choose one of immune, greedy, auction, oracle, cbba, greedy-claim"),
        (["run", "cart", "--allocator", "hungarian"], "--allocator: unknown allocation policy"),
        (["scenarios", "generate", "--count", "-1", "--out", "x"], "--count"),
        (["no-such-command"], "No such command"),
    ],
)
def test_bad_input_gives_one_line_and_exit_code_2(capsys, argv, expect):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert err.count("\n") == 1 and expect in err and "Traceback" not in err


def test_invalid_scenario_file_is_reported(tmp_path, capsys):
    f = tmp_path / "bad.yaml"
    f.write_text("name: x\ngoal: {position: [50, 50]}\nrobots: []\nparts: []\n")
    code, out, err = run(capsys, "scenarios", "validate", str(f))
    assert code == 2 and f"{f}: robots" in err


def test_the_installed_command_exits_2_without_a_traceback(tmp_path):
    p = subprocess.run([sys.executable, "-m", "rescuebots.cli.main", "run", str(tmp_path / "missing.yaml")], capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.strip().endswith("no such file; check the path") and "Traceback" not in p.stderr


def test_validate_refuses_two_files_of_one_folder_with_the_same_name(tmp_path, capsys):
    from rescuebots.cli.main import main as cli

    assert cli(["scenarios", "export", "smoke", "--out", str(tmp_path / "s")]) == 0
    (tmp_path / "s" / "copy.yaml").write_bytes((tmp_path / "s" / "smoke-00.yaml").read_bytes())
    capsys.readouterr()
    assert cli(["scenarios", "validate", str(tmp_path / "s")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "smoke-00" in err and "copy.yaml" in err and "distinct names" in err
    assert cli(["scenarios", "validate", str(tmp_path / "s" / "smoke-00.yaml"), str(tmp_path / "s" / "copy.yaml")]) == 0  # files, not a suite
