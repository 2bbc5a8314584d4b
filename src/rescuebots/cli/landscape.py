"""``rescuebots landscape``: the suite score over the weights' directions, stored, then reported."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rescuebots.cli.common import regime_option


def landscape(
    preset: str = typer.Option("landscape-quick", "--preset",
                               help="landscape (2,048 directions on paper50 and the five held-out suites; about half an "
                                    "hour on two cores), landscape-quick (seconds), or a .yaml file of settings."),
    out: Path = typer.Option(..., "--out", help="Folder for the report: new, empty, or an earlier report (replaced); anything else is refused."),
    store: Optional[Path] = typer.Option(None, "--store", help="The experiment store (default: OUT.db beside the report folder)."),
    regime: Optional[str] = regime_option("preset"),
    resume: bool = typer.Option(False, "--resume", help="Continue the landscape stored in --store."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A Dask scheduler address (tcp://HOST:PORT), or 'local'."),
) -> None:
    """Map the suite score over directions of the seven weights (only a direction matters): quasi-random
    directions on the sphere scored on the training suite and on held-out scenarios, the best of them confirmed on
    fresh trials, and a slice round the best region; every weight set paired with the intuitive weights on common
    random numbers, into the store; then write the report: how many directions are better than the intuitive weights
    (Holm-corrected), whether the training landscape holds on held-out scenarios, and which terms matter."""
    from rescuebots.cli.common import check_dask, experiment_store, run_stored_experiment
    from rescuebots.experiment.landscape.report import build_landscape_report
    from rescuebots.experiment.landscape.runner import run_landscape
    from rescuebots.experiment.landscape.spec import load_landscape_preset
    from rescuebots.fileio import check_output_folder

    settings = load_landscape_preset(preset, regime)  # bad input is refused before anything is written
    check_dask(dask)
    check_output_folder(out, kind="report")
    command = (f"rescuebots landscape --preset {preset} --out {out}" + (f" --regime {regime}" if regime else "")
               + (" --resume" if resume else ""))
    run_stored_experiment(experiment_store(store, out), command,
                          lambda st, hooks, cmd: run_landscape(settings, st, resume=resume, dask=dask, progress=hooks, command=cmd),
                          lambda st, key: build_landscape_report(st, out, key))


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("landscape")(landscape)
