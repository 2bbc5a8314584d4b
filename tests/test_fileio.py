"""Output files and folders: a user's files are never deleted or overwritten; ours are replaced whole."""

from __future__ import annotations

import json
import os
import stat

import pytest

from rescuebots.errors import RescueError
from rescuebots.fileio import MARKER, atomic_write, check_output_file, check_output_folder, signature, write_folder


def fill_with(names):
    def fill(tmp):
        for n in names:
            (tmp / n).parent.mkdir(parents=True, exist_ok=True)
            (tmp / n).write_text(n)

    return fill


def test_a_new_folder_gets_the_files_a_marker_listing_them_and_normal_permissions(tmp_path):
    out = tmp_path / "r"
    old = os.umask(0o022)
    try:
        write_folder(out, fill_with(["a.md", "sub/b.csv"]), kind="report")
    finally:
        os.umask(old)
    assert sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()) == [MARKER, "a.md", "sub/b.csv"]
    marker = json.loads((out / MARKER).read_text())
    assert marker["files"] == ["a.md", "sub/b.csv"] and marker["kind"] == "report"
    assert stat.S_IMODE(out.stat().st_mode) == 0o755
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")], "a temporary folder was left behind"


def test_an_earlier_output_is_replaced_and_only_its_listed_files_go(tmp_path):
    out = tmp_path / "r"
    write_folder(out, fill_with(["a.md", "old.csv"]), kind="report")
    write_folder(out, fill_with(["a.md", "new.csv"]), kind="report")
    assert sorted(p.name for p in out.iterdir()) == sorted([MARKER, "a.md", "new.csv"])
    assert not [p for p in tmp_path.iterdir() if p != out], "the old output was left aside"


@pytest.mark.parametrize("where", ["top", "nested"])
def test_a_foreign_file_in_the_folder_is_refused_and_everything_stays(tmp_path, where):
    out = tmp_path / "r"
    write_folder(out, fill_with(["a.md", "sub/b.csv"]), kind="report")
    mine = out / ("notes.txt" if where == "top" else "sub/notes.txt")
    mine.write_text("my work")
    before = sorted(p.relative_to(out).as_posix() for p in out.rglob("*"))
    with pytest.raises(RescueError, match="did not write there"):
        write_folder(out, fill_with(["a.md"]), kind="report")
    assert mine.read_text() == "my work"
    assert sorted(p.relative_to(out).as_posix() for p in out.rglob("*")) == before


def test_a_folder_without_a_marker_is_refused_even_with_one_file(tmp_path):
    (tmp_path / "thesis.tex").write_text("x")
    with pytest.raises(RescueError, match="thesis.tex"):
        check_output_folder(tmp_path)
    with pytest.raises(RescueError):
        write_folder(tmp_path, fill_with(["a.md"]), kind="report")
    assert [p.name for p in tmp_path.iterdir()] == ["thesis.tex"]


def test_a_forged_marker_does_not_make_a_folder_ours(tmp_path):
    (tmp_path / MARKER).write_text(json.dumps({"written_by": "someone else", "files": ["data.csv"]}))
    (tmp_path / "data.csv").write_text("precious")
    with pytest.raises(RescueError):
        write_folder(tmp_path, fill_with(["a.md"]), kind="report")
    assert (tmp_path / "data.csv").read_text() == "precious"


def test_the_working_folder_holding_an_earlier_output_is_refilled_in_place(tmp_path, monkeypatch):
    out = tmp_path / "here"
    write_folder(out, fill_with(["a.md", "old.csv"]), kind="report")
    monkeypatch.chdir(out)
    write_folder(out, fill_with(["a.md", "new.csv"]), kind="report")
    assert os.getcwd() == str(out) and sorted(p.name for p in out.iterdir()) == sorted([MARKER, "a.md", "new.csv"])


def test_an_empty_existing_folder_is_used(tmp_path):
    out = tmp_path / "empty"
    out.mkdir()
    write_folder(out, fill_with(["a.md"]), kind="report")
    assert (out / "a.md").read_text() == "a.md"


def test_a_failing_writer_leaves_the_earlier_output_whole(tmp_path):
    out = tmp_path / "r"
    write_folder(out, fill_with(["a.md"]), kind="report")

    def broken(tmp):
        (tmp / "half.md").write_text("x")
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError):
        write_folder(out, broken, kind="report")
    assert sorted(p.name for p in out.iterdir()) == sorted([MARKER, "a.md"])
    assert [p.name for p in tmp_path.iterdir()] == ["r"]


def test_files_are_overwritten_only_when_they_carry_our_signature(tmp_path):
    f = tmp_path / "x.json"
    f.write_text('{"mine": true}')
    with pytest.raises(RescueError, match="not written by rescuebots"):
        atomic_write(f, lambda t: t.write_text(signature()), option="--out")
    assert f.read_text() == '{"mine": true}'
    g = tmp_path / "y.json"
    atomic_write(g, lambda t: t.write_text(f'{{"$comment": "{signature()}"}}'), option="--out")
    atomic_write(g, lambda t: t.write_text(f'{{"$comment": "{signature()}", "v": 2}}'), option="--out")
    assert '"v": 2' in g.read_text()
    check_output_file(tmp_path / "new.gif")
    with pytest.raises(RescueError, match="is a folder"):
        check_output_file(tmp_path)
