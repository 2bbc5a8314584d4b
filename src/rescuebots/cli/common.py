"""Helpers shared by the command-line modules: console output and one-line errors."""

from __future__ import annotations

import json
import sys
from typing import Any

from rich.console import Console

from rescuebots.errors import RescueError

console = Console(highlight=False, soft_wrap=True)
err_console = Console(stderr=True, highlight=False, soft_wrap=True)


def fail(message: str, *, source: str | None = None, field: str | None = None) -> RescueError:
    """Build the one-line error for bad command-line input (raise the result)."""
    return RescueError(message, source=source, field=field)


def print_json(obj: Any) -> None:
    """Print an object as JSON on standard output (no colour, no wrapping)."""
    sys.stdout.write(json.dumps(obj, indent=2, sort_keys=False) + "\n")


def progress_columns(what: str = "{task.description:<22}") -> tuple[object, ...]:
    """Columns of a progress bar that reads naturally: label, bar, count, elapsed, remaining."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    return (TextColumn(what), BarColumn(), MofNCompleteColumn(), TextColumn("elapsed"), TimeElapsedColumn(),
            TextColumn("remaining"), TimeRemainingColumn())


def prepare_engine(quiet: bool = False) -> None:
    """Compile the mission engine now if its cache is cold, saying so on screen (first run only).

    Args:
        quiet: Print nothing (for ``--json`` output); the compilation still happens here.
    """
    import time

    from rescuebots.engine.api import engine_compiled, warm_up

    if engine_compiled():
        return
    out = err_console
    if not quiet:
        out.print("compiling the mission engine (first run only; a few minutes, then cached) ...")
    t0 = time.perf_counter()
    warm_up()
    if not quiet:
        out.print(f"compiled in {time.perf_counter() - t0:.0f} s")


#: Largest seed or trial number the command line takes (SQLite's and the engine's integers).
MAX_SEED = 2**63 - 1
#: Largest trial number: the engine takes trials as 64-bit integers, and a value this size never
#: changes the type it is compiled for (so never triggers a recompilation).
MAX_TRIAL = 2**31 - 1


def check_dask(address: str | None) -> None:
    """Refuse a ``--dask`` value that is neither ``local`` nor a scheduler address."""
    import re

    if address is None or address == "local":
        return
    if not re.fullmatch(r"(?:(tcp|tls|inproc|ucx)://)?[A-Za-z0-9._\-\[\]:]+:\d{1,5}", address) or int(address.rsplit(":", 1)[1]) > 65535:
        raise fail("is not a Dask scheduler address; give tcp://HOST:PORT (e.g. tcp://127.0.0.1:8786) or 'local'",
                   source=address, field="--dask")


def run_stored_experiment(store_path: Any, command: str, run: Any, build: Any) -> None:
    """Run a stored experiment with progress bars, then write its report, and say where both are.

    Args:
        store_path: The store file (opened for writing here, closed at the end).
        command: What is writing (shown to a second writer of the store).
        run: ``run(store, hooks, command) -> key``: simulates into the store, reporting progress
            through ``hooks`` (:class:`rescuebots.experiment.reproduce.Progress`).
        build: ``build(store, key) -> path``: writes the report from the store.
    """
    import time

    from rich.progress import Progress

    from rescuebots.experiment.reproduce import Progress as Hooks
    from rescuebots.store import Store

    st = Store(store_path, command=command)
    t0 = time.perf_counter()
    try:
        prepare_engine()
        with Progress(*progress_columns(), console=console) as bar:
            tasks: dict[str, Any] = {}

            def step(label: str, total: int) -> None:
                tasks[label] = bar.add_task(label, total=total)

            def advance(label: str, n: int) -> None:
                bar.advance(tasks[label], n)

            key = run(st, Hooks(step, advance), command)
        path = build(st, key)
    finally:
        st.close()
    console.print(f"report written to {path} ({time.perf_counter() - t0:.0f} s); experiment {key} in store {store_path}")
