"""A landscape's settings: the presets, the settings model and reading a preset.

A landscape maps the suite score over directions of the seven weights (only a weight set's
direction matters: :mod:`rescuebots.model.cost`), in three stages, each on common random numbers
with the intuitive weights: the *map* (``directions`` quasi-random directions, scored on the
training suite and on the pooled held-out suites), the *confirmation* (the ``confirm`` best
directions of the map's training scores, scored again on fresh trials of both) and the *slice*
(a ``slice`` x ``slice`` grid of directions round the best confirmed one, on the training suite).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from rescuebots.errors import RescueError
from rescuebots.experiment.presets import (
    Spec,
    check_settings,
    check_suites,
    checked,
    one_regime,
    pooled_suites,
    preset_schema,
    read_preset,
    suite_names,
    text,
    whole,
)
from rescuebots.scenarios.library import HELD_OUT
from rescuebots.scenarios.regimes import LEGACY, get_regime, regime_names

PRESETS: dict[str, dict[str, Any]] = {
    "landscape": {"suite": "paper50", "test_suites": list(HELD_OUT), "directions": 2048, "trials": 8, "test_trials": 2,
                  "confirm": 16, "confirm_trials": 32, "confirm_test_trials": 8, "slice": 11, "slice_trials": 8,
                  "chunk_directions": 64, "seed": 2051, "regime": "extended"},
    "landscape-quick": {"suite": "smoke", "test_suites": ["small"], "directions": 16, "trials": 2, "test_trials": 1,
                        "confirm": 3, "confirm_trials": 2, "confirm_test_trials": 1, "slice": 3, "slice_trials": 2,
                        "chunk_directions": 8, "seed": 2051, "regime": "extended"},
}


#: Presets that are smoke tests: their reports say so at the top.
SMOKE_PRESETS = ("landscape-quick",)


class LandscapeSpec(Spec):
    """A landscape's settings (every key of a preset; a file gives ``base`` and those it changes)."""

    suite: text("must be a name or a path") = Field(description="the training suite: the map and the confirmation choose on it")
    test_suites: checked(list[str], suite_names, min_length=1,
                         description="held-out suites, pooled into one sample of scenarios: nothing is chosen on them")
    directions: whole(2, 65_536, "directions of the map (quasi-random on the sphere; a power of two balances them)")
    trials: whole(1, 10_000, "trials of each direction on the training suite")
    test_trials: whole(1, 10_000, "trials of each direction on each held-out scenario")
    confirm: whole(1, 1_000, "the best directions of the map scored again on fresh trials")
    confirm_trials: whole(1, 10_000, "fresh trials of each confirmed direction on the training suite")
    confirm_test_trials: whole(1, 10_000, "fresh trials of each confirmed direction on each held-out scenario")
    slice: whole(2, 101, "points on each side of the slice's grid round the best confirmed direction")
    slice_trials: whole(1, 10_000, "trials of each slice point on the training suite: the map's first (at most trials)")
    chunk_directions: whole(1, 65_536, "directions per stored chunk (what a killed run may lose)")
    seed: whole(0, 2**63 - 1, "the seed of the directions and of the trials")
    regime: checked(Literal[tuple(regime_names())], one_regime("a landscape"), description="the regime the landscape runs in")


def load_landscape_preset(spec: str, regime: str | None = None) -> dict[str, Any]:
    """A landscape preset by name (``landscape``, ``landscape-quick``) or from a YAML/JSON file.

    A file holds ``base`` (a preset name, default ``landscape-quick``) and any keys of
    :data:`PRESETS` to override, e.g. ``{base: landscape, directions: 256, regime: paper}``.
    ``regime`` (from ``--regime``) replaces the preset's. Everything is checked here, before
    anything runs.

    Raises:
        RescueError: naming the file and the field, for an unknown name, key, suite or regime, a
            bad value, a held-out suite to train on, a held-out suite named twice or equal to the
            training suite, more directions to confirm than the map has, or more slice trials than
            map trials.
    """
    out, data = read_preset(spec, PRESETS, "landscape-quick")
    name = out.pop("preset")
    out = check_settings(LandscapeSpec, out | data, spec, keys_hint="base or ") | {"preset": name}
    if regime is not None:
        out["regime"] = get_regime(regime).name
    if out["confirm"] > out["directions"]:
        raise RescueError(f"must be at most the map's {out['directions']} directions (got {out['confirm']})", source=spec, field="confirm")
    if out["slice_trials"] > out["trials"]:
        raise RescueError(f"must be at most the map's {out['trials']} trials (got {out['slice_trials']}): the slice is compared with the "
                          "intuitive weights on the map's first trials", source=spec, field="slice_trials")
    check_suites(spec, out["suite"], out["test_suites"])
    return out


def landscape_schema() -> dict[str, Any]:
    """The JSON Schema of a landscape's preset files."""
    return preset_schema(LandscapeSpec, "rescuebots landscape", list(PRESETS), "landscape-quick")


def landscape_settings(preset: str | dict[str, Any]) -> tuple[dict[str, Any], list[Any], list[Any]]:
    """The settings of a landscape (a preset name or file, or a mapping of its keys), its training
    scenarios and its held-out scenarios (the held-out suites' in the order listed), as the files
    give them (the runner puts them in the landscape's regime)."""
    p = load_landscape_preset(preset) if isinstance(preset, str) else dict(preset)
    p.setdefault("preset", "custom")
    regime = get_regime(p.get("regime", LEGACY), field="regime")
    p["regime"] = regime.name
    train, test = pooled_suites(p)
    return p, train, test
