"""The output layer under random folder states (Hypothesis): nothing but our own unedited files is touched.

Each example builds a fresh world: a victim folder of the user's beside the output folder, and an
output folder that is missing, empty, the user's, or an earlier output of some kind, then changed
as a user or a forger would (foreign files, edited, deleted or linked files, symbolic links out,
forged and stale markers, a nested output, ``.`` as the folder). A writing command then runs on
it. The invariant: every byte outside the command's own earlier, unedited files (and its marker)
is where it was, as it was; a refused command changed nothing at all, and no temporary file is
left. A forger is assumed not to know the content of the user's files: a marker that lists a file
inside its folder with that file's exact hash is taken as ours, by design (the hashes carry no
secret), and the tests never forge one.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rescuebots.cli.main import main
from rescuebots.errors import RescueError
from rescuebots.fileio import MARKER, atomic_write, signature
from reliability.output_attacks import FORGERIES, KINDS, NAMES as NAMES_LIST, attack_write_folder, build, check, mutate_own, snapshot

NAMES = st.sampled_from(NAMES_LIST)
CONTENT = st.binary(min_size=0, max_size=40)
EXAMPLES = int(os.environ.get("OUTPUT_LAYER_EXAMPLES", "300"))

MUTATIONS = st.one_of(
    st.tuples(st.just("foreign"), NAMES, CONTENT),
    st.tuples(st.just("edit"), st.integers(0, 9), CONTENT),
    st.tuples(st.just("delete"), st.integers(0, 9)),
    st.tuples(st.just("link-file"), st.integers(0, 9)),
    st.tuples(st.just("link-dir"), st.sampled_from(["fig", "v", "sub"])),
    st.tuples(st.just("forge"), st.sampled_from(FORGERIES)),
    st.tuples(st.just("nested"), st.sampled_from(KINDS)),
)


@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(start=st.sampled_from(["missing", "empty", "users", "earlier"]), kind=st.sampled_from(KINDS),
       files=st.dictionaries(NAMES, CONTENT, min_size=1, max_size=5), mutations=st.lists(MUTATIONS, max_size=4),
       new_kind=st.sampled_from(KINDS), new=st.dictionaries(NAMES, CONTENT, min_size=1, max_size=4), dot=st.booleans())
def test_write_folder_touches_nothing_but_its_own_unedited_output(start, kind, files, mutations, new_kind, new, dot):
    with tempfile.TemporaryDirectory() as d:
        attack_write_folder(Path(d), start, kind, files, mutations, new_kind, new, dot)


def trace_writer(t: Path) -> None:
    t.write_text(json.dumps({"type": "header", "written_by": signature()}) + "\n" + json.dumps({"type": "step", "step": 0}) + "\n")


def png_writer(t: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(1, 1))
    fig.savefig(t, format="png", metadata={"Software": signature()})
    plt.close(fig)


FILE_STATES = st.sampled_from(["missing", "ours", "ours-edited", "ours-appended", "mentions", "link", "folder", "users"])


@settings(max_examples=max(EXAMPLES // 3, 10), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(state=FILE_STATES, fmt=st.sampled_from(["trace", "png"]), at=st.floats(0, 1), byte=st.integers(0, 255))
def test_an_output_file_replaces_only_our_own_unedited_file(state, fmt, at, byte):
    writer = trace_writer if fmt == "trace" else png_writer
    with tempfile.TemporaryDirectory() as d:
        root = Path(d)
        (root / "v").mkdir()
        (root / "v" / "thesis.tex").write_bytes(b"years of work")
        f = root / "out.bin"
        mine = False
        if state.startswith("ours"):
            atomic_write(f, writer, option="--out")
            data = bytearray(f.read_bytes())
            if state == "ours-edited":
                i = min(int(at * len(data)), len(data) - 1)
                data[i] = byte if data[i] != byte else (byte + 1) % 256
            elif state == "ours-appended":
                data += bytes([byte])
            f.write_bytes(bytes(data))
            mine = state == "ours"
        elif state == "mentions":
            atomic_write(root / "seal.tmp", writer, option="--out")
            f.write_bytes(b"my notes: " + (root / "seal.tmp").read_bytes())
            (root / "seal.tmp").unlink()
        elif state == "link":
            f.symlink_to(root / "v" / "thesis.tex")
        elif state == "folder":
            f.mkdir()
        elif state == "users":
            f.write_bytes(b"the user's")
        before = snapshot(root)
        try:
            atomic_write(f, writer, option="--out")
            refused = False
        except RescueError:
            refused = True
        assert refused == (state not in ("missing", "ours")), state
        check(root, before, {"out.bin"} if mine else set(), refused)


COMMANDS = {
    "scenarios export": (["scenarios", "export", "smoke", "--out"], "scenarios", 10),
    "scenarios generate": (["scenarios", "generate", "--count", "1", "--seed", "2", "--small", "--out"], "scenarios", 10),
    "runs export": (["runs", "export", "--store", "STORE", "--out"], "tables", 10),
    "report": (["report", "--store", "STORE", "--out"], "report", 75),  # a report draws its figures: about 5 s each
}


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    """A finished tiny reproduction (the report's and the export's input; only read)."""
    d = tmp_path_factory.mktemp("store")
    (d / "tiny.yaml").write_text("base: quick\nregime: extended\ntest_suites: []\ndecisions: 0\nga_runs: 1\npopulation: 4\n"
                                 "max_generations: 2\nfinal_trials: 4\nchunk_trials: 4\n")
    assert main(["reproduce", "--preset", str(d / "tiny.yaml"), "--out", str(d / "report"), "--store", str(d / "s.db")]) == 0
    return d / "s.db"


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_a_writing_command_touches_nothing_but_its_own_unedited_output(store, name):
    argv, own_kind, share = COMMANDS[name]
    argv = [str(store) if a == "STORE" else a for a in argv]

    @settings(max_examples=max(EXAMPLES // share, 3), deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(start=st.sampled_from(["missing", "empty", "users", "earlier", "own"]), kind=st.sampled_from(KINDS),
           files=st.dictionaries(NAMES, CONTENT, min_size=1, max_size=3), mutations=st.lists(MUTATIONS, max_size=3))
    def run(start, kind, files, mutations):
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            if start == "own":  # the command's own earlier output, then changed (or not) as a user would
                assert main([*argv, str(root / "out")]) == 0
                listed = sorted(p.relative_to(root / "out").as_posix() for p in (root / "out").rglob("*") if p.is_file() and p.name != MARKER)
                ours = {f"out/{rel}" for rel in listed}
                ours -= mutate_own(root, listed, mutations)
            else:
                ours = build(root, start, kind, files, mutations)
            before = snapshot(root)
            with _quiet() as err:
                code = main([*argv, str(root / "out")])
            assert code in (0, 2) and "Traceback" not in err.getvalue()
            assert code == 0 or err.getvalue().count("\n") == 1, err.getvalue()
            check(root, before, ours, code == 2)
            if start == "own" and not mutations:
                assert code == 0, "the command refused its own unedited output"

    run()


class _quiet:
    """Capture what the command writes to standard error (and drop its standard output)."""

    def __enter__(self):
        import contextlib
        import io

        self.err = io.StringIO()
        self._stack = contextlib.ExitStack()
        self._stack.enter_context(contextlib.redirect_stderr(self.err))
        self._stack.enter_context(contextlib.redirect_stdout(io.StringIO()))
        return self.err

    def __exit__(self, *exc):
        self._stack.close()
        return False
