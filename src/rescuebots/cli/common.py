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


#: What a cold first run compiles (:func:`rescuebots.engine.api.warm_up`: a mission and a batch),
#: measured: the compiled functions, and the minutes it took on the project's 2-core machine, quiet
#: (``benchmarks/bench_compile.py``; the first-run test checks the count).
COMPILE_FUNCTIONS, COMPILE_MINUTES = 173, (2.5, 4.5)


def _minutes(s: float) -> str:
    return f"{int(s // 60)} min {int(s % 60):02d} s" if s >= 60 else f"{s:.0f} s"


def prepare_engine(quiet: bool = False) -> None:
    """Compile the mission engine now if its cache is cold, saying so on screen (first run only):
    what to expect, then a progress line (functions compiled of those expected, time elapsed),
    then the time it took.

    Args:
        quiet: Print nothing (for ``--json`` output); the compilation still happens here.
    """
    import time

    from rescuebots.engine.api import engine_compiled, warm_up

    if engine_compiled():
        return
    out = err_console
    lo, hi = COMPILE_MINUTES
    if not quiet:
        out.print(f"compiling the mission engine (first run only, then cached): {COMPILE_FUNCTIONS} functions, "
                  f"about {lo:g}-{hi:g} min on 2 cores ...")
    t0 = time.perf_counter()
    with compile_progress(None if quiet else out, t0) as seen:
        warm_up()
    if not quiet:
        out.print(f"compiled in {time.perf_counter() - t0:.0f} s ({len(seen)} functions)")


