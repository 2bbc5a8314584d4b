"""``rescuebots scenarios ...``: list, export, validate, generate, show, bound and schema."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import List, Optional

import typer

from rich.markup import escape

from rescuebots.cli.common import console, err_console, fail, print_json
from rescuebots.errors import RescueError

app = typer.Typer(help="Scenario files: the shipped suites, validation, generation and the format's schema.", no_args_is_help=True)


@app.command("list")
def list_() -> None:
    """List the shipped suites and their scenarios."""
    from rescuebots.scenarios.library import load_suite, shipped_suites

    for name in shipped_suites():
        suite = load_suite(name)
        console.print(f"[bold]{name}[/bold]: {len(suite)} scenario{'s' if len(suite) != 1 else ''}")
        console.print("  " + " ".join(suite.names))


@app.command("export")
def export(
    suite: str = typer.Argument(..., help="A shipped suite (paper50, test50, smoke, cart), a folder or a file."),
    out: Path = typer.Option(..., "--out", help="Folder for the scenario files: new, empty, or an earlier export (replaced)."),
    fmt: str = typer.Option("yaml", "--format", help="yaml or json."),
) -> None:
    """Write a suite's scenarios as files, one per scenario."""
    from rescuebots.fileio import check_output_folder, write_folder
    from rescuebots.model.io import save_scenario
    from rescuebots.scenarios.library import load_suite

    if fmt not in ("yaml", "json"):
        raise fail("must be yaml or json", field="--format")
    check_output_folder(out, kind="scenarios")
    s = load_suite(suite)

    def fill(tmp: Path) -> None:
        for sc in s.scenarios:
            save_scenario(sc, tmp / f"{sc.name}.{fmt}")

    write_folder(out, fill, kind="scenarios")
    console.print(f"wrote {len(s)} scenario files to {out}", markup=False)


@app.command("validate")
def validate(paths: List[Path] = typer.Argument(..., help="Scenario files or folders of them.")) -> None:
    """Check scenario files; print one line per file. Exit code 2 if any is invalid."""
    from rescuebots.model.io import load_scenario
    from rescuebots.scenarios.library import SCENARIO_SUFFIXES, check_distinct_names

    files: list[tuple[Path, Path | None]] = []  # (file, the suite folder it was found in)
    for p in paths:
        if p.is_dir():
            found = sorted(f for f in p.iterdir() if f.suffix.lower() in SCENARIO_SUFFIXES and f.stem != "suite")
            if not found:
                raise fail("folder holds no .yaml, .yml or .json scenario files", source=str(p))
            files += [(f, p) for f in found]
        else:
            files.append((p, None))
    bad = 0
    named: dict[tuple[Path, str], Path] = {}  # the files of one folder are one suite: their names must differ
    for f, folder in files:
        try:
            s = load_scenario(f)
            if folder is not None and (folder, s.name) in named:
                check_distinct_names([named[(folder, s.name)], f], [s, s])
            if folder is not None:
                named[(folder, s.name)] = f
            console.print(f"ok: {f} ({s.name}: {len(s.robots)} robots, {len(s.parts)} parts)", markup=False)
        except RescueError as e:
            bad += 1
            err_console.print(f"invalid: {e}", markup=False)
    if bad:
        raise typer.Exit(2)


@app.command("generate")
def generate(
    count: int = typer.Option(..., "--count", min=1, max=10000, help="How many scenarios."),
    seed: int = typer.Option(0, "--seed", min=0, max=2**63 - 1, help="The generator's seed."),
    out: Path = typer.Option(..., "--out", help="Folder for them: new, empty, or an earlier output of this command (replaced)."),
    small: bool = typer.Option(False, "--small", help="Small scenarios, like the smoke suite."),
) -> None:
    """Generate varied, solvable scenarios from a seed, and write them with a manifest."""
    import yaml

    from rescuebots.fileio import write_folder
    from rescuebots.model.io import save_scenario
    from rescuebots.scenarios.generator import generate_suite
    from rescuebots.scenarios.library import SUITES

    cfg = SUITES["smoke"][2] if small else SUITES["paper50"][2]

    def fill(tmp: Path) -> None:
        (tmp / "suite.yaml").write_text(yaml.safe_dump({"name": out.resolve().name, "seed": seed, "count": count, "generator": cfg.to_dict()},
                                                       sort_keys=False))
        for s in generate_suite(seed, count, cfg, prefix=f"gen-{seed}"):
            save_scenario(s, tmp / f"{s.name}.yaml")

    write_folder(out, fill, kind="scenarios")
    console.print(f"wrote {count} scenarios (seed {seed}) to {out}", markup=False)


