"""Helpers shared by the command-line modules: console output and one-line errors."""

from __future__ import annotations

import json
import sys
from typing import Any

from rich.console import Console

from rescuebots.errors import RescueError

console = Console(highlight=False, soft_wrap=True)
err_console = Console(stderr=True, highlight=False, soft_wrap=True)


def fail(message: str, *, source: str | None = None, field: str | None = None) -> RescueError:
    """Build the one-line error for bad command-line input (raise the result)."""
    return RescueError(message, source=source, field=field)


def print_json(obj: Any) -> None:
    """Print an object as JSON on standard output (no colour, no wrapping)."""
    sys.stdout.write(json.dumps(obj, indent=2, sort_keys=False) + "\n")