class compile_progress:  # noqa: N801 - a context manager, used as a function
    """While open, count the functions numba compiles (its ``numba:compile`` events) and show it:
    a live line on a terminal, else a line every 10% of :data:`COMPILE_FUNCTIONS`. Entered, it
    gives the set of compiled functions' names."""

    def __init__(self, out: Any, t0: float) -> None:
        self.out, self.t0, self.seen = out, t0, set()
        self._status = None
        self._printed = 0

    def __enter__(self) -> set:
        from numba.core import event

        outer = self

        class _Listener(event.Listener):
            def on_start(self, ev) -> None:  # noqa: ANN001
                pass

            def on_end(self, ev) -> None:  # noqa: ANN001
                try:  # a progress line must never break the compilation it reports
                    f = getattr(ev.data["dispatcher"], "py_func", None)
                    outer.seen.add(f"{f.__module__}.{f.__qualname__}" if f is not None else repr(ev.data["dispatcher"]))
                    outer._show()
                except Exception:  # noqa: BLE001, S110
                    pass

        self._listener = _Listener()
        event.register("numba:compile", self._listener)
        if self.out is not None and self.out.is_terminal:
            self._status = self.out.status(self._line())
            self._status.__enter__()
        return self.seen

    def _line(self) -> str:
        import time

        return f"compiling: function {len(self.seen)} of about {COMPILE_FUNCTIONS}, {_minutes(time.perf_counter() - self.t0)} elapsed"

    def _show(self) -> None:
        if self.out is None:
            return
        if self._status is not None:
            self._status.update(self._line())
        elif len(self.seen) >= self._printed + max(1, COMPILE_FUNCTIONS // 10):
            self._printed = len(self.seen)
            self.out.print(self._line())

    def __exit__(self, *exc: object) -> None:
        from numba.core import event

        event.unregister("numba:compile", self._listener)
        if self._status is not None:
            self._status.__exit__(None, None, None)


def default_store(out: Any) -> Any:
    """The store of an experiment written to the folder ``out`` when no ``--store`` is given:
    ``OUT.db`` beside the folder (for ``--out .``, beside the working folder, named after it; a
    name too long for that is shortened)."""
    from pathlib import Path

    p = Path(out)
    if p.name in ("", ".", ".."):
        p = p.resolve()
    name = p.name
    while len(name.encode()) > 244:  # a store's name leaves room for SQLite's "-journal" (255 bytes in all)
        name = name[:-1]
    return p.with_name(name + ".db")


# ---- regimes (MODEL.md 17): one option for every command that runs missions ---------------------

#: The regime of a command not given ``--regime``: our defaults, as before regimes were named.
DEFAULT_REGIME = "extended"


def regime_option(file_key: str | None = None) -> Any:
    """The ``--regime`` option every command that runs missions shares.

    Its help lists the registered regimes (:func:`rescuebots.scenarios.regimes.regime_names`), each
    with what it does, when the help is shown (so that loading the command line does not load the
    scenario model); an unknown name is refused with one line naming it, before anything runs.

    Args:
        file_key: For a command whose settings file has a ``regime:`` key (``"preset"``,
            ``"study"``): the option defaults to None (the file's regime, else ``extended``) and
            overrides the file's. Otherwise it defaults to ``extended``.
    """
    import typer

    what = "The regime every scenario runs in (MODEL.md 17), over what its file says: {regimes}."
    if file_key is None:
        return typer.Option(DEFAULT_REGIME, "--regime", callback=check_regime, help=what)
    return typer.Option(None, "--regime", callback=check_regime, show_default=False,
                        help=f"{what} Overrides the {file_key}'s regime: key [default: that key, else {DEFAULT_REGIME}].")


def check_regime(value: str | None) -> str | None:
    """``value`` when it names a registered regime (or is None: not given, where that is allowed);
    else the one-line error naming it (``--regime``)."""
    from rescuebots.scenarios.regimes import get_regime

    return None if value is None else get_regime(value).name


def regime_text(settings: dict[str, Any]) -> str:
    """The regime a stored experiment ran in, as a report or a listing writes it: ``paper``, a
    list's names joined (``paper, extended``), or ``extended (recorded before regimes were named)``
    for one stored before regimes were named."""
    from rescuebots.scenarios.regimes import stored_regime

    if "regime" not in settings:
        return f"{stored_regime(settings)} (recorded before regimes were named)"
    r = settings["regime"]
    return ", ".join(map(str, r)) if isinstance(r, list) else str(r)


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
    reach_dask(address)


def reach_dask(address: str, wait: float = 20.0) -> None:
    """Connect to the Dask scheduler at ``address`` and leave again, so that one that cannot be
    reached is refused before any store is created (a closed port fails at once, not after Dask's
    ten-second wait; a port where something else listens, after ``wait`` seconds, where Dask's
    own handshake would wait for ever)."""
    import socket
    import threading

    scheme, _, rest = address.rpartition("://")
    if scheme in ("", "tcp", "tls"):
        host, _, port = rest.rpartition(":")
        try:
            socket.create_connection((host.strip("[]"), int(port)), timeout=10).close()
        except OSError as e:
            raise fail(f"cannot reach the Dask scheduler ({e.strerror or e}); start it, or check the address",
                       source=address, field="--dask") from None
    try:
        from dask.distributed import Client
    except ImportError:  # pragma: no cover - depends on the install
        raise fail("Dask is not installed: pip install 'rescuebots[dask]'", field="--dask") from None
    failed: list[BaseException] = []

    def connect() -> None:
        try:
            Client(address, timeout=10).close()
        except Exception as e:  # noqa: BLE001 - whatever stops the connection (a timeout, no TLS settings), said in one line
            failed.append(e)

    probe = threading.Thread(target=connect, name="dask-probe", daemon=True)  # left behind if it hangs: the command exits
    probe.start()
    probe.join(wait)
    if probe.is_alive():
        raise fail(f"no Dask scheduler answered there within {wait:g} s (is something else listening at that port?); "
                   "check the address", source=address, field="--dask")
    if failed:
        raise fail(f"cannot reach the Dask scheduler ({' '.join(str(failed[0]).split())}); start it, or check the address",
                   source=address, field="--dask")


def experiment_store(store: Any, out: Any) -> Any:
    """The store of an experiment reported to the folder ``out``: ``--store``, or :func:`default_store`.

    Raises:
        RescueError: the store lies inside the report folder (or is it): the folder is written
            whole, so the report would be refused at the end, after the whole run.
    """
    import os
    from pathlib import Path

    if store is None:
        return default_store(out)
    s, o = Path(os.path.realpath(store)), Path(os.path.realpath(out))  # through links; never raises
    if s == o or o in s.parents:
        raise fail(f"is inside the report folder {out}, which holds only the report; put the store elsewhere "
                   f"(e.g. {default_store(out)}, the default)", source=str(store), field="--store")
    return Path(store)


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

    from rich.markup import escape
    from rich.progress import Progress

    from rescuebots.runs.kinds import Progress as Hooks
    from rescuebots.store import Store

    st = Store(store_path, command=command)
    note_writing(store_path)
    t0 = time.perf_counter()
    try:
        prepare_engine()
        lines = PlainProgress() if plain_output() else None  # rich draws no bar off a terminal: lines instead
        with Progress(*progress_columns(), console=console, disable=lines is not None) as bar:
            tasks: dict[str, Any] = {}

            def step(label: str, total: int) -> None:
                tasks[label] = bar.add_task(escape(label), total=total)  # a label may hold a study's name
                if lines is not None:
                    lines.start(label, total)

            def advance(label: str, n: int) -> None:
                bar.advance(tasks[label], n)
                if lines is not None:
                    lines.advance(label, n)

            key = run(st, Hooks(step, advance), command)
        path = build(st, key)
    finally:
        st.close()
    console.print(f"report written to {escape(str(path))} ({time.perf_counter() - t0:.0f} s); experiment {key} in store "
                  f"{escape(str(store_path))}")


# ---- interrupts: a command writing a store names it when stopped (see rescuebots.cli.main) -------

_writing: list[Any] = []


def note_writing(store_path: Any) -> None:
    """Note that this command has the store ``store_path`` open for writing: stopped by Ctrl-C or
    SIGTERM, it names the store and the command that resumes it."""
    _writing[:] = [store_path]


def store_being_written() -> Any:
    """The store noted by :func:`note_writing` in this command, or None."""
    return _writing[0] if _writing else None


def forget_writing() -> None:
    """Start a command with no store noted (``main`` may run many commands in one process)."""
    _writing.clear()


# ---- progress off a terminal ----------------------------------------------------------------------

#: Seconds at least between two progress lines of one task when the output is not a terminal.
PLAIN_EVERY = 5.0


def plain_output() -> bool:
    """Whether standard output is not a terminal (a pipe, a file under nohup, a CI log): rich draws
    no progress bar there, so :class:`PlainProgress` prints lines instead."""
    return not console.is_terminal and not console.is_jupyter


def clock(seconds: float) -> str:
    """``1:02:03``: a duration as hours, minutes and seconds."""
    s = max(0, int(seconds + 0.5))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


class PlainProgress:
    """Progress as plain lines on standard output, for output that is not a terminal.

    A line when a task starts, at most one every ``every`` seconds while it moves, and one when it
    ends; each with the time elapsed and the time remaining, estimated from this session's pace
    (work found already done, in a store being resumed, does not count toward the pace).

    Args:
        every: Seconds at least between two lines of one task (its first and last always print).
        bound: The remaining time is an upper bound (an optimiser may stop before its cap).
    """

    def __init__(self, every: float = PLAIN_EVERY, bound: bool = False) -> None:
        self.every = every
        self.bound = bound
        self._tasks: dict[str, dict[str, Any]] = {}

    def start(self, label: str, total: int) -> None:
        """Begin the task ``label`` of ``total`` units, with a line."""
        import time

        self._tasks[label] = {"total": int(total), "done": 0, "t0": time.monotonic(), "base": None, "text": None, "ended": False}
        self._print(label, time.monotonic(), end=False)

    def advance(self, label: str, n: int) -> None:
        """Move the task ``label`` on by ``n`` units."""
        self.update(label, self._tasks[label]["done"] + n)

    def update(self, label: str, done: int, *, total: int | None = None, text: str | None = None, end: bool = False) -> None:
        """Set the task ``label`` (started here if new, of ``total`` units) to ``done`` units, shown as
        ``text`` when given; ``end``: it is over (the last line), whether or not ``done`` reached the total."""
        import time

        now = time.monotonic()
        if label not in self._tasks:
            self._tasks[label] = {"total": int(total or 0), "done": 0, "t0": now, "base": None, "text": None, "ended": False,
                                  "last": -float("inf")}
        t = self._tasks[label]
        if t["ended"]:
            return
        if total is not None:
            t["total"] = int(total)
        t["done"], t["text"] = int(done), text
        if t["base"] is None:  # the pace is measured from the first move on (the work before it was done earlier)
            t["base"] = (now, t["done"])
        end = end or (t["total"] > 0 and t["done"] >= t["total"])
        if end or now - t["last"] >= self.every:
            self._print(label, now, end=end)

    def _print(self, label: str, now: float, end: bool) -> None:
        t = self._tasks[label]
        t["last"] = now
        what = t["text"] or f"{min(t['done'], t['total']):,}/{t['total']:,}"
        if end:
            t["ended"] = True
            line = f"{label}: {what}; done in {clock(now - t['t0'])}"
        else:
            left = "unknown"
            if t["base"] is not None and t["done"] > t["base"][1] and t["total"] > t["done"]:
                pace = (now - t["base"][0]) / (t["done"] - t["base"][1])
                left = ("at most " if self.bound else "") + clock(pace * (t["total"] - t["done"]))
            line = f"{label}: {what}; elapsed {clock(now - t['t0'])}, remaining {left}"
        sys.stdout.write(line + "\n")
        sys.stdout.flush()
