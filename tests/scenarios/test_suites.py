"""The generator and the shipped suites."""

from __future__ import annotations

from rescuebots.model.io import dump_scenario, load_scenario
from rescuebots.scenarios.generator import GeneratorConfig, generate_scenario, generate_suite, make_cart
from rescuebots.scenarios.library import DATA, SUITES, build_suite, load_named_scenario, load_suite, manifest, shipped_suites


def test_every_shipped_scenario_validates():
    for name in shipped_suites():
        suite = load_suite(name)
        assert len(suite) >= 1
        for f in sorted((DATA / name).glob("*.yaml")) if name != "cart" else [DATA / "cart.yaml"]:
            if f.stem != "suite":
                load_scenario(f)
    assert len(load_suite("paper50")) == 50
    assert len(load_suite("smoke")) == 4


def test_shipped_paper50_is_exactly_what_the_generator_makes_from_its_recorded_seed():
    m = manifest("paper50")
    assert m["seed"] == SUITES["paper50"][0] and m["count"] == 50
    cfg = GeneratorConfig.from_dict(m["generator"])
    fresh = generate_suite(int(m["seed"]), int(m["count"]), cfg, prefix="paper50")
    shipped = load_suite("paper50").scenarios
    assert [s.name for s in fresh] == [s.name for s in shipped]
    for a, b in zip(fresh, shipped):
        assert a == b
        assert dump_scenario(a) == (DATA / "paper50" / f"{a.name}.yaml").read_text()


def test_shipped_smoke_small_and_cart_match_their_builders():
    assert list(load_suite("smoke").scenarios) == build_suite("smoke")
    small = load_suite("small").scenarios
    assert list(small) == build_suite("small") and manifest("small")["seed"] == SUITES["small"][0]
    assert len(small) == 20 and {len(s.robots) for s in small} <= {2, 3, 4} and {len(s.parts) for s in small} <= {1, 2, 3, 4}
    assert load_named_scenario("cart") == make_cart()


def test_paper50_is_varied_and_includes_the_cart():
    s = load_suite("paper50").scenarios
    teams = {len(x.robots) for x in s}
    parts = {len(x.parts) for x in s}
    assert len(teams) >= 5 and len(parts) >= 5
    assert any(len(x.obstacles) == 0 for x in s) and any(len(x.obstacles) >= 8 for x in s)
    assert any(x.dynamic_obstacles for x in s)
    assert any(any(o.id.startswith("u-") for o in x.obstacles) for x in s), "a U-shaped wall"
    assert any({p.id for p in x.parts} >= {"wheel-1", "shaft-1", "bed", "handle", "screw-1"} for x in s), "a cart"
    assert any(p.weight > max(r.capacity for r in x.robots if p.capability in r.capabilities) for x in s for p in x.parts), "a heavy part"
    shapes = {x.description.split("graph ")[1].split(",")[0] for x in s}
    assert shapes == {"cart", "chain", "tree", "star", "random", "none"}


def test_generator_is_seeded():
    a = generate_scenario(123, 4)
    b = generate_scenario(123, 4)
    c = generate_scenario(124, 4)
    assert a == b and a != c


def test_cart_has_pushers_that_move_only_large_parts():
    cart = make_cart()
    pushers = [r for r in cart.robots if r.capabilities == ["push"]]
    assert len(pushers) >= 2
    small = [p for p in cart.parts if p.capability == "grip"]
    assert small and all(p.radius < 1.0 for p in small)
    bed = next(p for p in cart.parts if p.id == "bed")
    assert bed.weight > max(r.capacity for r in cart.robots if "push" in r.capabilities)


def test_test50_is_held_out_fifty_from_another_seed_with_the_same_generator():
    test, train = load_suite("test50").scenarios, load_suite("paper50").scenarios
    assert len(test) == 50 and list(test) == build_suite("test50")
    assert manifest("test50")["generator"] == manifest("paper50")["generator"]
    assert manifest("test50")["seed"] != manifest("paper50")["seed"]
    # no scenario of the held-out suite is one of the training suite's, in any part
    assert not any(a.robots == b.robots or a.parts == b.parts for a in test for b in train)


def test_the_other_held_out_suites_are_fifty_each_from_their_own_seeds_and_share_nothing():
    """test50b to test50e: four more draws of fifty from the same generator, each seed its own, no
    scenario shared with the training suite or another held-out one."""
    from rescuebots.scenarios.library import HELD_OUT

    assert HELD_OUT[0] == "test50" and len(HELD_OUT) == 5
    seeds = {manifest(n)["seed"] for n in HELD_OUT} | {manifest("paper50")["seed"]}
    assert len(seeds) == 6
    layouts: set[str] = set()
    for name in ("paper50",) + HELD_OUT:
        suite = load_suite(name).scenarios
        assert len(suite) == 50 and manifest(name)["generator"] == manifest("paper50")["generator"]
        if name != "paper50" and name != "test50":
            assert list(suite) == build_suite(name)  # the files are what the recorded seed generates
        for s in suite:
            layout = repr((s.robots, s.parts))
            assert layout not in layouts, f"{s.name} repeats a scenario of another suite"
            layouts.add(layout)


def test_a_folder_whose_files_share_a_scenario_name_is_refused_naming_both(tmp_path):
    """Two files of one suite with one name: an export would keep one of them, and both would share
    their random streams (MODEL.md 16)."""
    import json

    import pytest

    from rescuebots.errors import RescueError
    from tests.helpers import base_data

    (tmp_path / "a.yaml").write_text(json.dumps(base_data(name="same")))
    (tmp_path / "b.json").write_text(json.dumps(base_data(name="other")))
    (tmp_path / "c.yml").write_text(json.dumps(base_data(name="same")))
    with pytest.raises(RescueError) as e:
        load_suite(tmp_path)
    msg = str(e.value)
    assert msg.startswith(f"{tmp_path / 'c.yml'}: name: scenario name 'same' is also the name in {tmp_path / 'a.yaml'}") and "\n" not in msg
    (tmp_path / "c.yml").write_text(json.dumps(base_data(name="third")))
    assert load_suite(tmp_path).names == ["same", "other", "third"]
