"""Reading and writing scenario files (YAML or JSON), strictly, and exporting the JSON Schema.

Every failure is a :class:`~rescuebots.errors.RescueError` of one line:
``FILE: FIELD.PATH: what is wrong``. Duplicate keys are refused in both formats (YAML's loader
and JSON's parser would otherwise keep the last one silently).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from rescuebots.errors import RescueError, field_path
from rescuebots.model.scenario import Scenario, _LocatedError


class _StrictLoader(yaml.SafeLoader):
    """A safe YAML loader that refuses duplicate keys."""


def _mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
    seen: set[Any] = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            mark = key_node.start_mark
            raise RescueError(f"duplicate key {key!r} at line {mark.line + 1}; keep one of them", field=None)
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def _json_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise RescueError(f"duplicate key {k!r}; keep one of them")
        out[k] = v
    return out


def _reject_constant(name: str) -> float:
    raise RescueError(f"{name} is not a number; use a finite value")


def parse_text(text: str, source: str, fmt: str | None = None) -> Any:
    """Parse YAML or JSON text into plain data.

    Args:
        text: The file's contents.
        source: Name used in error messages (usually the path).
        fmt: ``"yaml"`` or ``"json"``; by default guessed from ``source``'s suffix (YAML otherwise).

    Raises:
        RescueError: on a syntax error or a duplicate key.
    """
    fmt = fmt or ("json" if source.lower().endswith(".json") else "yaml")
    try:
        if fmt == "json":
            return json.loads(text, object_pairs_hook=_json_pairs, parse_constant=_reject_constant)
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except RescueError as e:
        raise RescueError(e.detail, source=source) from None
    except json.JSONDecodeError as e:
        raise RescueError(f"not valid JSON: {e.msg} at line {e.lineno} column {e.colno}", source=source) from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise RescueError(f"not valid YAML: {problem}{where}", source=source) from None


def read_text(path: str | Path) -> str:
    """Read a text file, turning I/O problems into a one-line :class:`RescueError`."""
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise RescueError("no such file; check the path", source=str(p)) from None
    except IsADirectoryError:
        raise RescueError("is a folder, not a file", source=str(p)) from None
    except UnicodeDecodeError:
        raise RescueError("is not UTF-8 text", source=str(p)) from None
    except OSError as e:
        raise RescueError(f"cannot be read ({e.strerror})", source=str(p)) from None


def _friendly(err: dict[str, Any]) -> tuple[tuple[object, ...], str]:
    loc = tuple(x for x in err.get("loc", ()) if x not in ("circle", "rect"))
    ctx = err.get("ctx") or {}
    inner = ctx.get("error")
    if isinstance(inner, _LocatedError):
        return inner.loc, inner.message
    kind = err.get("type", "")
    value = err.get("input")
    shown = repr(value) if not isinstance(value, (dict, list)) else type(value).__name__
    if kind == "extra_forbidden":
        return loc, "unknown key; remove it or check its spelling"
    if kind == "missing":
        return loc, "required field is missing; add it"
    if kind in ("finite_number",) or (isinstance(value, float) and not math.isfinite(value)):
        return loc, f"must be a finite number (got {shown})"
    if kind == "union_tag_invalid" or kind == "union_tag_not_found":
        return loc, "shape must be 'circle' or 'rect'"
    msg = err.get("msg", "invalid value")
    if kind == "value_error":
        msg = msg.removeprefix("Value error, ")
        return loc, msg
    return loc, f"{msg[0].lower() + msg[1:]} (got {shown})"


def validation_error(e: ValidationError, source: str) -> RescueError:
    """Turn pydantic's error into our one-line error about its first problem."""
    errs = e.errors()
    loc, msg = _friendly(errs[0])
    more = f" (and {len(errs) - 1} more problem{'s' if len(errs) > 2 else ''})" if len(errs) > 1 else ""
    return RescueError(msg + more, source=source, field=field_path(loc))


def scenario_from_data(data: Any, source: str = "<data>") -> Scenario:
    """Validate plain data (as parsed from a file) into a :class:`Scenario`.

    Raises:
        RescueError: naming ``source`` and the field path of the first problem.
    """
    if not isinstance(data, dict):
        raise RescueError(f"a scenario must be a mapping of keys to values, not {type(data).__name__}", source=source)
    try:
        return Scenario.model_validate(data)
    except ValidationError as e:
        raise validation_error(e, source) from None
    except _LocatedError as e:  # raised outside pydantic's wrapping
        raise RescueError(e.message, source=source, field=field_path(e.loc)) from None


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file (``.yaml``, ``.yml`` or ``.json``)."""
    src = str(path)
    return scenario_from_data(parse_text(read_text(path), src), src)


def to_data(model: BaseModel) -> dict[str, Any]:
    """Plain data of a model, defaults left out, in field order: what the files hold."""
    return model.model_dump(mode="json", exclude_defaults=True)


def dump_scenario(s: Scenario, fmt: str = "yaml") -> str:
    """Serialise a scenario; reading the text back gives an equal scenario (lossless)."""
    data = to_data(s)
    data["name"] = s.name  # always written, even where it equals nothing by default
    if fmt == "json":
        return json.dumps(data, indent=2) + "\n"
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


def save_scenario(s: Scenario, path: str | Path) -> Path:
    """Write a scenario to ``path``; the format follows the suffix (``.json`` or YAML)."""
    from rescuebots.fileio import atomic_write

    p = Path(path)
    text = dump_scenario(s, "json" if p.suffix.lower() == ".json" else "yaml")
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise RescueError(f"cannot be written ({e.strerror})", source=str(p)) from None
    return atomic_write(p, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def scenario_schema() -> dict[str, Any]:
    """The JSON Schema of the scenario format, for editors."""
    schema = Scenario.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "rescuebots scenario"
    return schema
