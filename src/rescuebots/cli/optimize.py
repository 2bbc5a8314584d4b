"""``rescuebots optimize`` and ``rescuebots runs list|show|export``."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from rescuebots.cli.common import (MAX_SEED, PlainProgress, check_dask, console, fail, note_writing, plain_output, print_json,
                                   prepare_engine, regime_option, regime_text)

runs_app = typer.Typer(help="Read an experiment store: list runs, show one, export the tables as CSV.", no_args_is_help=True)


def optimize(
    suite: str = typer.Option(..., "--suite", help="A shipped suite (paper50, smoke, cart; not the held-out test50), a folder or a scenario file."),
    no_conflicts: bool = typer.Option(False, "--no-conflicts", help="Optimise for robots without conflict resolution."),
    regime: str = regime_option(),
    optimizer: str = typer.Option("ga", "--optimizer", help="ga (the paper's), cma (CMA-ES), random, or nsga2 (pymoo's NSGA-II: time and messages together)."),
    runs: int = typer.Option(1, "--runs", min=1, max=1000, help="Independent runs (the paper: fifteen)."),
    population: int = typer.Option(20, "--population", min=2, max=10000, help="Weight sets per generation."),
    max_generations: int = typer.Option(30, "--max-generations", min=1, max=100000, help="Cap on generations per run."),
    trials: int = typer.Option(1, "--trials", min=1, max=10000, help="Trials of the suite per weight set per generation."),
    elitism: int = typer.Option(1, "--elitism", min=0, max=5, help="GA: best parents copied into the next generation."),
    mutation: str = typer.Option("uniform", "--mutation", help="GA: uniform (redraw in [-1, 1]) or gaussian (+N(0, 0.2))."),
    objective: str = typer.Option("mean", "--objective", help="What to minimise over a generation's trials: mean S, q90 (its 90th percentile), median, or trimmed (the mean without the lowest and highest fifth)."),
    reevaluate: bool = typer.Option(False, "--reevaluate", help="GA, NSGA-II: score the parents again each generation (no old lucky scores)."),
    validation_trials: int = typer.Option(0, "--validation-trials", min=0, max=100000,
                                          help="Score each generation's champion on this many fresh validation trials; the run's winner is the best validated."),
    fixed_budget: bool = typer.Option(False, "--fixed-budget", help="Run every generation up to --max-generations (no convergence stop)."),
    seed: int = typer.Option(0, "--seed", min=0, max=MAX_SEED, help="The experiment's seed."),
    store: Path = typer.Option(..., "--store", help="The SQLite experiment store (created if missing)."),
    resume: bool = typer.Option(False, "--resume", help="Continue the experiment stored in --store."),
    dask: Optional[str] = typer.Option(None, "--dask", help="A Dask scheduler address, or 'local' to start a local cluster."),
    as_json: bool = typer.Option(False, "--json", help="Print the result as JSON."),
) -> None:
    """Tune the seven weights (the paper's GA by default), checkpointing every generation.

    The robust options (--reevaluate, --validation-trials, --objective q90|median|trimmed, --fixed-budget) are
    off by default: without them this is the paper's GA, scored on one trial per weight set. The
    regime is part of the experiment's settings: two regimes are two experiments, and one is
    never resumed in another."""
    from rich.progress import Progress, TextColumn

    from rescuebots.engine.pack import pack, suite_hash
    from rescuebots.store import Store
    from rescuebots.model.weights import as_mapping
    from rescuebots.optim.loop import OPTIMIZERS, optimize as run_optimize
    from rescuebots.optim.objectives import OBJECTIVES
    from rescuebots.runs.runners import DaskRunner, LocalRunner
    from rescuebots.scenarios.library import load_suite
    from rescuebots.scenarios.regimes import get_regime

    if optimizer not in OPTIMIZERS:
        raise fail(f"unknown optimizer; use one of {', '.join(OPTIMIZERS)}", field="--optimizer")
    if mutation not in ("uniform", "gaussian"):
        raise fail("must be uniform or gaussian", field="--mutation")
    if objective not in OBJECTIVES:
        raise fail(f"must be one of {', '.join(OBJECTIVES)}", field="--objective")
    if reevaluate and optimizer == "ga" and population <= 5:
        raise fail("must exceed the GA's five parents with --reevaluate", field="--population")
    if optimizer == "nsga2" and population < 4:
        raise fail("must be at least 4 for nsga2", field="--population")
    if elitism > population:
        raise fail("cannot exceed --population", field="--elitism")
    check_dask(dask)
    s = load_suite(suite)  # before touching the store: bad input leaves it unharmed
    from rescuebots.scenarios.library import held_out_hashes

    if suite_hash(s.scenarios) in held_out_hashes():
        raise fail(f"{suite} is a held-out suite, kept for testing: no optimiser trains on it; optimise on paper50 or your own suite",
                   field="--suite")
    settings = {
        "suite": s.name, "suite_hash": suite_hash(s.scenarios),
        "conflicts": not no_conflicts, "optimizer": optimizer, "runs": runs, "population": population,
        "max_generations": max_generations, "trials": trials, "elitism": elitism, "mutation": mutation, "mutation_rate": 0.1,
        "rel_tol": 0.0 if fixed_budget else 0.01, "window": 3, "seed": seed, "regime": regime,
    }
    # the robust settings only where asked for: the paper's GA keeps its settings (and its id)
    settings |= {k: v for k, v, default in (("objective", objective, "mean"), ("reevaluate", reevaluate, False),
                                            ("validation_trials", validation_trials, 0)) if v != default}
    packed = pack(list(get_regime(regime).apply_all(s.scenarios)))  # the store keeps the suite as its files give it
    st = Store(store)
    note_writing(store)
    runner = None
    try:  # the store is closed however this ends (an interrupt included): committed generations stay
        st.add_suite(settings["suite_hash"], s.scenarios)
        prepare_engine(quiet=as_json)
        runner = DaskRunner(packed, not no_conflicts, dask) if dask else LocalRunner(packed, not no_conflicts)
        lines = PlainProgress(bound=True) if plain_output() and not as_json else None  # no bar off a terminal: lines
        with Progress(TextColumn("{task.description}"), console=console, disable=as_json or lines is not None, transient=False) as bar:
            task = bar.add_task("starting", total=None)

            def show(k: int, g: int, best: float, term) -> None:  # noqa: ANN001
                bar.update(task, description=f"run {k + 1}/{runs}  {term.progress()}  best so far {best:,.1f}")
                if lines is not None:
                    lines.update(f"run {k + 1}/{runs}", len(term.history), total=max_generations,
                                 text=f"{term.progress()}, best so far {best:,.1f}", end=term.done)

            results = run_optimize(settings, st, runner, resume=resume, on_generation=show)
    finally:
        if runner is not None:
            runner.close()
        st.close()
    best = min(results, key=lambda r: r.best_score)
    if as_json:
        print_json({"best_weights": as_mapping(best.best_weights), "best_score": best.best_score, "regime": regime, "store": str(store),
                    "runs": [{"run_id": r.run_id, "index": r.index, "seed": r.seed, "best_score": r.best_score,
                              "best_weights": as_mapping(r.best_weights), "generations": r.generations, "stopped": r.reason}
                             for r in results]})
        return
    console.print(f"{len(results)} run(s) of {optimizer} on {s.name} (conflicts {'on' if not no_conflicts else 'off'}, regime {regime}); "
                  f"best {'validated ' if validation_trials else ''}score {best.best_score:,.1f} (run {best.index + 1}, {best.generations} generations, {best.reason})",
                  markup=False)
    for name, value in as_mapping(best.best_weights).items():
        console.print(f"  {name:<10} {value:+.3f}")
    console.print(f"stored in {store}", markup=False)


@runs_app.command("list")
def runs_list(store: Path = typer.Option(..., "--store", help="The experiment store (opened read-only).")) -> None:
    """The experiments in a store (with their ids, for 'report --experiment'), then one line per run."""
    from rescuebots.store import Store

    with Store(store, readonly=True) as st:
        exps = st.experiment_list()
        runs = st.runs()
        sessions = {e["key"]: st.sessions(e["key"]) for e in exps}
    for e in exps:
        se = e["settings"]
        what = ", ".join([f"{k} {se[k]}" for k in ("preset", "suite", "optimizer", "seed", "parent") if k in se] + [f"regime {regime_text(se)}"])
        ses = sessions[e["key"]]
        wall = f"; {sum(x['elapsed'] for x in ses):,.0f} s in {len(ses)} session{'s' if len(ses) != 1 else ''}" if ses else ""
        console.print(f"experiment {e['key']}  {e['kind']:<20} {what}{wall}", markup=False)
    for r in runs:
        se = r["settings"]
        best = "" if r["best_score"] is None else f"best {r['best_score']:,.1f}"
        console.print(f"{r['id']:>4}  {se['optimizer']:<6} {se['suite']:<10} conflicts {'on ' if se['conflicts'] else 'off'}  regime {regime_text(se)}  "
                      f"run {r['idx'] + 1}/{se['runs']}  {r['status']:<8} {r['generations']:>4} generations  {best}  "
                      f"(experiment {r['experiment']})", markup=False)


@runs_app.command("show")
def runs_show(
    run_id: int = typer.Argument(..., min=0, max=MAX_SEED, help="The run's id (see 'runs list')."),
    store: Path = typer.Option(..., "--store", help="The experiment store (opened read-only)."),
    as_json: bool = typer.Option(False, "--json", help="Print as JSON."),
) -> None:
    """A run's settings, seed, versions, result and score by generation."""
    from rescuebots.model.weights import as_mapping
    from rescuebots.scenarios.regimes import stored_regime
    from rescuebots.store import Store

    with Store(store, readonly=True) as st:
        r = st.get_run(run_id)
        gens = st.generations(run_id)
    if as_json:
        print_json(r | {"regime": stored_regime(r["settings"]), "generations_detail": gens})
        return
    console.print(f"run {r['id']} ({r['status']}), seed {r['seed']}, versions {r['versions']}", markup=False)
    console.print(f"regime: {regime_text(r['settings'])}", markup=False)
    console.print(f"settings: {r['settings']}", markup=False)
    for g in gens:
        console.print(f"  generation {g['gen']:>3}: best {g['best']:,.1f}  mean {g['mean']:,.1f}  ({g['wall_s']:.2f} s)")
    if r["best_weights"]:
        console.print(f"best score {r['best_score']:,.1f}: " + ", ".join(f"{k} {v:+.3f}" for k, v in as_mapping(r["best_weights"]).items()))


@runs_app.command("export")
def runs_export(
    store: Path = typer.Option(..., "--store", help="The experiment store (opened read-only)."),
    out: Path = typer.Option(..., "--out", help="Folder for the CSV files: new, empty, or an earlier export (replaced)."),
) -> None:
    """Write the store's tables as CSV files."""
    from rescuebots.fileio import write_folder
    from rescuebots.store import Store

    with Store(store, readonly=True) as st:
        names: list[str] = []
        write_folder(out, lambda tmp: names.extend(f.name for f in st.export_csv(tmp)), kind="tables")
    console.print(f"wrote {', '.join(names)} to {out}", markup=False)


def register(app: typer.Typer) -> None:
    """Add the commands to ``app``."""
    app.command("optimize")(optimize)
    app.add_typer(runs_app, name="runs")
