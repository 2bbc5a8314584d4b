"""The experiments' settings models and their exported JSON Schemas: each kind's schema is a valid
Draft 2020-12 schema that every shipped preset and study file meets; the keys it lists are the
keys the loader takes; every bound it states is the loader's (one step beyond is refused, naming
the field; the bound itself is taken); and what the loader refuses as a type the schema refuses too."""

from __future__ import annotations

import json

import pytest
from jsonschema import Draft202012Validator

from rescuebots.cli.main import main
from rescuebots.errors import RescueError
from rescuebots.experiment.compare.spec import PRESETS as COMPARE_PRESETS
from rescuebots.experiment.landscape.spec import PRESETS as LANDSCAPE_PRESETS
from rescuebots.experiment.optimizers.spec import PRESETS as OPTIMIZERS_PRESETS
from rescuebots.experiment.reproduce.spec import PRESETS as REPRODUCE_PRESETS
from rescuebots.experiment.study.spec import shipped
from rescuebots.model.io import parse_text
from rescuebots.runs.kinds import kind, kinds

SCHEMA_KINDS = [k.name for k in kinds() if k.schema]
PRESETS = {"reproduce": REPRODUCE_PRESETS, "compare": COMPARE_PRESETS, "landscape": LANDSCAPE_PRESETS,
           "optimizers": OPTIMIZERS_PRESETS}


def schema_of(name: str) -> dict:
    return kind(name).function("schema")()


def load(name: str, path) -> dict:
    return kind(name).function("load")(str(path), None)


def test_every_kind_with_a_spec_exports_a_valid_schema_through_the_command_line(capsys):
    assert set(SCHEMA_KINDS) == {"reproduce", "compare", "study", "landscape", "optimizers"}
    for name in [*SCHEMA_KINDS, "scenario"]:
        assert main(["schema", name]) == 0
        schema = json.loads(capsys.readouterr().out)
        Draft202012Validator.check_schema(schema)
        assert schema["title"].startswith("rescuebots ")
    assert main(["schema", "bogus"]) == 2
    assert "unknown file kind 'bogus'" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["reproduce", "compare", "landscape", "optimizers"])
def test_every_shipped_preset_as_a_file_meets_its_schema_and_loads_to_itself(tmp_path, name):
    validator = Draft202012Validator(schema_of(name))
    for preset, settings in PRESETS[name].items():
        data = {"base": preset} | settings
        assert not list(validator.iter_errors(data)), preset
        f = tmp_path / f"{preset}.yaml"
        f.write_text(json.dumps(data))
        assert load(name, f) == settings | {"preset": preset}


def test_every_shipped_study_meets_the_study_schema():
    validator = Draft202012Validator(schema_of("study"))
    for name, path in shipped().items():
        data = parse_text(path.read_text(), str(path))
        errors = [e.message for e in validator.iter_errors(data)]
        assert not errors, (name, errors)


@pytest.mark.parametrize("name", SCHEMA_KINDS)
def test_the_keys_the_schema_lists_are_the_keys_the_loader_takes(name):
    from rescuebots.experiment.compare.spec import CompareSpec
    from rescuebots.experiment.landscape.spec import LandscapeSpec
    from rescuebots.experiment.optimizers.spec import OptimizersSpec
    from rescuebots.experiment.reproduce.spec import ReproduceSpec
    from rescuebots.experiment.study.spec import StudySpec

    model = {"reproduce": ReproduceSpec, "compare": CompareSpec, "study": StudySpec, "landscape": LandscapeSpec,
             "optimizers": OptimizersSpec}[name]
    listed = set(schema_of(name)["properties"])
    assert listed == set(model.model_fields) | ({"base"} if name in PRESETS else set())
    assert schema_of(name)["additionalProperties"] is False


def bounded(schema: dict) -> list[tuple[str, str, int | float]]:
    """Every integer bound of the schema's top-level settings: (key, minimum|maximum, value)."""
    out = []
    for key, prop in schema["properties"].items():
        if prop.get("type") == "integer":
            out += [(key, b, prop[b]) for b in ("minimum", "maximum") if b in prop]
    return out


STUDY = "name: bounds\nbase: {suite: smoke}\nfactors: {communication.loss: [0, 0.1]}\ntrials: 1\n"


