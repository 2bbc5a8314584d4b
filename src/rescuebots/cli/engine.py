"""Engine commands: ``run`` (one mission), ``evaluate`` (a suite, many trials) and ``bench``."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Optional

import numpy as np
import typer

from rich.markup import escape

from rescuebots.cli.common import (MAX_SEED, MAX_TRIAL, PlainProgress, console, fail, plain_output, prepare_engine, print_json,
                                   progress_columns, regime_option)
from rescuebots.fileio import check_output_file

WEIGHTS_HELP = "A named weight set (intuitive, paper-ga, paper-ga-nocr) or a .yaml/.json weight file."
ALLOCATOR_HELP = ("The allocation policy: immune (the paper's protocol); greedy (each free robot takes the known part it "
                  "reaches soonest); greedy-claim (greedy, and a robot that moves a part alone claims it in one message, so the "
                  "others leave it alone); auction (MURDOCH-style single-item auction, announce-bid-award); cbba (consensus-based bundle "
                  "algorithm, bundles of protocol.bundle_length); oracle (full information: "
                  "centralised, knows every part and the map, matches free robots to parts by travel time; neither optimal nor "
                  "a bound: see 'rescuebots scenarios bound'). All but immune ignore the weights and "
                  "--no-conflicts.")


def allocator_option() -> typer.models.OptionInfo:
    """The ``--allocator`` option every mission command shares."""
    return typer.Option("immune", "--allocator", help=ALLOCATOR_HELP, callback=_check_allocator)


def allocator_label(name: str) -> str:
    """A policy's name as printed: the oracle is marked as the full-information reference it is."""
    from rescuebots.engine.kernel import FULL_INFORMATION

    return f"{name} (full information: it knows every part)" if name in FULL_INFORMATION else name


def _check_allocator(value: str) -> str:
    from rescuebots.engine.api import ALLOCATORS

    if value not in ALLOCATORS:
        raise fail(f"unknown allocation policy {value!r}; choose one of {', '.join(ALLOCATORS)}", field="--allocator")
    return value


def run(
    scenario: str = typer.Argument(..., help="A scenario file, 'cart', or a shipped scenario's name (e.g. paper50-07)."),
    weights: str = typer.Option("intuitive", "--weights", help=WEIGHTS_HELP),
    no_conflicts: bool = typer.Option(False, "--no-conflicts", help="Busy robots never leave their task; no aid calls."),
    allocator: str = allocator_option(),
    regime: str = regime_option(),
    seed: int = typer.Option(0, "--seed", min=0, max=MAX_SEED, help="The seed; with the trial it fixes every random draw."),
    trial: int = typer.Option(0, "--trial", min=0, max=MAX_TRIAL, help="The trial number."),
    as_json: bool = typer.Option(False, "--json", help="Print the result as JSON."),
    trace: Optional[Path] = typer.Option(None, "--trace", help="Write every step and event to this .jsonl file."),
    timeline: Optional[Path] = typer.Option(None, "--timeline", help="Draw the mission over time to this .png file."),
) -> None:
    """Run one mission and summarise it."""
    from rescuebots.engine.api import run_mission
    from rescuebots.model.weights import load_weights
    from rescuebots.scenarios.library import load_named_scenario
    from rescuebots.scenarios.regimes import get_regime

    sc = get_regime(regime).apply(load_named_scenario(scenario))
    w = load_weights(weights)
    if trace is not None:
        check_output_file(trace, "--trace")
    if timeline is not None:
        check_output_file(timeline, "--timeline")
        if timeline.suffix.lower() != ".png":
            raise fail("must end in .png", source=str(timeline), field="--timeline")
    prepare_engine(quiet=as_json)
    res = run_mission(sc, w, conflicts=not no_conflicts, seed=seed, trial=trial, trace=trace is not None or timeline is not None,
                      allocator=allocator)
    if trace is not None:
        from rescuebots.engine.tracefile import write_trace

        write_trace(res, sc, trace, regime=regime)
    if timeline is not None:
        from rescuebots.viz.timeline import draw_timeline

        draw_timeline(res, sc, timeline)
    if as_json:
        print_json(res.to_dict() | {"regime": regime})
        return
    status = "[green]completed[/green]" if res.completed else f"[red]not completed[/red]: {res.failure} (penalty {sc.limits.penalty})"
    console.print(f"[bold]{sc.name}[/bold]: {status} in {res.steps} steps; score {res.score}  "
                  f"(seed {seed}, trial {trial}, allocator {allocator_label(allocator)}, conflicts {'on' if not no_conflicts else 'off'}, weights {escape(weights)}, "
                  f"regime {regime})")
    done = sorted((d, pid) for pid, d in res.delivered.items() if d is not None)
    console.print("delivered: " + (", ".join(f"{pid}@{d}" for d, pid in done) or "none"))
    missing = [pid for pid, d in res.delivered.items() if d is None]
    if missing:
        console.print("not delivered: " + ", ".join(missing))
    console.print("steps per state:")
    for rid, row in res.state_steps.items():
        console.print(f"  {rid:<14} " + "  ".join(f"{k} {v}" for k, v in row.items() if v))
    c = res.counters
    console.print(f"messages: {c['messages_sent']} sent, {c['messages_lost']} lost; calls {c['calls']}, bids {c['bids']}, "
                  f"claims {c['claims']}, aid calls {c['aid_calls']}; conflicts: in-process {c['conflicts_in_process']}, "
                  f"in-bound {c['conflicts_in_bound']}, aiding {c['conflicts_aiding']}; waits abandoned {c['waits_abandoned']}")
    if trace is not None:
        console.print(f"trace written to {trace}", markup=False)
    if timeline is not None:
        console.print(f"timeline drawn to {timeline}", markup=False)


