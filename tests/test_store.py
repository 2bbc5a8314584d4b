"""The store: read-only opening, files that are not stores, one writer at a time, a self-contained file."""

from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from rescuebots.cli.main import main
from rescuebots.errors import RescueError
from rescuebots.store import Store

OPT = ["optimize", "--suite", "smoke", "--population", "4", "--max-generations", "2", "--optimizer", "random"]


def fingerprint(path):
    return hashlib.sha256(path.read_bytes()).hexdigest(), path.stat().st_mtime_ns


@pytest.fixture(scope="module")
def db(tmp_path_factory):
    d = tmp_path_factory.mktemp("st")
    assert main([*OPT, "--store", str(d / "s.db")]) == 0
    return d / "s.db"


def test_a_closed_store_is_one_self_contained_file(db):
    assert not db.with_name(db.name + "-wal").exists() and not db.with_name(db.name + "-shm").exists()


def test_reading_commands_never_change_the_store(db, tmp_path, capsys):
    before = fingerprint(db)
    assert main(["runs", "list", "--store", str(db)]) == 0
    assert main(["runs", "show", "1", "--store", str(db)]) == 0
    assert main(["runs", "export", "--store", str(db), "--out", str(tmp_path / "csv")]) == 0
    assert fingerprint(db) == before
    assert sorted(p.name for p in db.parent.iterdir()) == ["s.db"]


@pytest.mark.parametrize("content", [b"", b"not a database at all", b"SQLite format 3\x00" + b"\x00" * 200])
def test_files_that_are_not_stores_are_never_written(tmp_path, capsys, content):
    f = tmp_path / "x.db"
    f.write_bytes(content)
    for argv in (["runs", "list", "--store", str(f)], [*OPT, "--store", str(f)],
                 ["report", "--store", str(f), "--out", str(tmp_path / "r")]):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "Traceback" not in err
    assert f.read_bytes() == content
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.db"]


def test_a_second_writer_stops_with_a_line_naming_the_first(tmp_path, capsys):
    db = tmp_path / "s.db"
    holder = subprocess.Popen([sys.executable, "-c", "import sys, time; from rescuebots.store import Store; "
                               f"s = Store({str(db)!r}, command='rescuebots optimize (the first)'); print('ready', flush=True); time.sleep(60)"],
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "ready"
        t0 = time.perf_counter()
        assert main([*OPT, "--store", str(db)]) == 2
        err = capsys.readouterr().err
        assert time.perf_counter() - t0 < 20
        assert f"process {holder.pid}" in err and "the first" in err and "being written by" in err
        assert err.count("\n") == 1 and "locked" not in err
        # a reader is not blocked by the writer
        assert main(["runs", "list", "--store", str(db)]) == 0
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
    # the lock dies with its process: the store is writable again at once
    assert main([*OPT, "--store", str(db)]) == 0


def test_the_store_api_refuses_writes_when_read_only(db):
    with Store(db, readonly=True) as st:
        assert st.runs()
        with pytest.raises(RescueError, match="reading only"):
            st.add_experiment("k", "optimize", {})


@pytest.fixture
def ro_disk(tmpfs):
    return tmpfs("8m", "media", "reading a store on read-only media is")


def _has_evaluations(path) -> bool:
    """Whether the store at ``path`` (being written by another process) holds a committed evaluation."""
    import sqlite3

    if not path.with_name(path.name + "-wal").exists():
        return False
    try:
        con = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=1)
        try:
            return con.execute("SELECT COUNT(*) FROM chunks").fetchone()[0] > 0
        finally:
            con.close()
    except sqlite3.Error:
        return False


