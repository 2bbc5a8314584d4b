"""A comparison of optimisers over runs: its settings, presets, and each optimiser's settings.

Every optimiser runs ``runs`` independent runs at one budget (the same population, generations,
trials per weight set and validation batch), each in its own stored experiment; each run's
winner (the champion with the best score on the validation batch) is then scored on fresh trials
of the training suite and of the pooled held-out suites, beside the intuitive weights on the same
trials. The unit of the comparison is the run. With NSGA-II among them, each of its runs' last
front is scored again on ``front_trials`` fresh trials common to every run (and the intuitive
weights), so that the fronts are compared on the same missions and shown with their noise.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field

from rescuebots.experiment.presets import (
    Spec,
    check_settings,
    check_suites,
    checked,
    names_from,
    one_regime,
    pooled_suites,
    preset_schema,
    read_preset,
    suite_names,
    text,
    whole,
)
from rescuebots.optim.loop import OPTIMIZERS
from rescuebots.scenarios.library import HELD_OUT
from rescuebots.scenarios.regimes import LEGACY, get_regime, regime_names

PRESETS: dict[str, dict[str, Any]] = {
    "optimizers": {"suite": "paper50", "test_suites": list(HELD_OUT), "optimizers": list(OPTIMIZERS), "runs": 10, "population": 16,
                   "max_generations": 10, "trials": 2, "validation_trials": 10, "final_trials": 20, "test_trials": 4,
                   "front_trials": 20, "margin": 0.02, "seed": 2063, "regime": "extended"},
    "optimizers-quick": {"suite": "smoke", "test_suites": ["small"], "optimizers": list(OPTIMIZERS), "runs": 3, "population": 8,
                         "max_generations": 2, "trials": 1, "validation_trials": 2, "final_trials": 2, "test_trials": 1,
                         "front_trials": 2, "margin": 0.02, "seed": 2063, "regime": "extended"},
}


#: Presets that are smoke tests: their reports say so at the top.
SMOKE_PRESETS = ("optimizers-quick",)

#: NSGA-II's objectives here (its first, mean S, picks its champions like every other optimiser's).
NSGA2_OBJECTIVES = ["time", "messages"]

#: The NSGA-II behind ``nsga2`` (recorded in its runs' settings, so that runs of the earlier,
#: in-house one are never taken for its).
NSGA2_IMPLEMENTATION = "pymoo"


def _margin(v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < 1:
        raise ValueError(f"must be a share above 0 and below 1 of the intuitive weights' mean S, e.g. 0.02 (got {v!r})")
    return float(v)


def _optimizers(v: Any) -> list[str]:
    names_from(OPTIMIZERS, "list of optimisers", got=True)(v)
    if len(set(v)) != len(v):
        raise ValueError("lists an optimiser twice; list each once")
    return v


class OptimizersSpec(Spec):
    """A comparison of optimisers' settings (every key of a preset; a file gives ``base`` and those it changes)."""

    suite: text("must be a name or a path") = Field(description="the training suite: every optimiser runs on it")
    test_suites: checked(list[str], suite_names, min_length=1,
                         description="held-out suites, pooled into one sample of scenarios: no optimiser sees them")
    optimizers: checked(list[Literal[tuple(OPTIMIZERS)]], _optimizers, min_length=1, description="the optimisers compared")
    runs: whole(2, 1000, "independent runs of each optimiser (the unit of the comparison)")
    population: whole(6, 10_000, "weight sets per generation (the GA keeps five parents, so at least 6)")
    max_generations: whole(1, 100_000, "generations of every run (a fixed budget: no run stops early)")
    trials: whole(1, 10_000, "trials per weight set per generation (the same for the whole generation, fresh for the next)")
    validation_trials: whole(1, 100_000, "trials of the validation batch that picks each run's winner among its champions")
    final_trials: whole(1, 1_000_000, "fresh trials of each run's winner (and the intuitive weights) on the training suite")
    test_trials: whole(1, 1_000_000, "trials of each run's winner (and the intuitive weights) on each held-out scenario")
    front_trials: whole(0, 1_000_000, "fresh common trials of the training suite on which every NSGA-II run's last front is "
                        "scored again, with the intuitive weights (0: none)")
    margin: checked(float, _margin, gt=0, lt=1, description="the equivalence margin: a share of the intuitive weights' mean S")
    seed: whole(0, 2**63 - 1, "the seed of the runs and of the final trials")
    regime: checked(Literal[tuple(regime_names())], one_regime("a comparison of optimisers"),
                    description="the regime every run and evaluation is in")


