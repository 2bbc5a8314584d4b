"""The package's one documented error type.

Every problem with user input (a scenario file, a weight set, a command-line option) is raised as a
:class:`RescueError` whose message is one line naming the file, the field and the fix. The command
line prints that line and exits with code 2; it never shows a traceback for one.
"""

from __future__ import annotations


class RescueError(Exception):
    """Bad input or an impossible request, explained in one line.

    Args:
        message: What is wrong and how to fix it, on one line.
        source: The file (or other source) the problem is in, if any; prefixed to the message.
        field: The field path inside the source (like ``robots[2].capacity``), if any.
    """

    def __init__(self, message: str, *, source: str | None = None, field: str | None = None) -> None:
        self.source = _printable(source)
        self.field = _printable(field)
        self.detail = " ".join(str(message).split())
        parts = [p for p in (self.source, self.field) if p]
        super().__init__(": ".join([*parts, self.detail]))


def _printable(text: str | None) -> str | None:
    """``text`` as is when printable on one line, else its escaped repr (a key may hold a newline)."""
    if text is None or text.isprintable():
        return text
    return repr(text)


def field_path(loc: tuple[object, ...] | list[object]) -> str:
    """Format a location tuple as a field path.

    Args:
        loc: Keys and indices, like ``("robots", 2, "capacity")``.

    Returns:
        The path as ``robots[2].capacity``.
    """
    out = ""
    for item in loc:
        if isinstance(item, int):
            out += f"[{item}]"
        else:
            out += ("." if out else "") + str(item)
    return out or "(top level)"
