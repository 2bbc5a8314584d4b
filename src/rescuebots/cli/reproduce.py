"""``rescuebots reproduce`` (the paper's experiment, stored, then reported) and ``rescuebots report``."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Optional

import typer

from rescuebots.cli.common import console, fail


def reproduce(
    preset: str = typer.Option("quick", "--preset", help="paper (the full experiment), quick (a few minutes), or a .yaml file of settings."),
    out: Path = typer.Option(..., "--out", help="Folder for the report (replaced when the report is written)."),
    store: Optional[Path] = typer.Option(None, "--store", help="The experiment store (default: OUT.db beside the report folder)."),
    resume: bool = typer.Option(False, "--resume", help="Continue the reproduction stored in --store."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A Dask scheduler address, or 'local'."),
) -> None:
    """Run the paper's six-step experiment into the store, then write its report from the store."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    from rescuebots.experiment.report import build_report
    from rescuebots.experiment.reproduce import Progress as Hooks, load_preset, run_reproduce
    from rescuebots.experiment.store import Store

    settings = load_preset(preset)  # bad input is refused before anything is written
    from rescuebots.scenarios.library import load_suite

    load_suite(settings["suite"])
    if out.exists() and not out.is_dir():
        raise fail("exists and is not a folder", source=str(out), field="--out")
    store = store or out.with_name(out.name + ".db")
    st = Store(store)
    t0 = time.perf_counter()
    try:
        with Progress(TextColumn("{task.description:<22}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                      TextColumn("left"), TimeRemainingColumn(), console=console) as bar:
            tasks: dict[str, int] = {}

            def step(label: str, total: int) -> None:
                tasks[label] = bar.add_task(label, total=total)

            def advance(label: str, n: int) -> None:
                bar.advance(tasks[label], n)

            run_reproduce(settings, st, resume=resume, dask=dask, progress=Hooks(step, advance))
        path = build_report(st, out)
    finally:
        st.close()
    console.print(f"report written to {path} ({time.perf_counter() - t0:.0f} s); store {store}")


def report(
    store: Path = typer.Option(..., "--store", help="The experiment store of a reproduction."),
    out: Path = typer.Option(..., "--out", help="Folder for the report (replaced)."),
) -> None:
    """Rebuild the report from a store, without simulating again."""
    from rescuebots.experiment.report import build_report
    from rescuebots.experiment.store import Store

    st = Store(store, create=False)
    try:
        path = build_report(st, out)
    finally:
        st.close()
    console.print(f"report written to {path}")


def register(app: typer.Typer) -> None:
    """Add the commands to ``app``."""
    app.command("reproduce")(reproduce)
    app.command("report")(report)
