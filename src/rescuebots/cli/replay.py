"""``rescuebots replay``: a mission as an animated GIF or MP4, or an interactive HTML viewer; with
``--compare A B``, two missions of one scenario, seed and trial side by side in one viewer."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

import typer

from rescuebots.cli.common import MAX_SEED, MAX_TRIAL, console, fail, prepare_engine, regime_option
from rescuebots.cli.engine import WEIGHTS_HELP, allocator_option
from rescuebots.fileio import check_output_file

#: The settings a side of ``--compare`` may set, in the order a label names them.
COMPARE_KEYS = ("allocator", "weights", "regime", "conflicts")
COMPARE_HELP = (
    "Two missions side by side (OUT must be .html), on the same seed and trial, scrubbed together, the first step "
    "at which they differ marked. A and B each set one or more of allocator=, weights=, regime=, conflicts=on|off, "
    "joined by commas (e.g. --compare allocator=greedy allocator=immune, or --compare regime=paper "
    "regime=extended,conflicts=off); a bare allocator, weight set or regime name is enough (--compare greedy immune). What a side "
    "does not set comes from --allocator, --weights, --regime and --no-conflicts.")
_EXAMPLE = "e.g. --compare allocator=greedy allocator=immune"


def _kinds() -> dict[str, list[str]]:
    """The names a bare ``--compare`` value may be, by setting."""
    from rescuebots.engine.api import ALLOCATORS
    from rescuebots.model.weights import NAMED
    from rescuebots.scenarios.regimes import regime_names

    return {"allocator": list(ALLOCATORS), "weights": list(NAMED), "regime": regime_names(), "conflicts": ["on", "off"]}


def parse_compare_side(text: str, base: dict[str, str]) -> dict[str, str]:
    """One side of ``--compare``: ``base`` (the command's own settings) with what ``text`` sets.

    Args:
        text: ``KEY=VALUE`` items (keys of :data:`COMPARE_KEYS`) or bare names, joined by commas.
        base: The settings of the command's options: allocator, weights, regime, conflicts (on, off).

    Returns:
        The side's settings, every key of :data:`COMPARE_KEYS` set.

    Raises:
        RescueError: (``--compare``) an empty item, an unknown key or name, a key set twice, or an
            unknown allocator, regime or conflict switch.
    """
    kinds = _kinds()
    out = dict(base)
    seen: set[str] = set()
    items = [t.strip() for t in text.split(",")]
    if not text.strip() or not all(items):
        raise fail(f"{text!r} has an empty setting; give KEY=VALUE items joined by commas ({_EXAMPLE})", field="--compare")
    for item in items:
        if "=" in item:
            key, value = (v.strip() for v in item.split("=", 1))
            if key not in COMPARE_KEYS:
                raise fail(f"unknown setting {key!r} in {text!r}; use {', '.join(k + '=' for k in COMPARE_KEYS)} ({_EXAMPLE})",
                           field="--compare")
            if key != "weights" and value not in kinds[key]:
                raise fail(f"unknown {key} {value!r} in {text!r}; choose one of {', '.join(kinds[key])}", field="--compare")
            if not value:
                raise fail(f"{item!r} gives no value; {_EXAMPLE}", field="--compare")
        else:
            hits = [k for k in ("allocator", "weights", "regime") if item in kinds[k]]
            if not hits:
                raise fail(f"{item!r} is not an allocation policy ({', '.join(kinds['allocator'])}), a weight set "
                           f"({', '.join(kinds['weights'])}) or a regime ({', '.join(kinds['regime'])}); give KEY=VALUE "
                           f"for anything else, e.g. weights=my-weights.yaml", field="--compare")
            key, value = hits[0], item
        if key in seen:
            raise fail(f"{text!r} sets {key} twice; give each setting once per side", field="--compare")
        seen.add(key)
        out[key] = value
    return out


def compare_labels(a: dict[str, str], b: dict[str, str]) -> tuple[str, str]:
    """Each side's label: the settings in which the two differ (``allocator=greedy``)."""
    keys = [k for k in COMPARE_KEYS if a[k] != b[k]]
    return tuple(",".join(f"{k}={side[k]}" for k in keys) for side in (a, b))  # type: ignore[return-value]


def replay(
    scenario: str = typer.Argument(..., help="A scenario file, 'cart', or a shipped scenario's name."),
    out: Path = typer.Option(..., "--out", help="OUT.gif, OUT.mp4 (needs ffmpeg) or OUT.html (a self-contained viewer)."),
    weights: str = typer.Option("intuitive", "--weights", help=WEIGHTS_HELP),
    no_conflicts: bool = typer.Option(False, "--no-conflicts", help="Busy robots never leave their task; no aid calls."),
    allocator: str = allocator_option(),
    regime: str = regime_option(),
    seed: int = typer.Option(0, "--seed", min=0, max=MAX_SEED, help="The seed."),
    trial: int = typer.Option(0, "--trial", min=0, max=MAX_TRIAL, help="The trial number."),
    compare: Optional[tuple[str, str]] = typer.Option(None, "--compare", metavar="A B", show_default=False, help=COMPARE_HELP),
) -> None:
    """Run one mission and draw it (or two, side by side, with --compare)."""
    from rescuebots.scenarios.library import load_named_scenario

    suffix = out.suffix.lower()
    if suffix not in (".gif", ".mp4", ".html"):
        raise fail("must end in .gif, .mp4 or .html", source=str(out), field="--out")
    sides = None
    if compare is not None:
        if suffix != ".html":
            raise fail(f"draws two missions in the HTML viewer only; give --out {out.with_suffix('.html').name}", field="--compare")
        base = {"allocator": allocator, "weights": weights, "regime": regime, "conflicts": "off" if no_conflicts else "on"}
        sides = [parse_compare_side(compare[0], base), parse_compare_side(compare[1], base)]
        if sides[0] == sides[1]:
            which = ",".join(f"{k}={sides[0][k]}" for k in COMPARE_KEYS)
            raise fail(f"A and B are the same mission ({which}); change a setting of one of them ({_EXAMPLE})", field="--compare")
    check_output_file(out, "--out")
    base_sc = load_named_scenario(scenario)
    if sides is not None:
        _replay_compare(base_sc, sides, seed, trial, out)
        return
    from rescuebots.engine.api import run_mission
    from rescuebots.model.weights import load_weights
    from rescuebots.scenarios.regimes import get_regime

    sc = get_regime(regime).apply(base_sc)
    w = load_weights(weights)
    prepare_engine()
    res = run_mission(sc, w, conflicts=not no_conflicts, seed=seed, trial=trial, trace=True, allocator=allocator)
    from rescuebots.viz.scene import scene

    if suffix == ".html":
        from rescuebots.viz.viewer import MAX_FRAMES, write_viewer

        write_viewer(scene(res, sc, MAX_FRAMES), out)
    else:
        import shutil

        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

        from rescuebots.viz.replay import MAX_FRAMES as GIF_FRAMES, write_animation

        if suffix == ".mp4" and shutil.which("ffmpeg") is None:
            raise fail("writing .mp4 needs ffmpeg, which is not installed (apt-get install ffmpeg); or write .gif or .html", source=str(out))
        with Progress(TextColumn("rendering"), BarColumn(), MofNCompleteColumn(), TextColumn("frames"), console=console) as bar:
            task = bar.add_task("frames", total=None)
            write_animation(scene(res, sc, GIF_FRAMES), out, progress=lambda d, n: bar.update(task, completed=d, total=n))
    console.print(f"{sc.name} (regime {regime}): {res.steps} steps, score {res.score}; written to {out}", markup=False)


def _replay_compare(base_sc: Any, sides: list[dict[str, str]], seed: int, trial: int, out: Path) -> None:
    """Run the two missions of ``--compare`` (same scenario, seed and trial) and write their viewer."""
    import numpy as np

    from rescuebots.engine.api import run_mission
    from rescuebots.errors import RescueError
    from rescuebots.model.weights import load_weights
    from rescuebots.scenarios.regimes import get_regime
    from rescuebots.viz.scene import divergence, sample_steps, scene
    from rescuebots.viz.viewer import MAX_FRAMES, page_data, write_viewer

    runs = []
    for side in sides:
        try:
            w = load_weights(side["weights"])
        except RescueError as e:
            raise fail(e.detail, source=e.source, field="--compare") from None
        runs.append((get_regime(side["regime"], field="--compare").apply(base_sc), w))
    prepare_engine()
    results = [run_mission(sc, w, conflicts=side["conflicts"] == "on", seed=seed, trial=trial, trace=True, allocator=side["allocator"])
               for (sc, w), side in zip(runs, sides)]
    first = divergence(results[0].trace, results[1].trace)
    steps = sample_steps(max(r.steps for r in results), MAX_FRAMES)
    extra = [r.steps for r in results] + ([] if first is None else [max(0, first - 1), first])
    steps = np.unique(np.concatenate([steps, np.array(extra, dtype=np.int64)]))
    labels = compare_labels(*sides)
    scenes = [scene(r, sc, MAX_FRAMES, steps=steps, label=lab) for r, (sc, _), lab in zip(results, runs, labels)]
    write_viewer(page_data(scenes, first), out)
    for r, lab in zip(results, labels):
        console.print(f"{base_sc.name} ({lab}): {r.steps} steps, score {r.score}" + ("" if r.completed else f", failed ({r.failure})"),
                      markup=False)
    what = "the two missions are the same" if first is None else f"they first differ at step {first}"
    console.print(f"{what}; written to {out}", markup=False)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("replay")(replay)
