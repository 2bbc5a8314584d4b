"""Attacks on the output layer: random folder states beside a victim folder of the user's, and the
check that a writing command touched nothing but its own unedited output. Shared by the CI's
property-based test (``tests/reliability/test_output_layer.py``, Hypothesis) and the hand-run
fuzzer (``python -m reliability.fuzz_inputs --kinds outputs``).

A state is: where the output folder starts (``missing``, ``empty``, ``users``: one file of the
user's, ``earlier``: an earlier output of some kind), then up to a few mutations, each a tuple:
``("foreign", path, bytes)``, ``("edit", i, bytes)``, ``("delete", i)``, ``("link-file", i)``,
``("link-dir", name)``, ``("forge", how)`` (see :func:`forge`) or ``("nested", kind)``.
A forger is assumed not to know the content of the user's files: no forged marker lists a file
inside its folder with that file's exact hash (the hashes carry no secret; docs/reliability.md).
"""

from __future__ import annotations

import hashlib
import json
import os
import random
from pathlib import Path

from rescuebots.fileio import MARKER, write_folder

KINDS = ["report", "scenarios", "tables"]
NAMES = ["a.md", "b.csv", "fig/x.png", "fig/y.svg", "tables/t.csv", "notes.txt", "sub/deep/z.txt"]
FORGERIES = ["dotdot", "absolute", "through-link", "old-format", "bad-json", "not-ours", "wrong-hash", "dot", "kind"]


def snapshot(root: Path) -> dict[str, tuple[str, bytes | str]]:
    """Every entry under ``root``: files by content, links by target, folders by name."""
    out: dict[str, tuple[str, bytes | str]] = {}
    for dirpath, dirs, files in os.walk(root, followlinks=False):
        for name in dirs + files:
            p = Path(dirpath) / name
            rel = p.relative_to(root).as_posix()
            if p.is_symlink():
                out[rel] = ("link", os.readlink(p))
            elif p.is_dir():
                out[rel] = ("dir", "")
            else:
                out[rel] = ("file", p.read_bytes())
    return out


def fill_with(files: dict[str, bytes]):
    def fill(tmp: Path) -> None:
        for rel, data in files.items():
            (tmp / rel).parent.mkdir(parents=True, exist_ok=True)
            (tmp / rel).write_bytes(data)

    return fill


