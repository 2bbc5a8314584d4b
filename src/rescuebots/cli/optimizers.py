"""``rescuebots optimizers``: optimisers compared over runs, stored, then reported."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rescuebots.cli.common import regime_option


def optimizers(
    preset: str = typer.Option("optimizers-quick", "--preset",
                               help="optimizers (the GA, CMA-ES, random search and NSGA-II, 10 runs each on paper50, every "
                                    "winner scored on the five held-out suites), optimizers-quick (seconds), or a .yaml file of settings."),
    out: Path = typer.Option(..., "--out", help="Folder for the report: new, empty, or an earlier report (replaced); anything else is refused."),
    store: Optional[Path] = typer.Option(None, "--store", help="The experiment store (default: OUT.db beside the report folder)."),
    regime: Optional[str] = regime_option("preset"),
    resume: bool = typer.Option(False, "--resume", help="Continue the comparison stored in --store."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A Dask scheduler address (tcp://HOST:PORT), or 'local'."),
) -> None:
    """Compare the weight optimisers over many runs at one budget: every run's winner scored on fresh trials of
    the training suite and of held-out scenarios beside the intuitive weights, into the store; then write the
    report: with the run as the unit, whether any optimiser beats the intuitive weights, whether each is equivalent
    to them within a margin, and whether the optimisers differ."""
    from rescuebots.cli.common import check_dask, experiment_store, run_stored_experiment
    from rescuebots.experiment.optimizers.report import build_optimizers_report
    from rescuebots.experiment.optimizers.runner import run_optimizers
    from rescuebots.experiment.optimizers.spec import load_optimizers_preset
    from rescuebots.fileio import check_output_folder

    settings = load_optimizers_preset(preset, regime)  # bad input is refused before anything is written
    check_dask(dask)
    check_output_folder(out, kind="report")
    command = (f"rescuebots optimizers --preset {preset} --out {out}" + (f" --regime {regime}" if regime else "")
               + (" --resume" if resume else ""))
    run_stored_experiment(experiment_store(store, out), command,
                          lambda st, hooks, cmd: run_optimizers(settings, st, resume=resume, dask=dask, progress=hooks, command=cmd),
                          lambda st, key: build_optimizers_report(st, out, key))


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("optimizers")(optimizers)
