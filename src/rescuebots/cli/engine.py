"""Engine commands (run, evaluate, bench); registered on the root app."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    """Add the engine's commands to ``app``."""