def summary(S: np.ndarray, completed: np.ndarray, failures: np.ndarray) -> dict[str, float]:
    """Distribution of suite scores ``S`` (trials,), the share of missions completed and the failed
    missions by cause (``failures``: codes of :func:`rescuebots.engine.api.failure_codes`)."""
    from rescuebots.engine.api import FAILURE_CAUSES

    return {
        "mean": float(np.mean(S)), "median": float(np.median(S)), "std": float(np.std(S, ddof=1)) if S.size > 1 else 0.0,
        "min": float(np.min(S)), "max": float(np.max(S)), "completed_share": float(np.mean(completed)),
        "failures": {name: int((failures == k).sum()) for k, name in enumerate(FAILURE_CAUSES)},
    }


def evaluate(
    suite: str = typer.Option(..., "--suite", help="A shipped suite (paper50, test50, smoke, cart), a folder or a scenario file."),
    weights: str = typer.Option("intuitive", "--weights", help=WEIGHTS_HELP),
    trials: int = typer.Option(10, "--trials", min=1, max=1_000_000, help="Trials (whole runs of the suite)."),
    no_conflicts: bool = typer.Option(False, "--no-conflicts", help="Busy robots never leave their task; no aid calls."),
    allocator: str = allocator_option(),
    regime: str = regime_option(),
    seed: int = typer.Option(0, "--seed", min=0, max=MAX_SEED, help="The seed."),
    as_json: bool = typer.Option(False, "--json", help="Print the result as JSON, with every trial's score."),
) -> None:
    """Score a suite over many trials and print the distribution of the suite score S."""
    from rich.progress import Progress

    from rescuebots.engine.api import evaluate_packed
    from rescuebots.engine.pack import pack
    from rescuebots.model.weights import as_mapping, load_weights
    from rescuebots.scenarios.library import load_suite
    from rescuebots.scenarios.regimes import get_regime

    s = load_suite(suite)
    w = load_weights(weights)
    packed = pack(list(get_regime(regime).apply_all(s.scenarios)))
    prepare_engine(quiet=as_json)
    t0 = time.perf_counter()
    lines = PlainProgress() if plain_output() and not as_json else None  # rich draws no bar off a terminal: lines instead
    with Progress(*progress_columns("evaluating missions"), console=console if not as_json else None, transient=as_json,
                  disable=as_json or lines is not None) as bar:
        task = bar.add_task("missions", total=trials * len(s))
        if lines is not None:
            lines.start("evaluating missions", trials * len(s))

        def moved(done: int, total: int) -> None:  # noqa: ARG001
            bar.update(task, completed=done)
            if lines is not None:
                lines.update("evaluating missions", done)

        ev = evaluate_packed(packed, w, conflicts=not no_conflicts, trials=trials, seed=seed, allocator=allocator,
                             chunk=max(len(s), 512), progress=moved)
    dt = time.perf_counter() - t0
    S = ev.suite_scores[0]
    stats = summary(S, ev.completed[0], ev.failures[0])
    if as_json:
        print_json({"suite": s.name, "scenarios": len(s), "weights": as_mapping(w), "conflicts": not no_conflicts, "allocator": allocator, "regime": regime,
                    "seed": seed, "trials": trials, **stats, "scores": [int(v) for v in S], "seconds": round(dt, 3)})
        return
    console.print(f"[bold]{escape(s.name)}[/bold] ({len(s)} scenarios), allocator {allocator_label(allocator)}, weights {escape(weights)}, "
                  f"conflicts {'on' if not no_conflicts else 'off'}, regime {regime}, "
                  f"seed {seed}, {trials} trials in {dt:.1f} s")
    console.print(f"suite score S: mean {stats['mean']:.1f}, median {stats['median']:.1f}, std {stats['std']:.1f}, "
                  f"min {stats['min']:.0f}, max {stats['max']:.0f}")
    console.print(f"missions completed within the step limit: {100 * stats['completed_share']:.1f}%"
                  + ("" if stats["completed_share"] == 1.0 else
                     "; failed: " + ", ".join(f"{n} {k}" for k, n in stats["failures"].items() if n)))


