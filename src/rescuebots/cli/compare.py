"""``rescuebots compare``: every allocation policy on a suite, stored, then reported."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rescuebots.cli.common import regime_option


def compare(
    preset: str = typer.Option("compare-quick", "--preset",
                               help="compare-paper (paper50, 200 trials, four loss levels, two ranges), compare-small (the same on the small suite, against the exact relaxation), compare-quick (seconds), "
                                    "or a .yaml file of settings."),
    out: Path = typer.Option(..., "--out", help="Folder for the report: new, empty, or an earlier report (replaced); anything else is refused."),
    store: Optional[Path] = typer.Option(None, "--store", help="The experiment store (default: OUT.db beside the report folder)."),
    regime: Optional[str] = regime_option("preset"),
    resume: bool = typer.Option(False, "--resume", help="Continue the comparison stored in --store."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A Dask scheduler address (tcp://HOST:PORT), or 'local'."),
) -> None:
    """Run every allocation policy of the engine ({policies}) on one suite at several message-loss levels and
    communication ranges, into the store; then write the report.

    The arms: {arms}. The immune protocol runs with the intuitive and with the GA weights; the oracle knows every
    part and the map from the start (full information: neither optimal nor a bound; the report sets every arm against
    the scenarios' lower bounds). Every arm runs in one regime (the preset's regime: key, or
    --regime), which the store records and the report names."""
    from rescuebots.cli.common import check_dask, experiment_store, run_stored_experiment
    from rescuebots.experiment.compare.spec import load_compare_preset
    from rescuebots.experiment.compare.runner import run_compare
    from rescuebots.experiment.compare.report import build_compare_report
    from rescuebots.fileio import check_output_folder

    settings = load_compare_preset(preset, regime)  # bad input is refused before anything is written
    check_dask(dask)
    check_output_folder(out, kind="report")
    command = (f"rescuebots compare --preset {preset} --out {out}" + (f" --regime {regime}" if regime else "")
               + (" --resume" if resume else ""))
    run_stored_experiment(experiment_store(store, out), command,
                          lambda st, hooks, cmd: run_compare(settings, st, resume=resume, dask=dask, progress=hooks, command=cmd),
                          lambda st, key: build_compare_report(st, out, key))


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("compare")(compare)
