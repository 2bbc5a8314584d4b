"""Bad input, fuzzed: the loaders and the command line give only the package's own one-line error."""

from __future__ import annotations

import copy

import pytest


from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rescuebots.cli.main import main
from rescuebots.errors import RescueError
from rescuebots.model.io import parse_text, scenario_from_data, to_data
from rescuebots.model.weights import weights_from_data
from rescuebots.scenarios.generator import make_cart
from reliability.fuzz_inputs import paths

CART = to_data(make_cart()) | {"name": "cart"}
json_values = st.recursive(st.none() | st.booleans() | st.integers(-10**6, 10**6) | st.floats(allow_nan=True) | st.text(max_size=8),
                           lambda c: st.lists(c, max_size=4) | st.dictionaries(st.text(max_size=6), c, max_size=4), max_leaves=8)


def one_line_error(e: RescueError, source: str) -> None:
    msg = str(e)
    assert "\n" not in msg and msg.startswith(source)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=300), st.sampled_from(["f.yaml", "f.json"]))
def test_random_text_gives_our_error_or_a_scenario(text, name):
    try:
        scenario_from_data(parse_text(text, name), name)
    except RescueError as e:
        one_line_error(e, name)


ALL_PATHS = list(paths(CART))


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(ALL_PATHS), st.sampled_from(["delete", "set", "dup"]), json_values), min_size=1, max_size=4))
def test_mutated_scenarios_give_our_error_or_a_valid_scenario(mutations):
    d = copy.deepcopy(CART)
    for path, op, value in mutations:
        node = d
        try:
            for p in path[:-1]:
                node = node[p]
            last = path[-1]
            if op == "delete":
                del node[last]
            elif op == "set":
                node[last] = value
            elif isinstance(node, list):
                node.append(copy.deepcopy(node[last]))
        except (KeyError, IndexError, TypeError):
            continue
    try:
        s = scenario_from_data(d, "m.yaml")
    except RescueError as e:
        one_line_error(e, "m.yaml")
        return
    assert s.name  # a mutation that keeps the scenario valid


@settings(max_examples=300, deadline=None)
@given(json_values)
def test_weight_data_gives_our_error_or_seven_numbers(value):
    try:
        w = weights_from_data(value, "w.yaml")
    except RescueError as e:
        one_line_error(e, "w.yaml")
        return
    assert w.shape == (7,)


WORDS = ["run", "evaluate", "scenarios", "validate", "show", "schema", "list", "runs", "report", "replay", "optimize",
         "cart", "smoke-00", "smoke", "paper50-01", "nope", "--suite", "--weights", "--trials", "--seed", "--json", "--store",
         "--out", "--no-conflicts", "intuitive", "paper-ga", "-1", "0", "2", "x.yaml", "--bogus", "--count", "--help"]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(st.lists(st.sampled_from(WORDS), max_size=6))
def test_random_command_lines_exit_cleanly(tmp_path_factory, capsys, argv):
    import os

    cwd = os.getcwd()
    os.chdir(tmp_path_factory.mktemp("cli"))
    try:
        if "optimize" in argv or "replay" in argv:
            argv = [a for a in argv if a not in ("optimize", "replay")] or ["--help"]
        code = main(argv)
    finally:
        os.chdir(cwd)
    out = capsys.readouterr()
    assert code in (0, 1, 2), code
    assert "Traceback" not in out.err
    if code == 2:
        assert out.err.strip().count("\n") == 0 or out.err.startswith("invalid:"), out.err


@pytest.mark.parametrize("kind", ["bounds", "structure", "run"])
def test_bounds_structure_attacks_and_validated_files_that_run(tmp_path, kind):
    """The hand-run fuzzer's new classes, a few hundred inputs each: values at and one step beyond
    every schema bound (valid ones run), structure attacks on every reader, and mutated files that
    validate and are then run. A finding is anything but our one-line error."""
    from reliability.fuzz_inputs import Fuzzer

    fz = Fuzzer(seed=11, folder=tmp_path)
    findings = [f for f in (fz.one(kind) for _ in range(200)) if f is not None]
    assert findings == []
    assert fz.counts["our_error"] > 0
    if kind != "structure":
        assert fz.counts["ran"] > 0, "no input validated, so none was run"


def test_mutated_study_and_preset_files_load_or_give_our_one_line_error(tmp_path):
    """The hand-run fuzzer's ``specs`` class, 200 inputs: the shipped quick studies and the compare and
    reproduce presets, mutated, written as files and loaded as the command line loads them (nothing
    is simulated). A finding is any other exception, a multi-line error, or a comparison or study
    accepted with a level twice. Each spec unmutated must load: a loader that refuses everything
    would pass the rest."""
    import random

    from reliability.fuzz_inputs import Fuzzer, load_spec, spec_bases

    for loader, data in spec_bases():
        load_spec(loader, data, tmp_path, random.Random(0))
    fz = Fuzzer(seed=5, folder=tmp_path)
    findings = [f for f in (fz.one("specs") for _ in range(200)) if f is not None]
    assert findings == []
    assert fz.counts["our_error"] > 0 and fz.counts["valid"] > 0
