"""Reading an experiment's settings: a preset by name, or a file (YAML or JSON) naming a preset
to start from and the settings it changes, checked by the kind's pydantic model.

Each kind's settings are a pydantic model (:class:`Spec`): the model checks every value and
exports the JSON Schema of the kind's files (:func:`preset_schema`, ``rescuebots schema KIND``).
A field is declared with :func:`checked` (its type and bounds, for the schema, and the check that
refuses a bad value in the words the command line prints) or :func:`whole` (a whole number within
bounds). A refusal is one line naming the file and the field (:func:`check_settings`)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Annotated, Any, get_args

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError, model_validator

JSON_SCHEMA = "https://json-schema.org/draft/2020-12/schema"


class Spec(BaseModel):
    """The base of every kind's settings model: unknown keys are refused, values never coerced
    silently (each field's check says what it takes)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    @model_validator(mode="before")
    @classmethod
    def _a_mapping(cls, data: Any) -> Any:
        if not isinstance(data, (dict, cls)):
            raise ValueError(f"must be a mapping of {', '.join(cls.model_fields)}")
        return data


def checked(kind: Any, check: Callable[[Any], Any], **field: Any) -> Any:
    """A field of type ``kind`` (with pydantic's ``Field`` arguments ``field``, e.g. bounds and a
    description, for the schema) whose value ``check`` returns normalised or refuses with a
    ``ValueError`` whose text is the fix (e.g. ``must be a list of arms from ...``)."""
    return Annotated[kind, Field(**field), BeforeValidator(check)]


def whole(lo: int, hi: int, description: str = "") -> Any:
    """A whole number from ``lo`` to ``hi`` (a bool or a float is refused, not rounded)."""

    def check(v: Any) -> int:
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            raise ValueError(f"must be a whole number from {lo:,} to {hi:,} (got {v!r})")
        return v

    return checked(int, check, ge=lo, le=hi, description=description)


def as_check(fn: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """``fn`` (which raises :class:`~rescuebots.errors.RescueError`) as a field's check: its
    refusal becomes the field's, named where the field is."""
    from rescuebots.errors import RescueError

    def check(v: Any) -> Any:
        try:
            return fn(v)
        except RescueError as e:
            raise ValueError(e.detail) from None

    return check


def one_regime(what: str) -> Callable[[Any], str]:
    """The check of a ``regime:`` setting naming the one regime ``what`` (``a study``) runs in."""
    from rescuebots.scenarios.regimes import get_regime, regime_names

    def check(v: Any) -> str:
        if not isinstance(v, str):
            raise ValueError(f"must name one regime ({', '.join(regime_names())}): {what} runs in one")
        return get_regime(v).name

    return as_check(check)


def number(v: Any) -> bool:
    """Whether ``v`` is a number as a settings file writes one (an int or a float, not a bool)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def text(what: str, most: int = 4096, description: str = "") -> Any:
    """A non-empty string of at most ``most`` characters; ``what`` is the refusal (``must be ...``)."""

    def check(v: Any) -> str:
        if not isinstance(v, str) or not 0 < len(v) <= most:
            raise ValueError(what)
        return v

    return checked(str, check, min_length=1, max_length=most, description=description)


def one_of(choices: Sequence[str] | Callable[[], Sequence[str]], got: bool = False) -> Callable[[Any], str]:
    """The check of a name among ``choices`` (or those a function gives when asked: a registry's);
    ``got``: the refusal shows the value given."""

    def check(v: Any) -> str:
        names = choices() if callable(choices) else choices
        if v not in names:
            raise ValueError(f"must be one of {', '.join(names)}" + (f" (got {v!r})" if got else ""))
        return str(v)

    return check


def names_from(choices: Sequence[str] | Callable[[], Sequence[str]], what: str, got: bool = False) -> Callable[[Any], list[str]]:
    """The check of a non-empty list of names among ``choices`` (or those a function gives when
    asked); ``what`` names the list in the refusal (``must be a list of arms from ...``)."""

    def check(v: Any) -> list[str]:
        names = choices() if callable(choices) else choices
        if not isinstance(v, list) or not v or not all(isinstance(x, str) and x in names for x in v):
            raise ValueError(f"must be a {what} from {', '.join(names)}" + (f" (got {v!r})" if got else ""))
        return v

    return check


def keys_at(model: type[BaseModel], loc: Sequence[Any]) -> list[str]:
    """The keys a mapping at ``loc`` inside ``model``'s data may hold (its model's fields)."""
    for part in loc:
        info = model.model_fields.get(part) if isinstance(part, str) else None
        inner = [a for a in (info.annotation, *get_args(info.annotation)) if isinstance(a, type) and issubclass(a, BaseModel)] if info else []
        if not inner:
            break
        model = inner[0]
    return list(model.model_fields)


def check_settings(model: type[Spec], data: dict[str, Any], source: str, *, keys_hint: str = "", context: Any = None,
                   exclude_unset: bool = False) -> dict[str, Any]:
    """``data`` checked by ``model``, as plain data (JSON-able).

    Args:
        model: The kind's settings model.
        data: The settings (a preset's, with a file's overrides).
        source: The file (or preset) they come from, for the error.
        keys_hint: Words before the list of keys in an unknown key's refusal (``base or ``).
        context: Passed to the model's validators (pydantic's validation context).
        exclude_unset: Leave out the fields ``data`` does not give (a setting absent is the
            kind's default, and the experiment's identity does not name it).

    Raises:
        RescueError: one line naming ``source`` and the field of the first problem.
    """
    from rescuebots.errors import RescueError
    from rescuebots.model.io import validation_error

    for k in data:
        if not isinstance(k, str):  # a file may hold any key (YAML: 1, null, true)
            raise RescueError(f"unknown key; use {keys_hint}one of {', '.join(model.model_fields)}", source=source, field=str(k))
    try:
        spec = model.model_validate(data, context=context)
    except ValidationError as e:
        raise validation_error(e, source, lambda loc: f"unknown key; use {keys_hint}one of {', '.join(keys_at(model, loc[:-1]))}") from None
    return spec.model_dump(mode="json", exclude_unset=exclude_unset)


def preset_schema(model: type[Spec], title: str, presets: Sequence[str], default_base: str) -> dict[str, Any]:
    """The JSON Schema of a kind's preset files: ``base`` (the preset a file starts from) and any
    of the model's settings, each optional (the base gives the rest)."""
    schema = model.model_json_schema()
    schema.pop("required", None)
    base = {"enum": list(presets), "default": default_base, "description": "the preset whose settings the file starts from"}
    schema["properties"] = {"base": base} | schema["properties"]
    return {"$schema": JSON_SCHEMA, "title": title} | {k: v for k, v in schema.items() if k != "title"}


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


def suite_names(v: Any) -> list[str]:
    """The check of a non-empty list of suites (shipped names or folders), e.g. held-out suites."""
    if not isinstance(v, list) or not v or not all(isinstance(x, str) and x for x in v):
        raise ValueError("must be a list of suites (shipped names or folders), e.g. [test50, test50b]")
    return v


def pooled_suites(settings: dict[str, Any]) -> tuple[list[Any], list[Any]]:
    """An experiment's training scenarios (``suite``) and held-out ones (``test_suites``, pooled in
    the order listed), as their files give them; ``settings`` gains their hashes (``suite_hash``,
    ``test_hash``) and sizes (``n_scenarios``, ``n_test_scenarios``)."""
    from rescuebots.engine.pack import suite_hash
    from rescuebots.scenarios.library import load_suite

    train = list(load_suite(settings["suite"]).scenarios)
    test = [s for name in settings["test_suites"] for s in load_suite(name).scenarios]
    settings["suite_hash"], settings["test_hash"] = suite_hash(train), suite_hash(test)
    settings["n_scenarios"], settings["n_test_scenarios"] = len(train), len(test)
    return train, test


def check_suites(spec: str, suite: str, test_suites: Sequence[str]) -> None:
    """Check an experiment's training suite and held-out suites before anything runs: each loads,
    none is named twice or is the training suite, and the training suite is not one of the shipped
    held-out suites (:data:`rescuebots.scenarios.library.HELD_OUT`: nothing chooses on them).

    Raises:
        RescueError: naming ``spec`` and the field (``suite`` or ``test_suites``).
    """
    from rescuebots.engine.pack import suite_hash
    from rescuebots.errors import RescueError
    from rescuebots.scenarios.library import held_out_hashes, load_suite

    hashes: list[str] = []
    for k, name in [("suite", suite)] + [("test_suites", t) for t in test_suites]:
        try:
            h = suite_hash(load_suite(name).scenarios)
        except RescueError as e:
            raise RescueError(f"{e.detail} ({e.source})" if e.source and e.source != name else e.detail, source=spec, field=k) from None
        if h in hashes:
            raise RescueError(f"{name} is " + ("the training suite itself; a held-out suite must be another (e.g. test50)" if
                                               hashes.index(h) == 0 else "named twice among the held-out suites; list each once"),
                              source=spec, field=k)
        hashes.append(h)
    held = held_out_hashes()
    if hashes[0] in held:  # refused here, not by the first optimiser after minutes of simulation
        name = held[hashes[0]]
        raise RescueError(f"{suite} is " + ("a held-out suite" if suite == name else f"the held-out suite {name}")
                          + ", kept for testing: no optimiser trains on it; train on paper50 or your own suite", source=spec, field="suite")