@app.command("show")
def show(
    scenario: str = typer.Argument(..., help="A scenario file, 'cart', or a shipped scenario's name."),
    as_json: bool = typer.Option(False, "--json", help="Print the scenario as JSON instead."),
) -> None:
    """A readable summary of one scenario."""
    from rescuebots.model.io import to_data
    from rescuebots.scenarios.library import load_named_scenario

    s = load_named_scenario(scenario)
    if as_json:
        print_json(to_data(s) | {"name": s.name})
        return
    console.print(f"[bold]{s.name}[/bold]  {escape(s.description)}")
    console.print(f"world {s.world.width:g} x {s.world.height:g}; goal at ({s.goal.position[0]:g}, {s.goal.position[1]:g}) radius {s.goal.radius:g}")
    console.print(f"debris: {len(s.obstacles)} static, {len(s.dynamic_obstacles)} moving; messages lost with p={s.communication.loss:g}"
                  + (f", range {s.communication.range:g}" if s.communication.range else ", global"))
    console.print(f"limits: {s.limits.step_limit} steps, penalty {s.limits.penalty}; initial priority {s.priority:g}")
    console.print(f"robots ({len(s.robots)}):")
    for r in s.robots:
        console.print(f"  {r.id:<14} {'+'.join(r.capabilities):<16} capacity {r.capacity:<5g} speed {r.speed:<5g} "
                      f"range {r.detection_range:<5g} cost {r.cost:g}  at ({r.position[0]:g}, {r.position[1]:g}) heading {math.degrees(r.heading):.0f} deg")
    console.print(f"parts ({len(s.parts)}):")
    nb: dict[str, list[str]] = {p.id: [] for p in s.parts}
    for a, b in s.edges:
        nb[a].append(b)
        nb[b].append(a)
    for p in s.parts:
        console.print(f"  {p.id:<14} needs {p.capability:<6} weight {p.weight:<5g} effort {p.effort:<5g} at ({p.position[0]:g}, {p.position[1]:g})"
                      + (f"  connects to {', '.join(nb[p.id])}" if nb[p.id] else ""))


@app.command("bound")
def bound(
    spec: str = typer.Argument(..., help="A scenario (file, 'cart' or a shipped scenario's name) or a suite (a shipped suite's name or a folder)."),
    as_json: bool = typer.Option(False, "--json", help="Print the bounds as JSON."),
    exact: bool = typer.Option(False, "--exact", help="Also solve the relaxation in which a robot pushes one part at a time, "
                               "exactly, by MILP (small teams: the 'small' suite; see rescuebots.scenarios.relaxation)."),
) -> None:
    """A lower bound on the steps of any mission on a scenario, whatever the policy (see rescuebots.scenarios.bound)."""
    from rescuebots.scenarios.bound import mission_bound
    from rescuebots.scenarios.library import load_named_scenario, load_suite, shipped_suites
    from rescuebots.scenarios.relaxation import TooLarge, relaxed_bound

    is_suite = spec in shipped_suites() and spec != "cart" or Path(spec).is_dir()
    scenarios = load_suite(spec).scenarios if is_suite else [load_named_scenario(spec)]
    bounds = [mission_bound(s) for s in scenarios]
    relaxed: list = [None] * len(scenarios)
    if exact:
        for i, s in enumerate(scenarios):
            try:
                relaxed[i] = relaxed_bound(s)
            except TooLarge as e:
                if not is_suite:
                    raise
                relaxed[i] = str(e)
    if as_json:
        rows = []
        for b, x in zip(bounds, relaxed):
            row = b.to_dict()
            if exact:
                row["relaxation"] = x.to_dict() if not isinstance(x, str) else {"too_large": x}
            rows.append(row)
        print_json(rows if is_suite else rows[0])
        return
    for b, x in zip(bounds, relaxed):
        steps = "none (a part no coalition moves)" if math.isinf(b.steps) else f"{b.steps:,.0f} steps"
        note = "" if b.feasible else f"; beyond the step limit {b.step_limit:,}: no mission completes"
        console.print(f"{b.scenario}: no mission ends before {steps} (set by part {b.binding}){note}", markup=False)
        if isinstance(x, str):
            console.print(f"  the exact relaxation: not solved ({x.split(': ', 1)[1]})", markup=False)
        elif x is not None:
            console.print(f"  the exact relaxation (a robot pushes one part at a time): no mission ends before {x.steps:,} steps "
                          f"(MILP optimum, {x.variables:,} binaries, {x.seconds:.2f} s)", markup=False)
        if not is_suite:
            for pid, v in b.parts.items():
                console.print(f"  {pid:<14} first move at step {b.first_move[pid]:,.0f} at the earliest, delivered at step {v:,.0f} at the earliest",
                              markup=False)
    if is_suite:
        finite = [b.steps for b in bounds if not math.isinf(b.steps)]
        console.print(f"{spec}: {len(bounds)} scenarios; bound {min(finite):,.0f} to {max(finite):,.0f} steps, "
                      f"summed over the suite {sum(finite):,.0f} (a lower bound on S for a trial that completes every mission)",
                      markup=False)
        solved = [x for x in relaxed if x is not None and not isinstance(x, str)]
        if exact:
            tighter = sum(1 for b, x in zip(bounds, relaxed) if x is not None and not isinstance(x, str) and x.steps > b.steps)
            console.print(f"{spec}: the exact relaxation solved on {len(solved)} of {len(bounds)} scenarios, above the first bound "
                          f"on {tighter} of them; summed over those, {sum(x.steps for x in solved):,} against "
                          f"{sum(x.first_bound for x in solved):,}", markup=False)


@app.command("schema")
def schema(out: Optional[Path] = typer.Option(None, "--out", help="Write to this file instead of standard output.")) -> None:
    """Print the JSON Schema of the scenario format (for editors); ``rescuebots schema`` gives the
    experiments' files' too."""
    from rescuebots.model.io import scenario_schema

    emit_schema(scenario_schema(), out)


def emit_schema(data: dict, out: Optional[Path]) -> None:
    """Print a JSON Schema, or write it to ``out`` sealed (its ``$comment`` names the writer)."""
    from rescuebots.fileio import atomic_write, signature

    if out is None:
        typer.echo(json.dumps(data, indent=2) + "\n", nl=False)
        return
    text = json.dumps({"$comment": f"written by {signature()}"} | data, indent=2) + "\n"  # the seal opens the file
    atomic_write(out, lambda tmp: tmp.write_text(text, encoding="utf-8"), option="--out")
    console.print(f"wrote {out}", markup=False)
