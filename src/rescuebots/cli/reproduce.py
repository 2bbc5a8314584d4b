"""``rescuebots reproduce`` (the paper's experiment, stored, then reported) and ``rescuebots report``."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rescuebots.cli.common import console


def reproduce(
    preset: str = typer.Option("quick", "--preset", help="paper (the full experiment), quick (a few minutes), or a .yaml file of settings."),
    out: Path = typer.Option(..., "--out", help="Folder for the report: new, empty, or an earlier report (replaced); anything else is refused."),
    store: Optional[Path] = typer.Option(None, "--store", help="The experiment store (default: OUT.db beside the report folder)."),
    resume: bool = typer.Option(False, "--resume", help="Continue the reproduction stored in --store."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A Dask scheduler address (tcp://HOST:PORT), or 'local'."),
) -> None:
    """Run the paper's six-step experiment into the store, then write its report from the store."""
    from rescuebots.cli.common import check_dask, run_stored_experiment
    from rescuebots.experiment.report import build_report
    from rescuebots.experiment.reproduce import load_preset, run_reproduce
    from rescuebots.fileio import check_output_folder

    # Bad input is refused before anything is written or simulated.
    settings = load_preset(preset)
    check_dask(dask)
    check_output_folder(out)
    command = f"rescuebots reproduce --preset {preset} --out {out}" + (" --resume" if resume else "")
    run_stored_experiment(store or out.with_name(out.name + ".db"), command,
                          lambda st, hooks, cmd: run_reproduce(settings, st, resume=resume, dask=dask, progress=hooks, command=cmd),
                          lambda st, key: build_report(st, out, key))


def report(
    store: Path = typer.Option(..., "--store", help="The experiment store of a reproduction (opened read-only)."),
    out: Path = typer.Option(..., "--out", help="Folder for the report: new, empty, or an earlier report (replaced)."),
    experiment: Optional[str] = typer.Option(None, "--experiment", help="The reproduction's id (or its start), when the store holds several; see 'runs list'."),
) -> None:
    """Rebuild the report from a store alone, without simulating again: of a reproduction, a
    comparison or a study (the kind the store holds, or the one --experiment names)."""
    from rescuebots.experiment.compare_report import build_compare_report
    from rescuebots.experiment.report import build_report
    from rescuebots.experiment.study_report import build_study_report
    from rescuebots.fileio import check_output_folder
    from rescuebots.store import Store

    check_output_folder(out)
    builders = {"reproduce": build_report, "compare": build_compare_report, "study": build_study_report}
    st = Store(store, readonly=True)
    try:
        kinds = {e["kind"] for e in st.experiment_list() if e["kind"] in builders
                 and (experiment is None or e["key"].startswith(experiment))}
        kind = kinds.pop() if len(kinds) == 1 else "reproduce"  # none or several kinds: the reproduction's error names them
        path = builders[kind](st, out, experiment)
    finally:
        st.close()
    console.print(f"report written to {path}")


def register(app: typer.Typer) -> None:
    """Add the commands to ``app``."""
    app.command("reproduce")(reproduce)
    app.command("report")(report)