def test_reading_a_store_on_read_only_media_works(db, ro_disk, tmp_path, capsys):
    from tests.helpers import TINY_PRESET

    preset = tmp_path / "tiny.yaml"
    preset.write_text(TINY_PRESET)
    assert main(["reproduce", "--preset", str(preset), "--out", str(tmp_path / "report"), "--store", str(ro_disk / "r.db")]) == 0
    # and a store whose writer was killed (its write-ahead log still beside it): a reproduction
    # whose evaluations would run for hours, killed once it has committed some of them
    long = tmp_path / "long.yaml"
    long.write_text("base: quick\nregime: extended\ntest_suites: []\ndecisions: 0\nga_runs: 1\npopulation: 4\nmax_generations: 2\n"
                    "final_trials: 1000000\nchunk_trials: 20\n")
    killed = ro_disk / "killed.db"
    proc = subprocess.Popen([sys.executable, "-m", "rescuebots.cli.main", "reproduce", "--preset", str(long), "--store", str(killed),
                             "--out", str(tmp_path / "never")], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    while time.time() < deadline and proc.poll() is None and not _has_evaluations(killed):
        time.sleep(0.1)  # until the writer has committed some of its evaluations (not only opened the store)
    time.sleep(1.0)
    assert proc.poll() is None, "the long reproduction ended before it could be killed"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert killed.with_name("killed.db-wal").exists(), "the killed writer left no log: the case is not tested"
    subprocess.run(["mount", "-o", "remount,ro", str(ro_disk)], check=True)
    capsys.readouterr()
    assert main(["runs", "list", "--store", str(ro_disk / "r.db")]) == 0
    assert "reproduce" in capsys.readouterr().out
    assert main(["report", "--store", str(ro_disk / "r.db"), "--out", str(tmp_path / "again")]) == 0
    assert (tmp_path / "again" / "tables" / "table3.csv").read_text() == (tmp_path / "report" / "tables" / "table3.csv").read_text()
    assert main(["runs", "list", "--store", str(killed)]) == 0
    assert "reproduce" in capsys.readouterr().out
    assert main(["runs", "export", "--store", str(killed), "--out", str(tmp_path / "csv")]) == 0


def test_an_experiment_is_not_resumed_on_another_model(tmp_path, capsys, monkeypatch):
    """A store records the model (a digest of the engine's and the model's sources) beside each
    experiment; resuming it under another model stops with one line and exit code 2, and the store
    keeps what it held. Under the same model it resumes."""
    import rescuebots.store as store_mod

    path = tmp_path / "s.db"
    assert main([*OPT, "--store", str(path)]) == 0
    def held():
        with Store(path, readonly=True) as st:
            return [(r, st.generations(r["id"])) for r in st.runs()]

    before = held()
    assert before[0][0]["versions"]["model"] == store_mod.versions()["model"]
    real = store_mod.versions
    monkeypatch.setattr(store_mod, "versions", lambda: {**real(), "model": "0123456789abcdef"})
    capsys.readouterr()
    assert main([*OPT, "--store", str(path), "--resume"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "model" in err[0], err
    assert "0123456789abcdef" in err[0] and str(path) in err[0] and "new store" in err[0]
    assert held() == before
    monkeypatch.setattr(store_mod, "versions", real)
    assert main([*OPT, "--store", str(path), "--resume"]) == 0


def test_a_write_ahead_log_left_from_a_deleted_store_is_not_replayed_into_a_new_one(tmp_path, capsys):
    """Deleting a store while its ``-wal`` file stays (a crash, or ``rm ga.db`` alone): SQLite would
    replay that log into a new store of the same name, bringing the old experiments back. The
    store refuses, in one line, and leaves the log and the place untouched."""
    import shutil
    import sqlite3

    live = tmp_path / "live.db"
    con = sqlite3.connect(live)
    con.execute("PRAGMA journal_mode=WAL")
    con.execute("CREATE TABLE t (x)")
    con.execute("INSERT INTO t VALUES (1)")
    con.commit()
    wal = tmp_path / "ga.db-wal"
    shutil.copyfile(tmp_path / "live.db-wal", wal)  # a log whose store is gone
    con.close()
    before = wal.read_bytes()
    assert len(before) > 0
    with pytest.raises(RescueError, match="write-ahead log ga.db-wal is left"):
        Store(tmp_path / "ga.db")
    assert main([*OPT, "--store", str(tmp_path / "ga.db")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "ga.db-wal" in err[0] and "Traceback" not in err[0], err
    assert not (tmp_path / "ga.db").exists() and wal.read_bytes() == before


#: A store of the earlier format (``rescuebots-store-3``: a chunk table per kind of experiment), made
#: by the release before the one chunk table, on 2026-12-21: ``rescuebots compare --preset
#: compare-quick``, ``rescuebots study patience-quick`` and ``rescuebots reproduce --preset quick``
#: into one store (gzipped).
STORE_3 = Path(__file__).parent / "data" / "store-3.sqlite.gz"


def _store_3(tmp_path) -> Path:
    import gzip
    import shutil

    out = tmp_path / "old.sqlite"
    with gzip.open(STORE_3) as f, open(out, "wb") as g:
        shutil.copyfileobj(f, g)
    return out


def _reports(path, out, kinds=("reproduce", "compare", "study")) -> dict[str, bytes]:
    """The reports of ``kinds`` the store holds, built from it read-only: each table's CSV, by kind and name."""
    from rescuebots.runs.kinds import kind

    got = {}
    with Store(path, readonly=True) as st:
        for e in st.experiment_list():
            if e["kind"] in kinds:
                folder = kind(e["kind"]).function("report")(st, out / e["kind"], e["key"]).parent
                got |= {f"{e['kind']}/{p.name}": p.read_bytes() for p in sorted((folder / "tables").glob("*.csv"))}
    return got


def _old_rows(path) -> list[tuple[str, str, int, dict]]:
    """The chunks as the earlier format's own tables hold them: (experiment, part, chunk, arrays)."""
    import json
    import sqlite3

    con = sqlite3.connect(path)
    rows = []
    for e, label, ch, ms, mf in con.execute("SELECT experiment, label, chunk, mission_scores, mission_failures FROM evaluations"):
        rows.append((e, label, ch, {"scores": json.loads(ms), "failures": json.loads(mf)}))
    for e, arm, cond, ch, ms, mm in con.execute("SELECT experiment, arm, condition, chunk, mission_scores, mission_messages FROM comparisons"):
        rows.append((e, f"{arm}/{cond}", ch, {"scores": json.loads(ms), "messages": json.loads(mm), "arm": arm, "condition": cond}))
    for e, cell, ch, lv, mc in con.execute("SELECT experiment, cell, chunk, levels, mission_counters FROM study_chunks"):
        rows.append((e, str(cell), ch, {"counters": json.loads(mc), "levels": json.loads(lv), "cell": cell}))
    con.close()
    return rows


def test_a_store_of_the_earlier_format_is_read_whole_and_never_written(tmp_path):
    """Read-only, the earlier format's three chunk tables are read as the one table of chunks (a copy in
    memory): every chunk with its numbers and what ran, every report built, the file untouched."""
    path = _store_3(tmp_path)
    before = fingerprint(path)
    old = _old_rows(path)
    assert len({r[0] for r in old}) == 3 and len(old) > 20  # a reproduction, a comparison and a study
    with Store(path, readonly=True) as st:
        for e, part, ch, want in old:
            (got,) = [c for c in st.chunks(e, part) if c["chunk"] == ch]
            assert {k: got[k] for k in want} == want, (e, part, ch)
    reports = _reports(path, tmp_path / "ro")
    assert {k.split("/")[0] for k in reports} == {"reproduce", "compare", "study"} and all(reports.values())
    assert fingerprint(path) == before


def test_a_writer_brings_an_earlier_store_to_this_format_and_its_reports_stay_the_same(tmp_path):
    import sqlite3

    from rescuebots import store as store_module

    path = _store_3(tmp_path)
    read_only = _reports(path, tmp_path / "ro", ("compare", "study"))  # (the reproduction's report: the test above)
    with Store(path, readonly=True) as st:
        chunks = {e: st.chunks(e) for e in st.experiments()}
    with Store(path) as st:
        assert st.integrity() == "ok"
        assert {e: st.chunks(e) for e in st.experiments()} == chunks  # every chunk, field for field
    con = sqlite3.connect(path)
    tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    fmt = con.execute("SELECT value FROM meta WHERE key='format'").fetchone()[0]
    con.close()
    assert fmt == store_module.FORMAT and "chunks" in tables and not tables & {"evaluations", "comparisons", "study_chunks"}
    assert _reports(path, tmp_path / "rw", ("compare", "study")) == read_only  # the same reports, table for table


def test_a_store_of_an_unknown_format_is_refused_with_the_formats_this_version_reads(tmp_path):
    import sqlite3

    path = _store_3(tmp_path)
    con = sqlite3.connect(path)
    con.execute("UPDATE meta SET value='rescuebots-store-2' WHERE key='format'")
    con.commit()
    con.close()
    before = fingerprint(path)
    with pytest.raises(RescueError, match="another format .rescuebots-store-2; this version reads rescuebots-store-4 and rescuebots-store-3"):
        Store(path)
    assert fingerprint(path) == before
