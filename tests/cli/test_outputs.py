"""Every command that writes files leaves a user's files alone and replaces its own earlier output."""

from __future__ import annotations

import hashlib
import shutil

import pytest

from rescuebots.cli.main import main

TINY_PRESET = "base: quick\nga_runs: 1\npopulation: 4\nmax_generations: 2\nfinal_trials: 4\nchunk_trials: 4\n"


def digest(folder):
    return {p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    """A finished tiny reproduction, shared by the module's tests (they only read it)."""
    d = tmp_path_factory.mktemp("store")
    preset = d / "tiny.yaml"
    preset.write_text(TINY_PRESET)
    assert main(["reproduce", "--preset", str(preset), "--out", str(d / "report"), "--store", str(d / "s.db")]) == 0
    return d / "s.db"


def folder_commands(store, out):
    return {
        "report": ["report", "--store", str(store), "--out", str(out)],
        "reproduce": ["reproduce", "--preset", str(store.parent / "tiny.yaml"), "--store", str(out.parent / "other.db"), "--out", str(out)],
        "runs export": ["runs", "export", "--store", str(store), "--out", str(out)],
        "scenarios export": ["scenarios", "export", "smoke", "--out", str(out)],
        "scenarios generate": ["scenarios", "generate", "--count", "2", "--seed", "3", "--small", "--out", str(out)],
    }


FOLDER_COMMANDS = ["report", "reproduce", "runs export", "scenarios export", "scenarios generate"]


@pytest.mark.parametrize("name", FOLDER_COMMANDS)
def test_a_foreign_file_in_the_output_folder_survives(store, tmp_path, capsys, name):
    out = tmp_path / "out"
    out.mkdir()
    (out / "thesis.tex").write_text("years of work")
    (out / "data").mkdir()
    (out / "data" / "raw.csv").write_text("1,2,3")
    before = digest(out)
    assert main(folder_commands(store, out)[name]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "did not write there" in err and "Traceback" not in err
    assert digest(out) == before
    assert not (out.parent / "other.db").exists(), "a refused reproduce must not start"


@pytest.mark.parametrize("name", FOLDER_COMMANDS)
def test_the_commands_own_earlier_output_is_replaced(store, tmp_path, capsys, name):
    out = tmp_path / "out"
    assert main(folder_commands(store, out)[name]) == 0
    first = digest(out)
    assert ".rescuebots-output" in first
    assert main(folder_commands(store, out)[name]) == 0
    assert set(digest(out)) == set(first)
    (out / "mine.txt").write_text("added by the user")
    assert main(folder_commands(store, out)[name]) == 2
    assert (out / "mine.txt").read_text() == "added by the user"


def test_out_dot_in_a_working_folder_with_files_deletes_nothing(store, tmp_path, monkeypatch, capsys):
    work = tmp_path / "work"
    work.mkdir()
    (work / "keep.txt").write_text("x")
    monkeypatch.chdir(work)
    assert main(["report", "--store", str(store), "--out", "."]) == 2
    assert main(["scenarios", "export", "smoke", "--out", "."]) == 2
    assert [p.name for p in work.iterdir()] == ["keep.txt"]


FILE_COMMANDS = {
    "replay gif": (["replay", "cart", "--out"], "x.gif"),
    "replay html": (["replay", "cart", "--out"], "x.html"),
    "run trace": (["run", "cart", "--trace"], "x.jsonl"),
    "run timeline": (["run", "cart", "--timeline"], "x.png"),
    "schema": (["scenarios", "schema", "--out"], "x.json"),
}
if shutil.which("ffmpeg"):
    FILE_COMMANDS["replay mp4"] = (["replay", "cart", "--out"], "x.mp4")


@pytest.mark.parametrize("name", sorted(FILE_COMMANDS))
def test_a_foreign_output_file_survives_and_our_own_is_replaced(tmp_path, capsys, name):
    argv, fname = FILE_COMMANDS[name]
    user = tmp_path / fname
    user.write_bytes(b"the user's own file")
    assert main([*argv, str(user)]) == 2
    err = capsys.readouterr().err
    assert "was not written by rescuebots" in err and err.count("\n") == 1
    assert user.read_bytes() == b"the user's own file"
    ours = tmp_path / ("ours-" + fname)
    assert main([*argv, str(ours)]) == 0
    first = ours.read_bytes()
    assert main([*argv, str(ours)]) == 0, capsys.readouterr().err  # our own file: replaced
    assert ours.read_bytes()[:16] == first[:16]
    assert not [p for p in tmp_path.iterdir() if ".part" in p.name]