def load_optimizers_preset(spec: str, regime: str | None = None) -> dict[str, Any]:
    """A comparison of optimisers by preset name (``optimizers``, ``optimizers-quick``) or from a YAML/JSON file.

    A file holds ``base`` (a preset name, default ``optimizers-quick``) and any keys of
    :data:`PRESETS` to override, e.g. ``{base: optimizers, runs: 20, optimizers: [ga, cma]}``.
    ``regime`` (from ``--regime``) replaces the preset's. Everything is checked here, before
    anything runs.

    Raises:
        RescueError: naming the file and the field, for an unknown name, key, suite, optimiser or
            regime, a bad value, a held-out suite to train on, or a held-out suite named twice or
            equal to the training suite.
    """
    out, data = read_preset(spec, PRESETS, "optimizers-quick")
    name = out.pop("preset")
    out = check_settings(OptimizersSpec, out | data, spec, keys_hint="base or ") | {"preset": name}
    if regime is not None:
        out["regime"] = get_regime(regime).name
    check_suites(spec, out["suite"], out["test_suites"])
    return out


def optimizers_schema() -> dict[str, Any]:
    """The JSON Schema of a comparison of optimisers' preset files."""
    return preset_schema(OptimizersSpec, "rescuebots comparison of optimisers", list(PRESETS), "optimizers-quick")


def optimizers_settings(preset: str | dict[str, Any]) -> tuple[dict[str, Any], list[Any], list[Any]]:
    """The settings (a preset name or file, or a mapping of its keys), the training scenarios and
    the held-out scenarios (pooled, in the order listed), as their files give them."""
    p = load_optimizers_preset(preset) if isinstance(preset, str) else dict(preset)
    p.setdefault("preset", "custom")
    p["regime"] = get_regime(p.get("regime", LEGACY), field="regime").name
    train, test = pooled_suites(p)
    return p, train, test


def optimizer_settings(settings: dict[str, Any], optimizer: str) -> dict[str, Any]:
    """The driver's settings (:func:`rescuebots.optim.loop.optimize`) of one optimiser's runs: the
    comparison's budget, conflict resolution on, parents scored again each generation, a fixed
    budget (no early stop), one validation batch for every optimiser, a seed of its own."""
    out = {
        "suite": settings["suite"], "suite_hash": settings["suite_hash"], "conflicts": True, "optimizer": optimizer,
        "runs": settings["runs"], "population": settings["population"], "max_generations": settings["max_generations"],
        "trials": settings["trials"], "elitism": 1, "mutation": "uniform", "mutation_rate": 0.1, "rel_tol": 0.0, "window": 3,
        "seed": settings["seed"] + 1 + OPTIMIZERS.index(optimizer), "regime": settings["regime"], "reevaluate": 1,
        "validation_trials": settings["validation_trials"], "validation_seed": settings["seed"],
    }
    if optimizer == "nsga2":
        out["objectives"] = list(NSGA2_OBJECTIVES)
        out["implementation"] = NSGA2_IMPLEMENTATION
    return out


def final_seed(settings: dict[str, Any]) -> int:
    """The engine seed of the final evaluations (no run and no validation batch draws from it)."""
    from rescuebots.optim.loop import run_seed

    return run_seed(settings["seed"], 2_000_003)


def front_seed(settings: dict[str, Any]) -> int:
    """The engine seed of the fronts' fresh trials (distinct from every run's, the validation
    batch's and the final evaluations')."""
    from rescuebots.optim.loop import run_seed

    return run_seed(settings["seed"], 2_000_005)

