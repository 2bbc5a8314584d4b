"""Output files and folders: a user's files are never deleted or overwritten; ours are replaced whole."""

from __future__ import annotations

import hashlib
import json
import os
import stat

import pytest

from rescuebots.errors import RescueError
from rescuebots.fileio import (MARKER, MARKER_FORMAT, PLACEHOLDER, atomic_write, check_output_file, check_output_folder, signature,
                              write_folder, written_by_us)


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
    assert [f["path"] for f in marker["files"]] == ["a.md", "sub/b.csv"] and marker["kind"] == "report"
    assert marker["files"][0] == {"path": "a.md", "size": 4, "sha256": hashlib.sha256(b"a.md").hexdigest()}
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


def test_files_are_overwritten_only_when_they_carry_our_seal(tmp_path):
    f = tmp_path / "x.json"
    f.write_text('{"mine": true}')
    with pytest.raises(RescueError, match="not written by rescuebots"):
        atomic_write(f, lambda t: t.write_text(signature()), option="--out")
    assert f.read_text() == '{"mine": true}'
    g = tmp_path / "y.json"
    atomic_write(g, lambda t: t.write_text(json.dumps({"$comment": f"written by {signature()}"}, indent=2)), option="--out")
    assert written_by_us(g) and PLACEHOLDER not in g.read_text()
    atomic_write(g, lambda t: t.write_text(json.dumps({"$comment": f"written by {signature()}", "v": 2}, indent=2)), option="--out")
    assert '"v": 2' in g.read_text()
    check_output_file(tmp_path / "new.gif")
    with pytest.raises(RescueError, match="is a folder"):
        check_output_file(tmp_path)


def test_a_writer_that_puts_no_seal_where_its_format_wants_one_fails_and_leaves_nothing(tmp_path):
    with pytest.raises(ValueError, match="no unfilled seal"):
        atomic_write(tmp_path / "x.json", lambda t: t.write_text(f'{{"v": 1, "$comment": "{signature()}"}}'), option="--out")
    assert list(tmp_path.iterdir()) == []


def sealed_copy(tmp_path):
    g = tmp_path / "ours.jsonl"
    atomic_write(g, lambda t: t.write_text(json.dumps({"type": "header", "written_by": signature()}) + "\n{}\n"), option="--trace")
    return g


def test_a_file_that_only_mentions_the_signature_is_the_users(tmp_path):
    ours = sealed_copy(tmp_path).read_text()
    for i, text in enumerate([f"# notes\nwe use {ours}\n", "x" * 10 + ours, ours.replace('"type": "header", ', "")]):
        f = tmp_path / f"notes{i}.jsonl"
        f.write_text(text)
        assert not written_by_us(f), text[:60]
        with pytest.raises(RescueError, match="not written by rescuebots"):
            atomic_write(f, lambda t: t.write_text(json.dumps({"type": "header", "written_by": signature()})), option="--trace")
        assert f.read_text() == text


def test_one_of_our_files_edited_by_one_byte_is_the_users(tmp_path):
    g = sealed_copy(tmp_path)
    data = bytearray(g.read_bytes())
    assert written_by_us(g)
    for at in (len(data) - 2, 3, data.index(b"sha256:") + 7):
        edited = bytearray(data)
        edited[at] = ord("1") if edited[at] != ord("1") else ord("2")
        g.write_bytes(bytes(edited))
        assert not written_by_us(g), at
    g.write_bytes(bytes(data) + b"\n")
    assert not written_by_us(g)


def forge(folder, files, kind="report", fmt=MARKER_FORMAT):
    entries = [f if isinstance(f, dict) else {"path": f, "size": 0, "sha256": "0" * 64} for f in files]
    folder.mkdir(exist_ok=True)
    (folder / MARKER).write_text(json.dumps({"written_by": "rescuebots-output 0.1.0", "format": fmt, "kind": kind, "files": entries}))


def listing(path, data):
    return {"path": path, "size": len(data), "sha256": hashlib.sha256(data).hexdigest()}


@pytest.mark.parametrize("how", ["dotdot", "absolute", "through-a-link", "old-format", "dot", "backslash"])
def test_a_marker_naming_files_outside_its_folder_deletes_nothing(tmp_path, how):
    victim = tmp_path / "v"
    victim.mkdir()
    thesis = victim / "thesis.tex"
    thesis.write_bytes(b"years of work")
    out = tmp_path / "dl"
    out.mkdir()
    if how == "through-a-link":
        (out / "v").symlink_to(victim)
    paths = {"dotdot": ["../v/thesis.tex"], "absolute": [str(thesis)], "through-a-link": ["v/thesis.tex"], "dot": ["./x", "."],
             "backslash": ["..\\v\\thesis.tex"], "old-format": ["../v/thesis.tex"]}[how]
    if how == "old-format":
        (out / MARKER).write_text(json.dumps({"written_by": "rescuebots-output 0.1.0", "kind": "report", "files": paths}))
    else:
        forge(out, [listing(p, b"years of work") for p in paths])
    with pytest.raises(RescueError, match="nothing was changed"):
        write_folder(out, fill_with(["a.md"]), kind="report")
    assert thesis.read_bytes() == b"years of work"
    assert not (out / "a.md").exists()


def test_a_users_edit_inside_an_earlier_output_is_refused_and_kept(tmp_path):
    out = tmp_path / "mysuite"
    write_folder(out, fill_with(["a.yaml", "b.yaml"]), kind="report")
    (out / "a.yaml").write_text("my edit")
    with pytest.raises(RescueError, match="changed since rescuebots wrote it.*a.yaml"):
        write_folder(out, fill_with(["c.md"]), kind="report")
    assert (out / "a.yaml").read_text() == "my edit" and (out / "b.yaml").exists()


def test_an_output_of_another_kind_is_refused(tmp_path):
    out = tmp_path / "mysuite"
    write_folder(out, fill_with(["a.yaml"]), kind="scenarios")
    with pytest.raises(RescueError, match="another kind.*'scenarios', not 'report'"):
        write_folder(out, fill_with(["c.md"]), kind="report")
    assert (out / "a.yaml").read_text() == "a.yaml"


def test_a_listed_file_replaced_by_a_link_is_refused_and_its_target_kept(tmp_path):
    out = tmp_path / "r"
    write_folder(out, fill_with(["a.md"]), kind="report")
    target = tmp_path / "precious"
    target.write_text("a.md")  # the same bytes as the listed file
    (out / "a.md").unlink()
    (out / "a.md").symlink_to(target)
    with pytest.raises(RescueError, match="did not write there.*a.md"):
        write_folder(out, fill_with(["b.md"]), kind="report")
    assert target.read_text() == "a.md" and (out / "a.md").is_symlink()


def test_a_long_output_name_fits(tmp_path):
    out = tmp_path / ("r" * 250)
    write_folder(out, fill_with(["a.md"]), kind="report")
    write_folder(out, fill_with(["b.md"]), kind="report")
    assert sorted(p.name for p in out.iterdir()) == [MARKER, "b.md"]
    f = tmp_path / ("t" * 249 + ".jsonl")
    for _ in range(2):
        atomic_write(f, lambda t: t.write_text(json.dumps({"type": "header", "written_by": signature()})), option="--trace")
    assert written_by_us(f)
