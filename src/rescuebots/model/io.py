"""Reading and writing scenario files (YAML or JSON), strictly, and exporting the JSON Schema.

Every failure is a :class:`~rescuebots.errors.RescueError` of one line:
``FILE: FIELD.PATH: what is wrong``. Duplicate keys are refused in both formats (YAML's loader
and JSON's parser would otherwise keep the last one silently), and so are the structures no
rescuebots file needs and that could exhaust the reader: files over :data:`MAX_BYTES`, nesting
deeper than :data:`MAX_DEPTH`, more than :data:`MAX_NODES` values (aliases counted as often as
they are used), integer literals beyond 64 bits, and keys that are not plain text (YAML complex
keys). Scenario, weight and preset files all go through :func:`parse_text`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from rescuebots.errors import RescueError, field_path
from rescuebots.model.scenario import Scenario, LocatedError


class _StrictLoader(yaml.SafeLoader):
    """A safe YAML loader that refuses duplicate keys."""


def _mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
    seen: set[Any] = set()
    for key_node, _ in node.value:
        if not isinstance(key_node, yaml.ScalarNode):
            mark = key_node.start_mark
            raise RescueError(f"a complex key (a list or mapping used as a key) at line {mark.line + 1}; keys are plain names")
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            mark = key_node.start_mark
            raise RescueError(f"duplicate key {key!r} at line {mark.line + 1}; keep one of them", field=None)
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


def _yaml_int(loader: _StrictLoader, node: yaml.ScalarNode) -> int:
    text = str(node.value).replace("_", "")
    if len(text.lstrip("+-")) > 40:  # MAX_DIGITS; checked before Python converts (it has a limit of its own)
        raise RescueError(f"integer at line {node.start_mark.line + 1} is beyond 64 bits; use a smaller value")
    return yaml.SafeLoader.construct_yaml_int(loader, node)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)
_StrictLoader.add_constructor("tag:yaml.org,2002:int", _yaml_int)


def _json_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise RescueError(f"duplicate key {k!r}; keep one of them")
        out[k] = v
    return out


def _reject_constant(name: str) -> float:
    raise RescueError(f"{name} is not a number; use a finite value")


#: Largest file read (bytes).
MAX_BYTES = 16 << 20
#: Deepest nesting of lists and mappings.
MAX_DEPTH = 32
#: Most values in one file, each alias counted every time it is used.
MAX_NODES = 500_000
#: Integer literals must fit in 64 bits.
MAX_INT = 2**63 - 1
#: Longest integer literal read (digits): Python's own limit is 4300, and is an error, not a number.
MAX_DIGITS = 40


def _big_int(text: str) -> int:
    digits = text.lstrip("+-")
    if len(digits) > MAX_DIGITS or abs(int(text)) > MAX_INT:
        raise RescueError(f"integer {text[:24]}{'...' if len(text) > 24 else ''} is beyond 64 bits; use a smaller value")
    return int(text)


def _check_structure(data: Any) -> None:
    """Refuse deep nesting, too many values, non-text keys and integers beyond 64 bits."""
    count = 0
    stack: list[tuple[Any, int, tuple[object, ...]]] = [(data, 0, ())]
    while stack:
        node, depth, loc = stack.pop()
        count += 1
        if count > MAX_NODES:
            raise RescueError(f"holds more than {MAX_NODES:,} values (aliases counted each time they are used); a rescuebots file is far smaller")
        if depth > MAX_DEPTH:
            raise RescueError(f"nesting deeper than {MAX_DEPTH} levels at {field_path(loc[:8])}...; a rescuebots file is far shallower")
        if isinstance(node, dict):
            for k, v in node.items():
                if not isinstance(k, str):
                    raise RescueError(f"key {str(k)[:40]!r} at {field_path(loc)} is not text; keys are plain names")
                stack.append((v, depth + 1, (*loc, k)))
        elif isinstance(node, list):
            for i, v in enumerate(node):
                stack.append((v, depth + 1, (*loc, i)))
        elif isinstance(node, int) and not isinstance(node, bool) and abs(node) > MAX_INT:
            raise RescueError(f"integer at {field_path(loc)} is beyond 64 bits; use a smaller value")
        elif isinstance(node, (bytes, tuple, set)) or (node is not None and not isinstance(node, (str, int, float, bool, list, dict))):
            raise RescueError(f"value at {field_path(loc)} is a {type(node).__name__}; use numbers, text, lists and mappings")


class _DepthLimitedLoader(_StrictLoader):
    """Stops composing at :data:`MAX_DEPTH` (PyYAML recurses, and would hit Python's own limit)."""

    def compose_node(self, parent, index):  # noqa: ANN001, ANN201
        self._depth = getattr(self, "_depth", 0) + 1
        try:
            if self._depth > MAX_DEPTH + 2:
                mark = self.peek_event().start_mark
                raise RescueError(f"nesting deeper than {MAX_DEPTH} levels at line {mark.line + 1}; a rescuebots file is far shallower")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


def _json_depth(text: str) -> None:
    """Refuse JSON nested deeper than :data:`MAX_DEPTH` before parsing (the parser recurses)."""
    depth = 0
    in_str = esc = False
    for ch in text:
        if in_str:
            if esc:
                esc = False
            elif ch == "\\":
                esc = True
            elif ch == '"':
                in_str = False
        elif ch == '"':
            in_str = True
        elif ch in "[{":
            depth += 1
            if depth > MAX_DEPTH + 2:
                raise RescueError(f"nesting deeper than {MAX_DEPTH} levels; a rescuebots file is far shallower")
        elif ch in "]}":
            depth -= 1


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
        if len(text) > MAX_BYTES:
            raise RescueError(f"is larger than {MAX_BYTES >> 20} MiB; a rescuebots file is far smaller")
        if fmt == "json":
            _json_depth(text)
            data = json.loads(text, object_pairs_hook=_json_pairs, parse_constant=_reject_constant, parse_int=_big_int)
        else:
            data = yaml.load(text, Loader=_DepthLimitedLoader)  # noqa: S506 - a SafeLoader subclass
        _check_structure(data)
        return data
    except RescueError as e:
        raise RescueError(e.detail, source=source) from None
    except RecursionError:
        raise RescueError(f"nesting deeper than {MAX_DEPTH} levels; a rescuebots file is far shallower", source=source) from None
    except ValueError as e:  # Python's own limit on integer digits, and the like
        raise RescueError(f"not a readable value ({' '.join(str(e).split())[:80]})", source=source) from None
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
        if p.exists() and not p.is_file() and not p.is_dir():  # a named pipe would hang the read
            raise RescueError("is not a regular file (a pipe, a device or a socket); give a file", source=str(p))
        if p.is_file() and p.stat().st_size > MAX_BYTES:
            raise RescueError(f"is larger than {MAX_BYTES >> 20} MiB; a rescuebots file is far smaller", source=str(p))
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
    if isinstance(inner, LocatedError):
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


def validation_error(e: ValidationError, source: str, unknown: Callable[[tuple[object, ...]], str] | None = None) -> RescueError:
    """Turn pydantic's error into our one-line error about its first problem.

    With ``unknown`` (the refusal of an unknown key, given the key's location), an unknown key is
    the problem named first, whatever pydantic lists before it: a misspelt key is the likely cause.
    """
    errs = e.errors()
    err = next((x for x in errs if x["type"] == "extra_forbidden"), errs[0]) if unknown else errs[0]
    loc, msg = _friendly(err)
    if unknown and err["type"] == "extra_forbidden":
        msg = unknown(loc)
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
    except LocatedError as e:  # raised outside pydantic's wrapping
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


def canonical(s: Scenario) -> str:
    """The scenario's canonical text (sorted JSON of its data): what a suite's identity hashes."""
    return json.dumps(to_data(s) | {"name": s.name}, sort_keys=True, separators=(",", ":"))


def suite_hash(scenarios: Sequence[Scenario]) -> str:
    """A short hash of scenarios' canonical texts: what a suite's results depend on."""
    import hashlib

    return hashlib.sha256("".join(canonical(s) for s in scenarios).encode()).hexdigest()[:16]