def bench(
    trials: int = typer.Option(20, "--trials", min=1, help="Trials of paper50 to time."),
    regime: str = regime_option(),
    as_json: bool = typer.Option(False, "--json", help="Print the figures as JSON."),
) -> None:
    """Measure this machine: robot-steps and missions per second on paper50 (intuitive weights)."""
    from rescuebots.engine.bench import measure

    r = measure(trials=trials, suite="paper50", regime=regime)
    if as_json:
        print_json(r)
        return
    console.print(f"paper50, intuitive weights, regime {regime}, {r['trials']} trials ({r['missions']} missions) on {r['threads']} threads:")
    console.print(f"  {r['robot_steps_per_s']:,.0f} robot-steps/s, {r['missions_per_s']:,.0f} missions/s")
    console.print(f"  first call (compilation, or loading the compiled cache): {r['first_call_s']:.1f} s")


def register(app: typer.Typer) -> None:
    """Add the engine's commands to ``app``."""
    app.command("run")(run)
    app.command("evaluate")(evaluate)
    app.command("bench")(bench)
    app.command("check")(check_cmd)


def check_cmd(
    scenarios: list[str] = typer.Argument(None, help="Scenarios to check (default: cart and smoke-00)."),
    weights: str = typer.Option("intuitive", "--weights", help=WEIGHTS_HELP),
    seed: int = typer.Option(0, "--seed", min=0, max=MAX_SEED, help="The seed."),
    no_python: bool = typer.Option(False, "--no-python", help="Skip the (slower) plain-Python comparison."),
    dask: bool = typer.Option(False, "--dask", help="Also compare with a local Dask cluster."),
    env: bool = typer.Option(False, "--env", help="Also check the learning environment (rescuebots.env): repeats, threads, the immune choice."),
    allocator: str = allocator_option(),
    regime: str = regime_option(),
    as_json: bool = typer.Option(False, "--json", help="Print the results as JSON."),
) -> None:
    """Check that results are bit-identical across repeats, batches, threads, processes and modes.

    Exit code 0 when every check passes, 1 when one fails, 2 for bad input.
    """
    from rescuebots.engine.check import check
    from rescuebots.model.weights import load_weights
    from rescuebots.scenarios.library import load_named_scenario

    names = scenarios or ["cart", "smoke-00"]
    for n in names:  # a bad name or file is refused before anything runs
        load_named_scenario(n)
    prepare_engine(quiet=as_json)
    res = check(names, load_weights(weights), seed=seed, python=not no_python, dask=dask, allocator=allocator, regime=regime)
    if env:
        from rescuebots.env.check import env_checks

        res += env_checks(names, load_weights(weights), seed=seed, regime=regime)
    if as_json:
        print_json([r.__dict__ | {"regime": regime} for r in res])
    else:
        for r in res:
            console.print(f"{'[green]pass[/green]' if r.passed else '[red]FAIL[/red]'}  {r.scenario:<12} {r.check:<36} {r.detail}")
        console.print(f"{sum(r.passed for r in res)} passed, {sum(not r.passed for r in res)} failed (regime {regime})")
    if not all(r.passed for r in res):
        raise typer.Exit(1)
