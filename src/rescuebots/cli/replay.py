"""``rescuebots replay``: a mission as an animated GIF or MP4, or an interactive HTML viewer."""

from __future__ import annotations

from pathlib import Path

import typer

from rescuebots.cli.common import MAX_SEED, MAX_TRIAL, console, fail, prepare_engine, regime_option
from rescuebots.cli.engine import WEIGHTS_HELP, allocator_option
from rescuebots.fileio import check_output_file


def replay(
    scenario: str = typer.Argument(..., help="A scenario file, 'cart', or a shipped scenario's name."),
    out: Path = typer.Option(..., "--out", help="OUT.gif, OUT.mp4 (needs ffmpeg) or OUT.html (a self-contained viewer)."),
    weights: str = typer.Option("intuitive", "--weights", help=WEIGHTS_HELP),
    no_conflicts: bool = typer.Option(False, "--no-conflicts", help="Busy robots never leave their task; no aid calls."),
    allocator: str = allocator_option(),
    regime: str = regime_option(),
    seed: int = typer.Option(0, "--seed", min=0, max=MAX_SEED, help="The seed."),
    trial: int = typer.Option(0, "--trial", min=0, max=MAX_TRIAL, help="The trial number."),
) -> None:
    """Run one mission and draw it."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    from rescuebots.engine.api import run_mission
    from rescuebots.model.weights import load_weights
    from rescuebots.scenarios.library import load_named_scenario
    from rescuebots.scenarios.regimes import get_regime

    suffix = out.suffix.lower()
    if suffix not in (".gif", ".mp4", ".html"):
        raise fail("must end in .gif, .mp4 or .html", source=str(out), field="--out")
    check_output_file(out, "--out")
    sc = get_regime(regime).apply(load_named_scenario(scenario))
    prepare_engine()
    res = run_mission(sc, load_weights(weights), conflicts=not no_conflicts, seed=seed, trial=trial, trace=True, allocator=allocator)
    from rescuebots.viz.scene import scene

    if suffix == ".html":
        from rescuebots.viz.viewer import MAX_FRAMES, write_viewer

        write_viewer(scene(res, sc, MAX_FRAMES), out)
    else:
        import shutil

        from rescuebots.viz.replay import MAX_FRAMES as GIF_FRAMES, write_animation

        if suffix == ".mp4" and shutil.which("ffmpeg") is None:
            raise fail("writing .mp4 needs ffmpeg, which is not installed (apt-get install ffmpeg); or write .gif or .html", source=str(out))
        with Progress(TextColumn("rendering"), BarColumn(), MofNCompleteColumn(), TextColumn("frames"), console=console) as bar:
            task = bar.add_task("frames", total=None)
            write_animation(scene(res, sc, GIF_FRAMES), out, progress=lambda d, n: bar.update(task, completed=d, total=n))
    console.print(f"{sc.name} (regime {regime}): {res.steps} steps, score {res.score}; written to {out}", markup=False)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("replay")(replay)
