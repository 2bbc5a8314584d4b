"""``rescuebots study``: a study of the paper's open questions, stored, then reported."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rescuebots.cli.common import regime_option


def study(
    spec: str = typer.Argument(..., metavar="STUDY", help="A shipped study ({studies}; see 'rescuebots studies') or a study "
                               ".yaml/.json file."),
    out: Path = typer.Option(..., "--out", help="Folder for the report: new, empty, or an earlier report (replaced); anything else is refused."),
    store: Optional[Path] = typer.Option(None, "--store", help="The experiment store (default: OUT.db beside the report folder)."),
    regime: Optional[str] = regime_option("study file"),
    resume: bool = typer.Option(False, "--resume", help="Continue the study stored in --store."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A Dask scheduler address (tcp://HOST:PORT), or 'local'."),
) -> None:
    """Run a study (the factors it varies, every combination of their levels, on common random numbers) into
    the store, a chunk of trials at a time; then write its report: a figure per factor, a table, the answer in words.

    Every cell runs in one regime (the study file's regime: key, or --regime), applied first, the study's own
    settings and levels after: a study of patience in the paper regime still varies patience."""
    from rescuebots.cli.common import check_dask, experiment_store, run_stored_experiment
    from rescuebots.experiment.study.spec import load_study
    from rescuebots.experiment.study.runner import run_study
    from rescuebots.experiment.study.report import build_study_report
    from rescuebots.fileio import check_output_folder

    settings = load_study(spec, regime)  # bad input is refused before anything is written
    check_dask(dask)
    check_output_folder(out, kind="report")
    command = f"rescuebots study {spec} --out {out}" + (f" --regime {regime}" if regime else "") + (" --resume" if resume else "")
    run_stored_experiment(experiment_store(store, out), command,
                          lambda st, hooks, cmd: run_study(settings, st, resume=resume, dask=dask, progress=hooks, command=cmd),
                          lambda st, key: build_study_report(st, out, key))


def study_list() -> None:
    """The shipped studies, each with its question."""
    from rescuebots.cli.common import console
    from rescuebots.experiment.study.spec import shipped
    from rescuebots.model.io import parse_text, read_text

    for name, path in shipped().items():
        s = parse_text(read_text(path), str(path))  # the question only: `rescuebots study NAME` checks the whole file
        console.print(f"{name:<22} {' '.join(str(s.get('question') or s.get('description', '')).split())}", markup=False)


def register(app: typer.Typer) -> None:
    """Add the commands to ``app``."""
    app.command("study")(study)
    app.command("studies")(study_list)
