"""Every command that writes files leaves a user's files alone and replaces its own earlier output."""

from __future__ import annotations

import hashlib
import json
import shutil

import pytest

from rescuebots.cli.main import main
from tests.helpers import TINY_PRESET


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
    "study schema": (["schema", "study", "--out"], "x.json"),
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


# ---- attacks on the output layer itself -----------------------------------------------------------
def test_a_forged_marker_naming_a_file_outside_its_folder_deletes_nothing(store, tmp_path, capsys):
    victim = tmp_path / "v"
    victim.mkdir()
    (victim / "thesis.tex").write_text("years of work")
    dl = tmp_path / "dl"
    dl.mkdir()
    for files in (["../v/thesis.tex"], [str(victim / "thesis.tex")]):
        (dl / ".rescuebots-output").write_text(json.dumps({"written_by": "rescuebots-output 0.1.0", "kind": "report", "files": files}))
        assert main(["report", "--store", str(store), "--out", str(dl)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "nothing was changed" in err
        assert (victim / "thesis.tex").read_text() == "years of work"


def test_a_file_that_mentions_the_signature_is_not_overwritten(tmp_path, capsys):
    trace = tmp_path / "t.jsonl"
    assert main(["run", "cart", "--trace", str(trace)]) == 0
    header = trace.read_text().splitlines()[0]
    notes = tmp_path / "notes.md"
    notes.write_text(f"# my notes\nThe header reads {header}\n")
    edited = tmp_path / "edited.jsonl"
    edited.write_text(trace.read_text().replace('"step": 3,', '"step": 3 ,', 1))
    for user in (notes, edited):
        before = user.read_bytes()
        for argv in (["run", "cart", "--trace", str(user)], ["replay", "cart", "--out", str(user.with_suffix(".html"))]):
            if argv[0] == "replay":
                user.with_suffix(".html").write_text(f"<!-- {header} -->")
            assert main(argv) == 2
            assert "not written by rescuebots, or was changed since" in capsys.readouterr().err
        assert user.read_bytes() == before


def test_a_users_edit_inside_exported_scenarios_survives_a_report(store, tmp_path, capsys):
    mysuite = tmp_path / "mysuite"
    assert main(["scenarios", "export", "smoke", "--out", str(mysuite)]) == 0
    edited = sorted(mysuite.glob("*.yaml"))[0]
    edited.write_text(edited.read_text() + "# my change\n")
    before = digest(mysuite)
    assert main(["report", "--store", str(store), "--out", str(mysuite)]) == 2
    assert "changed since rescuebots wrote it" in capsys.readouterr().err
    edited.write_text(edited.read_text().replace("# my change\n", ""))
    assert main(["report", "--store", str(store), "--out", str(mysuite)]) == 2  # unedited, but of another kind
    assert "another kind" in capsys.readouterr().err
    assert main(["scenarios", "export", "smoke", "--out", str(mysuite)]) == 0  # its own kind: replaced
    assert set(digest(mysuite)) == set(before)


TINY_COMPARE = "base: compare-quick\nsuite: smoke\ntrials: 2\nchunk_trials: 2\nlosses: [0]\nranges: [null]\n"
TINY_LANDSCAPE = "base: landscape-quick\ndirections: 4\nconfirm: 1\nslice: 2\ntrials: 1\nconfirm_trials: 1\nslice_trials: 1\n"
TINY_OPTIMIZERS = "base: optimizers-quick\noptimizers: [ga, random]\nruns: 2\nmax_generations: 1\n"
TINY_STUDY = "name: tiny\nbase:\n  generate: {seed: 5, count: 1, parts: [3, 3]}\n  team: {size: 3}\nfactors:\n  team.size: [2, 3]\ntrials: 1\nchunk_trials: 1\n"


def dot_commands(store, d):
    (d / "c.yaml").write_text(TINY_COMPARE)
    (d / "s.yaml").write_text(TINY_STUDY)
    (d / "l.yaml").write_text(TINY_LANDSCAPE)
    (d / "o.yaml").write_text(TINY_OPTIMIZERS)
    return {
        "report": ["report", "--store", str(store), "--out", "."],
        "reproduce": ["reproduce", "--preset", str(store.parent / "tiny.yaml"), "--store", str(d / "r.db"), "--out", "."],
        "compare": ["compare", "--preset", str(d / "c.yaml"), "--out", "."],
        "study": ["study", str(d / "s.yaml"), "--store", str(d / "st.db"), "--out", "."],
        "landscape": ["landscape", "--preset", str(d / "l.yaml"), "--store", str(d / "l.db"), "--out", "."],
        "optimizers": ["optimizers", "--preset", str(d / "o.yaml"), "--store", str(d / "o.db"), "--out", "."],
        "runs export": ["runs", "export", "--store", str(store), "--out", "."],
        "scenarios export": ["scenarios", "export", "smoke", "--out", "."],
        "scenarios generate": ["scenarios", "generate", "--count", "1", "--seed", "3", "--small", "--out", "."],
    }


KIND = {"report": "report", "reproduce": "report", "compare": "report", "study": "report", "landscape": "report", "optimizers": "report", "runs export": "tables",
        "scenarios export": "scenarios", "scenarios generate": "scenarios"}


@pytest.mark.parametrize("name", sorted(KIND))
def test_out_dot_works_in_an_empty_working_folder_and_in_its_own_earlier_output(store, tmp_path, monkeypatch, capsys, name):
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    argv = dot_commands(store, tmp_path)[name]
    assert main(argv) == 0, capsys.readouterr().err
    first = digest(work)
    assert json.loads((work / ".rescuebots-output").read_text())["kind"] == KIND[name]
    assert main([*argv, "--resume"] if name in ("reproduce", "compare", "study", "landscape", "optimizers") else argv) == 0, capsys.readouterr().err
    assert set(digest(work)) == set(first)
    assert not [p for p in tmp_path.rglob(".rescuebots-part-*")], "a temporary file or folder was left"
    other = next(n for n in sorted(KIND) if KIND[n] != KIND[name])
    before = digest(work)
    assert main(dot_commands(store, tmp_path)[other]) == 2  # an output of another kind
    assert "another kind" in capsys.readouterr().err and digest(work) == before
    (work / "keep.txt").write_text("mine")
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "keep.txt" in err and "Traceback" not in err
    assert digest(work) == before | {"keep.txt": hashlib.sha256(b"mine").hexdigest()}


def test_an_output_name_of_253_characters_works_with_its_default_store(store, tmp_path, capsys):
    out = tmp_path / ("r" * 253)
    assert main(["reproduce", "--preset", str(store.parent / "tiny.yaml"), "--out", str(out)]) == 0, capsys.readouterr().err
    assert (out / "report.md").is_file() and (tmp_path / ("r" * 244 + ".db")).is_file()
    assert main(["report", "--store", str(tmp_path / ("r" * 244 + ".db")), "--out", str(out)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([out.name, "r" * 244 + ".db"])
