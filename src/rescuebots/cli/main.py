"""The ``rescuebots`` command. Bad input prints one line and exits with code 2, never a traceback."""

from __future__ import annotations

import sys
from typing import Sequence

import typer

try:  # Typer >= 0.20 vendors click
    from typer._click import exceptions as _cx
except ImportError:  # pragma: no cover - older Typer
    from click import exceptions as _cx

_ABORT = getattr(_cx, "Abort", KeyboardInterrupt)

from rescuebots import __version__
from rescuebots.cli import scenarios
from rescuebots.errors import RescueError

app = typer.Typer(
    name="rescuebots",
    help="Immune-inspired multi-robot search and rescue: simulate, evaluate, optimise and reproduce the paper.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
)
app.add_typer(scenarios.app, name="scenarios")


def _version(value: bool) -> None:
    if value:
        typer.echo(f"rescuebots {__version__}")
        raise typer.Exit()


@app.callback()
def _root(version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version.")) -> None:
    """rescuebots: multi-robot search and rescue."""


_registered = False


def _register() -> None:
    """Add the command groups to the app, once (main() may be called many times in one process)."""
    global _registered
    if _registered:
        return
    _registered = True
    from rescuebots.cli import compare as compare_cli
    from rescuebots.cli import engine as engine_cli
    from rescuebots.cli import optimize as optimize_cli
    from rescuebots.cli import replay as replay_cli
    from rescuebots.cli import reproduce as reproduce_cli
    from rescuebots.cli import study as study_cli

    engine_cli.register(app)
    optimize_cli.register(app)
    reproduce_cli.register(app)
    replay_cli.register(app)
    compare_cli.register(app)
    study_cli.register(app)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns (and, as a script, exits with) the exit code."""
    _register()
    try:
        rv = app(args=list(argv) if argv is not None else None, standalone_mode=False, prog_name="rescuebots")
    except _cx.UsageError as e:
        hint = f" (see 'rescuebots {e.ctx.command_path.split(' ', 1)[1]} --help')" if e.ctx and " " in e.ctx.command_path else " (see 'rescuebots --help')"
        sys.stderr.write(f"rescuebots: error: {' '.join(e.format_message().split())}{hint}\n")
        return _exit(2, argv)
    except RescueError as e:
        sys.stderr.write(f"rescuebots: error: {e}\n")
        return _exit(2, argv)
    except _ABORT:
        sys.stderr.write("rescuebots: interrupted\n")
        return _exit(130, argv)
    except BrokenPipeError:  # output piped into a reader that stopped (head, less)
        return _exit(0, argv)
    except KeyboardInterrupt:
        sys.stderr.write("rescuebots: interrupted\n")
        return _exit(130, argv)
    code = rv if isinstance(rv, int) else 0
    return _exit(code, argv)


def _exit(code: int, argv: Sequence[str] | None) -> int:
    if argv is None:
        sys.exit(code)
    return code


if __name__ == "__main__":
    main()