def spec_file(tmp_path, name: str, key: str, value) -> object:
    f = tmp_path / "s.yaml"
    if name == "study":
        text = "\n".join(line for line in STUDY.splitlines() if not line.startswith(f"{key}:"))
        f.write_text(text + f"\n{key}: {json.dumps(value)}\n")
    else:  # a reproduction without held-out suites: each load resolves one suite, not three
        # a landscape confirms at most the directions it maps, and slices on at most the map's trials: the other of
        # each pair is set to allow any value of this one
        other = ({"directions": {"confirm": 1}, "confirm": {"directions": 65_536}, "trials": {"slice_trials": 1},
                  "slice_trials": {"trials": 10_000}}.get(key, {}) if name == "landscape" else {})
        f.write_text(json.dumps({key: value} | ({"test_suites": []} if name == "reproduce" else other)))
    return f


@pytest.mark.parametrize("name", SCHEMA_KINDS)
def test_every_integer_bound_of_the_schema_is_the_loaders(tmp_path, name):
    schema = schema_of(name)
    validator = Draft202012Validator(schema)
    cases = bounded(schema)
    assert len(cases) >= {"reproduce": 26, "compare": 6, "study": 6, "landscape": 20, "optimizers": 16}[name]  # every whole-number setting has both bounds
    for key, which, value in cases:
        beyond = value - 1 if which == "minimum" else value + 1
        with pytest.raises(RescueError) as e:
            load(name, spec_file(tmp_path, name, key, beyond))
        said = str(e.value)  # the reader refuses an integer beyond 64 bits before the model sees it
        assert f"s.yaml: {key}: must be a whole number from" in said or f"integer at {key} is beyond 64 bits" in said, (key, said)
        assert list(validator.iter_errors({key: beyond, "base": {}, "factors": {}} if name == "study" else {key: beyond}))
        if key == "population" and which == "minimum":
            continue  # the loader asks more of a population than the schema can say (the GA's parents, NSGA-II's four)
        got = load(name, spec_file(tmp_path, name, key, value))
        assert got[key] == value, key


@pytest.mark.parametrize("name", SCHEMA_KINDS)
@pytest.mark.parametrize("bad", [True, 2.5, "3", None, [1]], ids=["bool", "float", "text", "null", "list"])
def test_a_whole_number_setting_of_another_type_is_refused_by_the_loader_and_the_schema(tmp_path, name, bad):
    validator = Draft202012Validator(schema_of(name))
    with pytest.raises(RescueError, match=r"s\.yaml: seed: must be a whole number"):
        load(name, spec_file(tmp_path, name, "seed", bad))
    assert list(validator.iter_errors({"seed": bad}))


@pytest.mark.parametrize("name", SCHEMA_KINDS)
def test_an_unknown_key_is_refused_first_and_named_with_the_keys_there_are(tmp_path, name):
    f = tmp_path / "s.yaml"
    body = STUDY if name == "study" else ""
    f.write_text(body + "seed: -5\npolicy: cbba\n")  # two problems: the misspelt key is the one named
    with pytest.raises(RescueError) as e:
        load(name, f)
    text = str(e.value)
    assert "s.yaml: policy: unknown key; use " in text and "seed" in text.split("unknown key", 1)[1], text
    assert "(and 1 more problem)" in text, text


def test_a_nested_study_setting_is_named_by_its_path_and_checked_by_its_own_model(tmp_path):
    cases = [("base: {suite: smoke, team: {size: 0}}", "base.team.size: must be a whole number from 1"),
             ("base: {suite: smoke, team: {colour: red}}", "base.team.colour: unknown key; use one of size, composition"),
             ("base: {generate: {seed: 1, count: 2, parts: [5, 2]}}", "base.generate.parts: must be [least, most]"),
             ("base: {generate: {seed: 1, count: 2, speed: 3}}", "base.generate.speed: unknown key; use one of seed, count"),
             ("base: 5", "base: must be a mapping of suite, generate"),
             ("base: {suite: smoke, generate: {seed: 1, count: 2}}", "base: give either suite"),
             ("base: {suite: smoke, allocator: magic}", "base.allocator: must be one of immune"),
             ("base: {suite: smoke, scenario: {communication: {loss: 2}}}", "base.scenario.communication.loss: is not allowed")]
    for base, said in cases:
        f = tmp_path / "s.yaml"
        f.write_text(STUDY.replace("base: {suite: smoke}", base))
        with pytest.raises(RescueError) as e:
            load("study", f)
        assert f"s.yaml: {said}" in str(e.value), (base, str(e.value))
