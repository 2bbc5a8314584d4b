"""``rescuebots reproduce`` (the paper's experiment, stored, then reported) and ``rescuebots report``."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rescuebots.cli.common import console, regime_option


def reproduce(
    preset: str = typer.Option("quick", "--preset", help="paper (the full experiment), quick (a few minutes), or a .yaml file of settings."),
    out: Path = typer.Option(..., "--out", help="Folder for the report: new, empty, or an earlier report (replaced); anything else is refused."),
    store: Optional[Path] = typer.Option(None, "--store", help="The experiment store (default: OUT.db beside the report folder)."),
    resume: bool = typer.Option(False, "--resume", help="Continue the reproduction stored in --store."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A Dask scheduler address (tcp://HOST:PORT), or 'local'."),
    regime: Optional[str] = regime_option("preset"),
) -> None:
    """Run the paper's six-step experiment into the store, in each regime of the preset, then
    write its report from the store."""
    from rescuebots.cli.common import check_dask, experiment_store, run_stored_experiment
    from rescuebots.experiment.reproduce.report import build_report
    from rescuebots.experiment.reproduce.spec import load_preset
    from rescuebots.experiment.reproduce.runner import run_reproduce
    from rescuebots.fileio import check_output_folder

    # Bad input is refused before anything is written or simulated.
    settings = load_preset(preset, regime)
    check_dask(dask)
    check_output_folder(out, kind="report")
    command = (f"rescuebots reproduce --preset {preset} --out {out}" + (f" --regime {regime}" if regime else "")
               + (" --resume" if resume else ""))
    run_stored_experiment(experiment_store(store, out), command,
                          lambda st, hooks, cmd: run_reproduce(settings, st, resume=resume, dask=dask, progress=hooks, command=cmd),
                          lambda st, key: build_report(st, out, key))


def report(
    store: Path = typer.Option(..., "--store", help="The experiment store of {reported} (opened read-only)."),
    out: Path = typer.Option(..., "--out", help="Folder for the report: new, empty, or an earlier report (replaced)."),
    experiment: Optional[str] = typer.Option(None, "--experiment", help="The experiment's id (or its start), when the store holds several; "
                                                                         "see 'rescuebots runs list --store STORE'."),
) -> None:
    """Rebuild the report from a store alone, without simulating again: of {reported} (the kind
    the store holds, or the one --experiment names)."""
    from rescuebots.fileio import check_output_folder
    from rescuebots.runs.kinds import kind, kinds
    from rescuebots.store import Store

    check_output_folder(out, kind="report")
    reported = {k.name for k in kinds(reported=True)}
    st = Store(store, readonly=True)
    try:
        listed = st.experiment_list()
        chosen = [e for e in listed if e["kind"] in reported and (experiment is None or e["key"].startswith(experiment))]
        if len(chosen) != 1:  # none, or several: say exactly what the store holds
            raise _not_one_report(store, listed, chosen, experiment)
        path = kind(chosen[0]["kind"]).function("report")(st, out, chosen[0]["key"])
    finally:
        st.close()
    console.print(f"report written to {path}", markup=False)


def _holdings(exps: list[dict]) -> str:
    """``a comparison (dd963193ff36b4a2) and 2 studies (…, …)``: the experiments ``exps`` in words."""
    from rescuebots.runs.kinds import kinds

    parts = []
    for k in kinds():
        keys = [e["key"] for e in exps if e["kind"] == k.name]
        if keys:
            parts.append(f"{k.count(len(keys))} ({', '.join(keys)})")
    return parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]


def _not_one_report(store: Path, listed: list[dict], chosen: list[dict], experiment: str | None) -> Exception:
    """The error of ``report`` when the store (or ``--experiment``) picks no report, or reports of several kinds."""
    from rescuebots.cli.common import fail

    if chosen:
        return fail(f"holds {_holdings(chosen)}; choose one with --experiment ID", source=str(store),
                    field=None if experiment is None else "--experiment")
    from rescuebots.runs.kinds import kinds

    top = [e for e in listed if e["kind"] in {k.name for k in kinds()}]  # not the parts of a reproduction (its GA runs)
    held = f"it holds {_holdings(top)}" if top else "it holds no experiment yet"
    runs = f"; see 'rescuebots runs list --store {store}'" if top else ""
    if experiment is not None:
        return fail(f"holds no reproduction, comparison or study with an id starting {experiment!r} ({held}){runs}",
                    source=str(store), field="--experiment")
    return fail(f"holds no reproduction, comparison or study to report ({held}){runs}", source=str(store))


def schema(
    what: str = typer.Argument(..., help="scenario, or a kind of experiment: {schemas}."),
    out: Optional[Path] = typer.Option(None, "--out", help="Write to this file instead of standard output."),
) -> None:
    """Print the JSON Schema of a file the program reads (a scenario, or the settings file of a
    kind of experiment: {schemas}), for editors and for checking files before a run."""
    from rescuebots.cli.common import fail
    from rescuebots.cli.scenarios import emit_schema
    from rescuebots.model.io import scenario_schema
    from rescuebots.runs.kinds import kinds

    makers = {"scenario": scenario_schema} | {k.name: k.function("schema") for k in kinds() if k.schema}
    if what not in makers:
        raise fail(f"unknown file kind {what!r}; use one of {', '.join(makers)}", field="WHAT")
    emit_schema(makers[what](), out)


def register(app: typer.Typer) -> None:
    """Add the commands to ``app``."""
    app.command("reproduce")(reproduce)
    app.command("report")(report)
    app.command("schema")(schema)