def sha(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def build(root: Path, start: str, kind: str, files: dict[str, bytes], mutations: list[tuple]) -> set[str]:
    """Make the world; return the output folder's files (relative to ``root``) that are ours, unedited."""
    victim = root / "v"
    (victim / "data").mkdir(parents=True)
    (victim / "thesis.tex").write_bytes(b"years of work")
    (victim / "data" / "raw.csv").write_bytes(b"1,2,3")
    out = root / "out"
    ours: set[str] = set()
    listed: list[str] = []
    if start == "empty":
        out.mkdir()
    elif start == "users":
        out.mkdir()
        (out / "mine.txt").write_bytes(b"mine")
    elif start == "earlier":
        write_folder(out, fill_with(files), kind=kind)
        listed = sorted(files)
        ours = {f"out/{rel}" for rel in listed}
    for m in mutations:
        if not out.exists():
            out.mkdir()
        what = m[0]
        if what == "foreign":
            p = out / m[1]
            if p.exists() or p.is_symlink() or any(q.is_symlink() or (q.exists() and not q.is_dir()) for q in p.parents):
                continue
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes(m[2] + b"user")
        elif what in ("edit", "delete", "link-file") and listed:
            rel = listed[m[1] % len(listed)]
            p = out / rel
            if not p.is_file() or p.is_symlink() or any(q.is_symlink() for q in p.parents):
                continue
            ours.discard(f"out/{rel}")
            if what == "edit":
                p.write_bytes(p.read_bytes() + m[2] + b"!")
            elif what == "delete":
                p.unlink()
            else:
                p.unlink()
                p.symlink_to(victim / "thesis.tex")
        elif what == "link-dir":
            p = out / m[1]
            if not p.exists() and not p.is_symlink():
                p.symlink_to(victim)
        elif what == "forge":
            forge(out, m[1], victim)
        elif what == "nested":
            sub = out / "nested"
            if not sub.exists() and not sub.is_symlink():
                write_folder(sub, fill_with({"n.txt": b"n"}), kind=m[1])
    return ours


def forge(out: Path, how: str, victim: Path) -> None:
    thesis = {"size": 13, "sha256": sha(b"years of work")}
    head = {"written_by": "rescuebots-output 0.1.0", "format": 2, "kind": "report"}
    data: object
    if how == "dotdot":
        data = head | {"files": [{"path": "../v/thesis.tex", **thesis}]}
    elif how == "absolute":
        data = head | {"files": [{"path": str(victim / "thesis.tex"), **thesis}]}
    elif how == "through-link":
        if not (out / "lnk").exists():
            (out / "lnk").symlink_to(victim)
        data = head | {"files": [{"path": "lnk/thesis.tex", **thesis}]}
    elif how == "old-format":
        data = {"written_by": "rescuebots-output 0.1.0", "kind": "report", "files": ["../v/thesis.tex", "mine.txt", "a.md"]}
    elif how == "bad-json":
        (out / MARKER).write_bytes(b'{"written_by": "rescuebots-output 0.1.0", "files": [')
        return
    elif how == "not-ours":
        data = {"written_by": "someone", "format": 2, "kind": "report", "files": []}
    elif how == "wrong-hash":
        data = head | {"files": [{"path": "a.md", "size": 4, "sha256": "1" * 64}, {"path": "mine.txt", "size": 4, "sha256": "2" * 64}]}
    elif how == "dot":
        data = head | {"files": [{"path": ".", "size": 0, "sha256": "0" * 64}, {"path": "./a.md", **thesis}]}
    else:  # kind: an otherwise valid marker of our own, relabelled
        m = out / MARKER
        if not m.is_file() or m.is_symlink():
            return
        try:
            data = json.loads(m.read_text()) | {"kind": "forged"}
        except ValueError:
            return
    if (out / MARKER).is_symlink() or (out / MARKER).is_dir():
        return
    (out / MARKER).write_text(json.dumps(data))


def check(root: Path, before: dict, ours: set[str], refused: bool) -> None:
    after = snapshot(root)
    leftovers = [rel for rel in after if ".rescuebots-part-" in rel]
    assert not leftovers, leftovers
    if refused:
        assert after == before, "a refused command changed something"
        return
    for rel, entry in before.items():
        if rel in ours or rel == f"out/{MARKER}" or (entry[0] == "dir" and rel.startswith("out/")):
            continue
        assert after.get(rel) == entry, f"{rel} was changed or removed"


def mutate_own(root: Path, listed: list[str], mutations: list[tuple]) -> set[str]:
    """Apply ``mutations`` to the command's own output; return the listed files they touched."""
    victim = root / "v"
    (victim / "data").mkdir(parents=True)
    (victim / "thesis.tex").write_bytes(b"years of work")
    out = root / "out"
    touched: set[str] = set()
    for m in mutations:
        if m[0] in ("edit", "delete", "link-file"):
            rel = listed[m[1] % len(listed)]
            p = out / rel
            if not p.is_file() or p.is_symlink():
                continue
            touched.add(f"out/{rel}")
            if m[0] == "edit":
                p.write_bytes(p.read_bytes() + m[2] + b"!")
            elif m[0] == "delete":
                p.unlink()
            else:
                p.unlink()
                p.symlink_to(victim / "thesis.tex")
        elif m[0] == "foreign":
            p = out / m[1]
            if p.exists() or p.is_symlink() or any(q.is_symlink() or (q.exists() and not q.is_dir()) for q in p.parents):
                continue
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes(m[2] + b"user")
        elif m[0] == "link-dir":
            p = out / m[1]
            if not p.exists() and not p.is_symlink():
                p.symlink_to(victim)
        elif m[0] == "forge":
            forge(out, m[1], victim)
        elif m[0] == "nested":
            sub = out / "nested"
            if not sub.exists() and not sub.is_symlink():
                write_folder(sub, fill_with({"n.txt": b"n"}), kind=m[1])
    return touched


def random_state(rng: random.Random) -> dict:
    """A random folder state and write, as the Hypothesis test draws them (for the hand-run fuzzer)."""
    def content() -> bytes:
        return bytes(rng.randrange(256) for _ in range(rng.randrange(41)))

    def mutation() -> tuple:
        what = rng.choice(["foreign", "edit", "delete", "link-file", "link-dir", "forge", "nested"])
        if what == "foreign":
            return (what, rng.choice(NAMES), content())
        if what == "edit":
            return (what, rng.randrange(10), content())
        if what in ("delete", "link-file"):
            return (what, rng.randrange(10))
        if what == "link-dir":
            return (what, rng.choice(["fig", "v", "sub"]))
        if what == "forge":
            return (what, rng.choice(FORGERIES))
        return (what, rng.choice(KINDS))

    return {"start": rng.choice(["missing", "empty", "users", "earlier"]), "kind": rng.choice(KINDS),
            "files": {rng.choice(NAMES): content() for _ in range(rng.randint(1, 5))},
            "mutations": [mutation() for _ in range(rng.randint(0, 4))], "new_kind": rng.choice(KINDS),
            "new": {rng.choice(NAMES): content() for _ in range(rng.randint(1, 4))}, "dot": rng.random() < 0.5}


def attack_write_folder(root: Path, start: str, kind: str, files: dict, mutations: list, new_kind: str, new: dict, dot: bool) -> bool:
    """Build the state under ``root``, write a folder of ``new_kind`` over it, and check the invariant
    (AssertionError when it fails). Returns whether the write was refused."""
    from rescuebots.errors import RescueError

    ours = build(root, start, kind, files, mutations)
    before = snapshot(root)
    here = os.getcwd()
    target: Path = root / "out"
    if dot and target.is_dir() and not target.is_symlink():
        os.chdir(target)
        target = Path(".")
    try:
        write_folder(target, fill_with(new), kind=new_kind)
        refused = False
    except RescueError as e:
        refused = True
        assert "\n" not in str(e)
    finally:
        os.chdir(here)
    check(root, before, ours, refused)
    if not refused:
        marker = json.loads((root / "out" / MARKER).read_text())
        assert marker["kind"] == new_kind and sorted(f["path"] for f in marker["files"]) == sorted(new)
        assert all((root / "out" / rel).read_bytes() == data for rel, data in new.items())
    else:  # a refusal is owed only to something foreign: an untouched earlier output of the same kind is always taken
        assert not (start == "earlier" and not mutations and kind == new_kind), "our own unedited output was refused"
    return refused
