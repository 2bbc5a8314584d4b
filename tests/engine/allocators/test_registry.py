"""The registry of allocation policies and the seam written from it (MODEL.md 15): every shipped hook
compiled with its hook's arguments, the numbers and names kept, a policy registered from outside run
alone, in a batch and stepped, refusals, the keys."""

from __future__ import annotations

import inspect
import re

import pytest
from numba import njit

from rescuebots.engine import fields
from rescuebots.engine.allocators import registry
from rescuebots.engine.allocators.registry import HOOKS, Policy, register
from rescuebots.engine.api import ALLOCATORS, run_mission
from rescuebots.engine.stepping import SteppedMission
from rescuebots.env import BatchedRescueEnv
from rescuebots.model.io import scenario_from_data
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario
from tests.helpers import base_data

EXAMPLE = Policy("first-call", "tests.engine.allocators.example_policy", "the first call heard wins; the nearest sensed part")


@pytest.fixture
def example(monkeypatch):
    """The example policy, registered in a copy of the registry that the test's end puts back: the
    rest of the session keeps the shipped group (another group would compile another engine)."""
    monkeypatch.setattr(registry, "_POLICIES", list(registry._POLICIES))
    register(EXAMPLE)
    return "first-call"


def _arity(doc: str) -> int:
    return len(re.match(r"\(([^)]*)\)", doc).group(1).split(","))


#: The hooks each shipped policy defines (its module's docstring says the same).
SHIPPED_HOOKS = {
    "immune": {"hear_call", "hear_bid", "hear_claim", "settle", "sensed_cost", "compete"},
    "greedy": {"hear_call", "settle", "sensed_cost"},
    "auction": {"hear_call", "hear_bid", "hear_award", "settle", "sensed_cost"},
    "oracle": {"settle"},
    "cbba": {"hear_entry", "settle"},
    "none": set(),
    "greedy-claim": {"hear_call", "hear_claim", "settle", "sensed_cost", "took"},
}


#: Registers the example policy and runs it as plain Python: alone, stepped 37 steps at a time, in a
#: batch, and under the greedy policy for comparison; prints what it found as JSON.
_PLAIN = """
import json
from rescuebots.engine.allocators.registry import Policy, register
register(Policy("first-call", "tests.engine.allocators.example_policy", "the tests' example"))
from rescuebots.engine.api import evaluate, run_mission
from rescuebots.engine.stepping import SteppedMission
from rescuebots.model.weights import load_weights
from rescuebots.scenarios.library import load_named_scenario, load_suite
w = load_weights("intuitive")
cart = load_named_scenario("cart")
one = run_mission(cart, w, allocator="first-call")
stepped = SteppedMission(cart, w, allocator="first-call")
while not stepped.done:
    stepped.step(37)
smoke = load_suite("smoke").scenarios[:2]
ev = evaluate(smoke, w, trials=1, allocator="first-call")
greedy = evaluate(smoke, w, trials=1, allocator="greedy")
print(json.dumps({"allocator": one.allocator, "completed": one.completed, "steps": one.steps,
                  "stepped": stepped.result().steps, "batch": ev.steps[0, 0].tolist(),
                  "alone": [run_mission(s, w, allocator="first-call").steps for s in smoke],
                  "greedy": greedy.steps[0, 0].tolist()}))
"""


INTUITIVE = load_weights("intuitive")


def test_every_shipped_hook_is_compiled_and_takes_the_hooks_arguments():
    """A hook is found by its name: a function of that name with other arguments would be called
    wrongly, and one missing would silently do nothing, so both are checked."""
    for p in registry.policies()[:7]:
        mod = p.hooks()
        have = {name for name in HOOKS if hasattr(mod, name)}
        assert have == SHIPPED_HOOKS[p.name], p.name
        for name in have:
            fn = getattr(mod, name)
            assert hasattr(fn, "py_func"), f"{p.name}.{name} is not compiled"
            assert len(inspect.signature(fn.py_func).parameters) == _arity(HOOKS[name]), (p.name, name)


def test_the_shipped_policies_keep_their_numbers_and_names():
    """The numbers are in every stored result (``c.allocator``) and the names in every study file."""
    assert [p.name for p in registry.policies()[:7]] == ["immune", "greedy", "auction", "oracle", "cbba", "none", "greedy-claim"]
    assert registry.names()[:6] == ("immune", "greedy", "auction", "oracle", "cbba", "greedy-claim")
    assert "none" not in registry.names()


