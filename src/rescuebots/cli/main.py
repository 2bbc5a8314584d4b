"""The ``rescuebots`` command. Bad input prints one line and exits with code 2, never a traceback."""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from typing import Iterator, Sequence

import typer

try:  # Typer >= 0.20 vendors click
    from typer._click import exceptions as _cx
except ImportError:  # pragma: no cover - older Typer
    from click import exceptions as _cx

_ABORT = getattr(_cx, "Abort", KeyboardInterrupt)

from rescuebots import __version__
from rescuebots.cli import scenarios
from rescuebots.errors import RescueError


# ---- help that reads well --------------------------------------------------------------------------

def _policies() -> str:
    from rescuebots.engine.api import ALLOCATORS

    return ", ".join(ALLOCATORS)


def _arms() -> str:
    from rescuebots.experiment.compare.spec import ARMS

    return ", ".join(ARMS)


def _studies() -> str:
    from rescuebots.experiment.study.spec import shipped

    names = list(shipped())
    full = [n for n in names if not n.endswith("-quick")]
    if set(names) == set(full) | {f"{n}-quick" for n in full}:
        return ", ".join(full) + ", and their -quick versions"
    return ", ".join(names)


def _reported() -> str:
    from rescuebots.runs.kinds import kinds

    names = [f"{'an' if k.one[0] in 'aeiou' else 'a'} {k.one}" for k in kinds(reported=True)]
    return ", ".join(names[:-1]) + " or " + names[-1] if len(names) > 1 else names[0]


def _schemas() -> str:
    from rescuebots.runs.kinds import kinds

    return ", ".join(k.name for k in kinds() if k.schema)


def _regimes() -> str:
    from rescuebots.scenarios.regimes import get_regime, regime_names

    return "; ".join(get_regime(n).describe() for n in regime_names())


#: Lists in the help drawn from the registries when the help is shown (the engine's allocation
#: policies, a comparison's arms, the shipped studies, the regimes, the kinds of experiment with a
#: report and with a settings schema), so they are never out of date.
HELP_LISTS = {"{policies}": _policies, "{arms}": _arms, "{studies}": _studies, "{regimes}": _regimes, "{reported}": _reported,
              "{schemas}": _schemas}


def fill_help(text: str | None) -> str | None:
    """``text`` with its :data:`HELP_LISTS` filled in, and each paragraph on one line (the help
    wraps it to the terminal; a paragraph opening with ``\\b`` is kept as written)."""
    import inspect

    if not text:
        return text
    for token, make in HELP_LISTS.items():
        if token in text:
            text = text.replace(token, make())
    return "\n\n".join(p if p.startswith("\b") else " ".join(p.split()) for p in inspect.cleandoc(text).split("\n\n"))


def _no_type(ctx: object = None) -> None:  # noqa: ARG001
    return None


def _tidy(cmd: typer.core.TyperCommand | typer.core.TyperGroup, ctx: object) -> None:
    """Fill ``cmd``'s help and its parameters' (:func:`fill_help`), and drop the type Typer's help
    shows where it says nothing: ``<bool>`` beside a flag (which takes no value) and
    ``<list[str]>`` beside an argument taking several (its name already ends in ``...``)."""
    cmd.help = fill_help(cmd.help)
    for p in cmd.get_params(ctx):
        p.help = fill_help(getattr(p, "help", None))
        if getattr(p, "is_flag", False) or (getattr(p, "param_type_name", "") == "argument" and p.nargs != 1):
            p.display_type_rich = _no_type  # read by the help alone


class HelpCommand(typer.core.TyperCommand):
    """A command whose help reads well (see :func:`_tidy`)."""

    def format_help(self, ctx, formatter):  # noqa: ANN001, ANN201
        _tidy(self, ctx)
        return super().format_help(ctx, formatter)


class HelpGroup(typer.core.TyperGroup):
    """A group whose help reads well, its list of commands included: each with the first paragraph
    of its help, on one line."""

    def format_help(self, ctx, formatter):  # noqa: ANN001, ANN201
        _tidy(self, ctx)
        for name in self.list_commands(ctx):
            sub = self.get_command(ctx, name)
            if sub is not None and not sub.short_help and sub.help:
                sub.short_help = (fill_help(sub.help) or "").split("\n\n")[0]
        return super().format_help(ctx, formatter)


