"""What a first run compiles, and how long it takes (run by hand; the compile table of docs/performance.md).

    python benchmarks/bench_compile.py [--entries run,evaluate,...] [--repeats 1] [--top 12] [--json]

Each entry point a user meets runs in a fresh process with an empty compile cache (its own
``NUMBA_CACHE_DIR``, removed afterwards), and the process reports its wall time, the time numba
spent compiling, the functions compiled and numba's compile events (``compiles``: about two per
function, as numba reports them), and each compiled function's own share: numba's compile events
(``numba.core.event``, kind ``numba:compile``) are timed from start to end per function, and a
function's own time is its inclusive time less that of the functions compiled inside it.

Entry points (``--entries``, comma-separated; default all of them but ``reproduce``):

* ``first-run``: what a command's first run compiles before it starts (``warm_up``: a mission and
  a batch), the figure its notice announces;
* ``run``: ``run_mission`` of cart with the default policy (immune), as ``rescuebots run cart``;
* ``run-POLICY``: the same with another policy (greedy, auction, oracle, cbba);
* ``evaluate``: ``evaluate`` of smoke, 2 trials: the parallel batch every experiment uses;
* ``traced``: ``run_mission(..., trace=True)``, as ``rescuebots replay`` and ``run --trace``;
* ``env``: the learning environment's reset and a step (``BatchedRescueEnv`` on smoke);
* ``reproduce``: the README's main command, ``rescuebots reproduce --preset quick`` into a temporary
  folder (whole process, compile events included).

Measure on a quiet machine: a compile is CPU-bound on one core, and anything else running slows it.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

#: What each entry point runs, in a fresh process (after the listener is installed).
ENTRIES: dict[str, str] = {
    "first-run": "from rescuebots.engine.api import warm_up\nwarm_up()",
    "run": "from rescuebots.engine.api import run_mission\nrun_mission(S('cart'), W, seed=0)",
    **{f"run-{p}": f"from rescuebots.engine.api import run_mission\nrun_mission(S('cart'), W, seed=0, allocator={p!r})"
       for p in ("greedy", "auction", "oracle", "cbba")},
    "evaluate": "from rescuebots.engine.api import evaluate\nfrom rescuebots.scenarios.library import load_suite\n"
                "evaluate(load_suite('smoke'), W, trials=2, seed=0)",
    "traced": "from rescuebots.engine.api import run_mission\nrun_mission(S('cart'), W, seed=0, trace=True)",
    "env": "import numpy as np\nfrom rescuebots.env import BatchedRescueEnv\nfrom rescuebots.scenarios.library import load_suite\n"
           "e = BatchedRescueEnv(load_suite('smoke').scenarios, num_envs=4)\nobs = e.reset(seed=0)\n"
           "e.step(np.zeros((4, obs['robot'].shape[1]), dtype=np.int64))",
    "reproduce": "import tempfile\nfrom rescuebots.cli.main import main\nd = tempfile.mkdtemp()\n"
                 "assert main(['reproduce', '--preset', 'quick', '--out', d + '/report']) == 0",
}

#: The child: installs the listener, runs the entry, prints one JSON line. A compile that starts
#: while another is open is nested in it (numba compiles a callee inside its caller's compile).
CHILD = r'''
import json, sys, time
t0 = time.perf_counter()
from numba.core import event
stack, done = [], []
class L(event.Listener):
    def on_start(self, ev):
        stack.append([time.perf_counter(), 0.0])
    def on_end(self, ev):
        start, inner = stack.pop()
        incl = time.perf_counter() - start
        if stack:
            stack[-1][1] += incl
        f = getattr(ev.data["dispatcher"], "py_func", None)
        name = f"{(f.__module__ or '?').replace('rescuebots.', '')}.{f.__qualname__}" if f else str(ev.data["dispatcher"])
        done.append([name, incl, incl - inner, len(stack)])
event.register("numba:compile", L())
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario as S
W = load_weights("intuitive")
t1 = time.perf_counter()
exec(compile(sys.argv[1], "<entry>", "exec"))
print("RESULT " + json.dumps({"setup_s": t1 - t0, "entry_s": time.perf_counter() - t1, "events": done}))
'''


def measure(entry: str) -> dict:
    """Run entry point ``entry`` in a fresh process with an empty cache; its timings."""
    cache = tempfile.mkdtemp(prefix="rb-compile-")
    env = dict(os.environ, NUMBA_CACHE_DIR=cache, XDG_CACHE_HOME=cache)
    t = time.perf_counter()
    try:
        p = subprocess.run([sys.executable, "-c", CHILD, ENTRIES[entry]], env=env, capture_output=True, text=True, check=False)
    finally:
        shutil.rmtree(cache, ignore_errors=True)
    wall = time.perf_counter() - t
    line = next((x for x in p.stdout.splitlines() if x.startswith("RESULT ")), None)
    if p.returncode != 0 or line is None:
        raise SystemExit(f"{entry}: the child failed ({p.returncode}): {p.stderr.strip().splitlines()[-1:]}")
    r = json.loads(line[len("RESULT "):])
    events = r["events"]  # [name, inclusive s, own s, depth], in order of ending
    own: dict[str, float] = {}
    for name, _incl, mine, _depth in events:
        own[name] = own.get(name, 0.0) + mine
    return {"entry": entry, "wall_s": wall, "entry_s": r["entry_s"], "setup_s": r["setup_s"],
            "compile_s": sum(e[1] for e in events if e[3] == 0), "functions": len(own), "compiles": len(events),
            "own_s": own}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--entries", default=",".join(e for e in ENTRIES if e != "reproduce"))
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--top", type=int, default=12, help="functions listed per entry, by own compile time")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    names = [e.strip() for e in a.entries.split(",") if e.strip()]
    bad = [e for e in names if e not in ENTRIES]
    if bad:
        print(f"--entries: unknown {', '.join(bad)}; choose from {', '.join(ENTRIES)}", file=sys.stderr)
        raise SystemExit(2)
    runs = [measure(e) for _ in range(a.repeats) for e in names]
    if a.json:
        print(json.dumps(runs, indent=2))
        return
    print(f"{'entry':<12} {'wall s':>7} {'compile s':>9} {'functions':>9} {'compiles':>8}")
    for r in runs:
        print(f"{r['entry']:<12} {r['wall_s']:>7.1f} {r['compile_s']:>9.1f} {r['functions']:>9} {r['compiles']:>8}")
    for r in runs:
        print(f"\n{r['entry']}: own compile time, the largest {a.top}")
        for name, s in sorted(r["own_s"].items(), key=lambda kv: -kv[1])[: a.top]:
            print(f"  {s:7.1f} s  {name}")


if __name__ == "__main__":
    main()
