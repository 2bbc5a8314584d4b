"""Reading an experiment's settings: a preset by name, or a file (YAML or JSON) naming a preset
to start from and the settings it changes."""

from __future__ import annotations

from typing import Any


def read_preset(spec: str, presets: dict[str, dict[str, Any]], default_base: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """A preset by name, or a preset file's ``base`` preset and the settings it overrides (unchecked).

    Returns:
        ``(settings, overrides)``: the named preset's settings with ``preset`` (its name, or the
        file's stem), and the file's other keys (none for a name).

    Raises:
        RescueError: for an unknown name, a file that is missing, unreadable or not a mapping, or
            an unknown ``base``, naming the file and the field.
    """
    from pathlib import Path

    from rescuebots.errors import RescueError
    from rescuebots.model.io import parse_text, read_text

    if spec in presets:
        return dict(presets[spec]) | {"preset": spec}, {}
    p = Path(spec)
    if not p.exists() and p.suffix.lower() not in (".yaml", ".yml", ".json"):
        raise RescueError(f"unknown preset; use one of {', '.join(presets)} or a .yaml/.json file", source=spec, field="--preset")
    data = parse_text(read_text(p), spec)
    if not isinstance(data, dict):
        raise RescueError("a preset file is a mapping of settings", source=spec)
    data = dict(data)
    base = data.pop("base", default_base)
    if not isinstance(base, str) or base not in presets:
        raise RescueError(f"must be one of {', '.join(presets)}", source=spec, field="base")
    return dict(presets[base]) | {"preset": p.stem}, data
