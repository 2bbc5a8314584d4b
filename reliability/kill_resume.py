"""SIGKILL ``optimize`` and ``reproduce`` at random moments, resume, and compare with an
uninterrupted run (hand-run; docs/reliability.md).

    python reliability/kill_resume.py [--kills 10] [--seed 0]
"""

from __future__ import annotations

import argparse
import json
import random
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CLI = [sys.executable, "-m", "rescuebots.cli.main"]


def integrity(db: Path) -> str:
    if not db.exists():
        return "absent"
    con = sqlite3.connect(db)
    try:
        return con.execute("PRAGMA integrity_check").fetchone()[0]
    finally:
        con.close()


def killed_then_resumed(args: list[str], db: Path, delay: float, resume_extra: list[str]) -> tuple[str, subprocess.CompletedProcess]:
    proc = subprocess.Popen([*CLI, *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(delay)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    state = integrity(db)
    again = subprocess.run([*CLI, *args, *resume_extra], capture_output=True, text=True)
    return state, again


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--kills", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    rows = []
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        opt = ["optimize", "--suite", "paper50", "--population", "8", "--max-generations", "8", "--runs", "2", "--json"]
        ref = json.loads(subprocess.run([*CLI, *opt, "--store", str(d / "ref.db")], capture_output=True, text=True, check=True).stdout)
        for i in range(a.kills):
            db = d / f"o{i}.db"
            state, again = killed_then_resumed([*opt, "--store", str(db)], db, rng.uniform(0.2, 8.0), ["--resume"])
            same = again.returncode == 0 and json.loads(again.stdout)["runs"] == ref["runs"]
            rows.append({"command": "optimize", "integrity": state, "identical": same})
        preset = d / "p.yaml"
        preset.write_text("base: quick\nsuite: paper50\nga_runs: 2\npopulation: 6\nmax_generations: 6\nfinal_trials: 60\nchunk_trials: 10\n")
        rep = ["reproduce", "--preset", str(preset)]
        subprocess.run([*CLI, *rep, "--out", str(d / "ref"), "--store", str(d / "ref-r.db")], capture_output=True, check=True)
        tables = ("table2", "table3", "table4", "comparisons", "paper_vs_run")
        for i in range(a.kills):
            db = d / f"r{i}.db"
            out = d / f"r{i}"
            state, again = killed_then_resumed([*rep, "--out", str(out), "--store", str(db)], db, rng.uniform(0.2, 10.0), ["--resume"])
            same = again.returncode == 0 and all((out / "tables" / f"{t}.csv").read_text() == (d / "ref" / "tables" / f"{t}.csv").read_text()
                                                 for t in tables)
            rows.append({"command": "reproduce", "integrity": state, "identical": same})
    print(json.dumps({"kills": len(rows), "all_intact": all(r["integrity"] in ("ok", "absent") for r in rows),
                      "all_identical": all(r["identical"] for r in rows), "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