def _help_classes(t: typer.Typer) -> None:
    """Give every command and group of ``t`` (recursively) the help of :class:`HelpCommand` and
    :class:`HelpGroup`, unless it has a class of its own."""
    for c in t.registered_commands:
        if c.cls in (None, typer.core.TyperCommand):
            c.cls = HelpCommand
    for g in t.registered_groups:
        if isinstance(g.cls, typer.models.DefaultPlaceholder) or g.cls in (None, typer.core.TyperGroup):
            g.cls = HelpGroup
        if g.typer_instance is not None:
            _help_classes(g.typer_instance)


app = typer.Typer(
    cls=HelpGroup,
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
    from rescuebots.cli import landscape as landscape_cli
    from rescuebots.cli import optimizers as optimizers_cli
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
    landscape_cli.register(app)
    optimizers_cli.register(app)
    _help_classes(app)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns (and, as a script, exits with) the exit code."""
    _register()
    args = list(argv) if argv is not None else sys.argv[1:]
    from rescuebots.cli.common import forget_writing

    forget_writing()
    with _signals():
        try:
            rv = app(args=args, standalone_mode=False, prog_name="rescuebots")
        except _cx.UsageError as e:
            if _received:
                return _exit(_interrupted(args), argv)
            hint = f" (see 'rescuebots {e.ctx.command_path.split(' ', 1)[1]} --help')" if e.ctx and " " in e.ctx.command_path else " (see 'rescuebots --help')"
            sys.stderr.write(f"rescuebots: error: {' '.join(e.format_message().split())}{hint}\n")
            return _exit(2, argv)
        except RescueError as e:
            if _received:  # a store's write cut short by the interrupt: the interrupt is the news
                return _exit(_interrupted(args), argv)
            sys.stderr.write(f"rescuebots: error: {e}\n")
            return _exit(2, argv)
        except (_ABORT, KeyboardInterrupt):
            return _exit(_interrupted(args), argv)
        except BrokenPipeError:  # output piped into a reader that stopped (head, less)
            return _exit(0, argv)
        except BaseException:
            if _received:  # whatever the interrupt broke on its way out
                return _exit(_interrupted(args), argv)
            raise
    if _received:  # Typer turns an interrupt into exit code 130, silently
        return _exit(_interrupted(args), argv)
    code = rv if isinstance(rv, int) else 0
    return _exit(code, argv)


#: The signal that interrupted the running command (SIGINT or SIGTERM), once one has.
_received: int | None = None


def _on_signal(signum: int, frame: object) -> None:  # noqa: ARG001
    """Ctrl-C and SIGTERM both unwind the command as an interrupt does: an open store rolls back
    its transaction in flight (every committed generation or chunk stays) and is closed."""
    global _received
    if _received is None:
        _received = signum
    raise KeyboardInterrupt


@contextlib.contextmanager
def _signals() -> Iterator[None]:
    """Handle SIGINT and SIGTERM with :func:`_on_signal` while a command runs (in the main thread
    only; a signal the caller set to be ignored, as a shell does for background jobs, stays ignored)."""
    global _received
    _received = None
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = {}
    for sig, default in ((signal.SIGINT, signal.default_int_handler), (signal.SIGTERM, signal.SIG_DFL)):
        if signal.getsignal(sig) is default:
            old[sig] = signal.signal(sig, _on_signal)
    try:
        yield
    finally:
        for sig, handler in old.items():
            signal.signal(sig, handler)


def _interrupted(args: list[str]) -> int:
    """Say, in one line, that the command was interrupted, and for a command writing a store, which
    store keeps its work and the command that resumes it; return 130 (SIGINT) or 143 (SIGTERM)."""
    import shlex

    from rescuebots.cli.common import store_being_written

    signum = _received or signal.SIGINT
    what = "interrupted" + (" (SIGTERM)" if signum == signal.SIGTERM else "")
    store = store_being_written()
    if store is None:
        sys.stderr.write(f"rescuebots: {what}\n")
    else:
        again = shlex.join(["rescuebots", *args, *([] if "--resume" in args else ["--resume"])])
        sys.stderr.write(f"rescuebots: {what}; the store {store} keeps the work finished so far; resume with: {again}\n")
    sys.stderr.flush()
    return 128 + int(signum)


def _exit(code: int, argv: Sequence[str] | None) -> int:
    if argv is None:
        sys.exit(code)
    return code


if __name__ == "__main__":
    main()
