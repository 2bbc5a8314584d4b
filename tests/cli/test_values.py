"""Command-line values and preset, weight and scenario files are refused up front, with one line."""

from __future__ import annotations

import pytest

from rescuebots.cli.main import main
from tests.helpers import refused


@pytest.mark.parametrize("argv", [
    ["run", "cart", "--seed", str(2**63)],
    ["run", "cart", "--trial", str(2**31)],
    ["run", "cart", "--trial", "-1"],
    ["evaluate", "--suite", "smoke", "--seed", str(2**64)],
    ["replay", "cart", "--out", "x.gif", "--seed", str(2**63)],
    ["optimize", "--suite", "smoke", "--store", "s.db", "--seed", str(2**63)],
    ["check", "cart", "--seed", str(10**30)],
])
def test_seeds_and_trials_beyond_the_engine_are_refused(tmp_path, monkeypatch, capsys, argv):
    monkeypatch.chdir(tmp_path)
    refused(capsys, argv)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("value", ["nonsense", "tcp://", "http://x:1:2", "127.0.0.1:99999", "a b:1"])
def test_dask_values_that_are_not_an_address_are_refused_before_anything_runs(tmp_path, capsys, value):
    refused(capsys, ["optimize", "--suite", "smoke", "--store", str(tmp_path / "s.db"), "--dask", value], "--dask")
    refused(capsys, ["reproduce", "--out", str(tmp_path / "r"), "--dask", value], "--dask")
    assert not list(tmp_path.iterdir())


def test_the_largest_trial_runs_without_compiling_the_engine_again(capsys):
    from rescuebots.engine import kernel as K

    from rescuebots.engine.allocators.registry import group_key

    entry = K.simulate_for(group_key())
    assert main(["run", "cart", "--json"]) == 0
    before = len(entry.signatures)
    assert main(["run", "cart", "--json", "--trial", str(2**31 - 1)]) == 0
    assert len(entry.signatures) == before


PRESETS = {
    "seed beyond 2**63": ("seed: 9223372036854775808\n", "seed"),
    "seed negative": ("seed: -1\n", "seed"),
    "seed not a number": ("seed: seven\n", "seed"),
    "runs a boolean": ("ga_runs: true\n", "ga_runs"),
    "population too large": ("population: 10001\n", "population"),
    "final trials beyond": ("final_trials: 1000001\n", "final_trials"),
    "unknown suite": ("suite: no-such-suite\n", "suite"),
    "unknown key": ("trials: 3\n", "trials"),
    "bad base": ("base: huge\n", "base"),
    "not a mapping": ("- 1\n- 2\n", "a preset file is a mapping"),
    "deep nesting": ("seed: " + "[" * 200 + "]" * 200 + "\n", "nesting"),
    "huge literal": ("seed: " + "9" * 5000 + "\n", "beyond 64 bits"),
    "complex key": ("? [a, b]\n: 1\n", "complex key"),
    "alias bomb": ("a: &a [x,x,x,x,x,x,x,x,x,x]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b,*b]\n"
                   "d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c,*c]\ne: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d,*d]\nf: [*e,*e,*e,*e,*e,*e,*e,*e,*e,*e]\n",
                   "values"),
}


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_preset_files_are_checked_in_full_before_anything_runs(tmp_path, capsys, name):
    text, needle = PRESETS[name]
    f = tmp_path / "p.yaml"
    f.write_text(text)
    refused(capsys, ["reproduce", "--preset", str(f), "--out", str(tmp_path / "r")], str(f), needle)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.yaml"]


@pytest.mark.parametrize("text,needle", [
    ("distance: " + "[" * 100 + "]" * 100, "nesting"),
    ("distance: 1" + "0" * 50, "beyond 64 bits"),
    ("? {a: 1}\n: 2\n", "complex key"),
    ("[1, 2, 3, 4, 5, 6, 7]\n" * 1 + "# fine\n", None),
])
def test_weight_files_are_read_as_strictly(tmp_path, capsys, text, needle):
    f = tmp_path / "w.yaml"
    f.write_text(text)
    if needle is None:
        assert main(["run", "cart", "--weights", str(f), "--json"]) == 0
        capsys.readouterr()
        return
    refused(capsys, ["run", "cart", "--weights", str(f)], str(f), needle)


@pytest.mark.parametrize("text,needle", [
    ('{"name": "x", "goal": ' + "[" * 1000 + "]" * 1000 + "}", "nesting"),
    ('{"name": "x", "limits": {"penalty": 1' + "0" * 30 + "}}", "beyond 64 bits"),
    ('{"name": "x", "limits": {"penalty": 1' + "0" * 5000 + "}}", "beyond 64 bits"),
])
def test_scenario_files_are_read_as_strictly(tmp_path, capsys, text, needle):
    f = tmp_path / "s.json"
    f.write_text(text)
    refused(capsys, ["scenarios", "validate", str(f)], needle)
    refused(capsys, ["run", str(f)], needle)