def test_a_registered_policy_runs_alone_in_a_batch_and_stepped():
    """Run as plain Python (``NUMBA_DISABLE_JIT=1``, the seam written at the call from the same
    registry): a registered policy's compiled engine is a whole compilation of its own, minutes
    the suite does not spend; the compiled run is measured by hand (the performance page)."""
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[3]
    run = subprocess.run([sys.executable, "-c", _PLAIN], capture_output=True, text=True, cwd=root, timeout=900,
                         env=dict(os.environ, NUMBA_DISABLE_JIT="1"))
    assert run.returncode == 0, run.stderr[-2000:]
    got = json.loads(run.stdout.strip().splitlines()[-1])
    assert got["allocator"] == "first-call" and got["completed"]
    assert got["stepped"] == got["steps"]
    assert got["batch"] == got["alone"]
    assert got["batch"] != got["greedy"]  # its own rule, not the greedy one's


def test_registering_refuses_a_second_policy_of_a_name_and_a_state_group_there_is_not(example):
    with pytest.raises(ValueError, match="registered already"):
        register(EXAMPLE)
    with pytest.raises(ValueError, match="not a group"):
        register(Policy("other", "tests.engine.allocators.example_policy", "x", state=("ledger",)))
    with pytest.raises(ValueError, match="not a compiled function"):
        register(Policy("plain", "tests.engine.allocators.test_registry", "its hook is plain Python"))
    assert "other" not in registry.names() and "plain" not in registry.names()


def settle(nb, t, mb):  # a hook that is not compiled (for the test above)
    return None


def test_a_registered_policys_key_follows_its_source(example):
    """A registered policy's compile-time key carries a digest of its module, so numba's cache never
    serves machine code compiled from an earlier version of it; a shipped policy's is its name (the
    cache's folder is named by the package's sources already)."""
    p = registry.policies()[registry.number(example)]
    assert re.fullmatch(r"first-call@[0-9a-f]{16}", p.key)
    assert registry.policies()[0].key == "immune"
    assert registry.by_key(p.key) is p
    # the group's key names the policies: with one more, another key (another compiled engine)
    assert registry.members(registry.group_key())[-1] == (len(registry.policies()) - 1, p) == (7, p)


def test_the_shipped_group_has_one_key_in_every_process():
    """The engine compiled for the shipped policies is found in numba's cache by every process."""
    import subprocess
    import sys

    code = "from rescuebots.engine.allocators.registry import group_key; print(group_key())"
    other = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert other == registry.group_key() and other.startswith("all@")


def test_an_unknown_policy_is_a_clear_error():
    from rescuebots.engine.api import allocator_index

    with pytest.raises(ValueError, match="unknown allocator 'nope': choose one of immune, greedy"):
        allocator_index("nope")


def test_the_policies_are_named_and_an_unknown_name_is_refused():
    assert ALLOCATORS == ("immune", "greedy", "auction", "oracle", "cbba", "greedy-claim")
    with pytest.raises(ValueError, match="unknown allocator 'market': choose one of immune, greedy, auction, oracle, cbba, greedy-claim"):
        run_mission(scenario_from_data(base_data(), "lone"), INTUITIVE, allocator="market")


@njit
def _state_sizes(m):
    """How many robots each record of policy state of mission ``m`` is sized for, in the order of
    :data:`~rescuebots.engine.allocators.registry.STATE_GROUPS`."""
    return (m.immune.need.shape[0], m.auction.seller.shape[0], m.oracle.sig.shape[0], m.cbba.nbundle.shape[0],
            m.known.dirty.shape[0], m.orders.order.shape[0])


@pytest.mark.parametrize("name", ALLOCATORS)
def test_each_policy_has_the_state_it_names_and_the_others_are_empty(name):
    """A policy's own records (``Policy.state``) are sized (the oracle's signature, 4; the others, a row
    per robot) and every other record of policy state is empty; a mission driven by the learning
    environment has, under any policy, what each robot knows and room for its orders too."""
    cart = load_named_scenario("cart")
    R = len(cart.robots)
    full = {"immune": R, "auction": R, "oracle": 4, "cbba": R, "known": R, "orders": R}
    policy = registry.policies()[registry.number(name)]
    assert set(policy.state) <= set(registry.STATE_GROUPS)
    want = tuple(full[g] if g in policy.state else 0 for g in registry.STATE_GROUPS)
    assert _state_sizes(SteppedMission(cart, INTUITIVE, allocator=name).state) == want
    env = BatchedRescueEnv([cart], num_envs=1, allocator=name, weights=INTUITIVE)
    env.reset(seed=0)
    driven = tuple(full[g] if g in policy.state or g in ("known", "orders") else 0 for g in registry.STATE_GROUPS)
    assert _state_sizes(env._missions[0]) == driven


def test_every_record_of_policy_state_is_a_mission_record_declared_in_the_table():
    mission = {f.name: f.shape for f in fields.MISSION.fields}
    groups = {g.name for g in fields.GROUPS}
    for name in registry.STATE_GROUPS:
        assert name in mission and mission[name] in groups, name
