"""The reproduction's settings: the presets (the paper's experiment, its robust edition and their
quick versions), what each evaluation scores and their plan, and reading a preset."""

from __future__ import annotations

from typing import Any, Literal, Union

from pydantic import Field, model_validator

from rescuebots.engine.pack import suite_hash
from rescuebots.errors import RescueError
from rescuebots.experiment.presets import Spec, as_check, check_settings, check_suites, checked, one_of, preset_schema, read_preset, text, whole
from rescuebots.scenarios.library import HELD_OUT, Suite, load_suite
from rescuebots.scenarios.regimes import get_regime, read_regimes, regime_names

PRESETS: dict[str, dict[str, Any]] = {
    "paper": {"suite": "paper50", "test_suites": list(HELD_OUT), "regime": ["paper", "extended"], "ga_runs": 15, "population": 20,
              "max_generations": 30, "ga_trials": 1, "final_trials": 1000, "test_trials": 200, "decisions": 1, "chunk_trials": 100,
              "seed": 2013},
    "quick": {"suite": "smoke", "test_suites": ["test50", "test50b"], "regime": ["paper", "extended"], "ga_runs": 3, "population": 10,
              "max_generations": 6, "ga_trials": 1, "final_trials": 40, "test_trials": 4, "decisions": 1, "chunk_trials": 20, "seed": 2013},
    "robust": {"suite": "paper50", "test_suites": list(HELD_OUT), "regime": ["paper", "extended"], "ga_runs": 5, "population": 20,
               "max_generations": 20, "ga_trials": 0, "study_design": "ga-box", "reevaluate": 1, "validation_trials": 20,
               "objective": "mean", "converge": 0, "final_trials": 500, "test_trials": 200, "chunk_trials": 100, "seed": 2013},
    "robust-quick": {"suite": "smoke", "test_suites": ["test50"], "regime": ["paper", "extended"], "ga_runs": 2, "population": 8,
                     "max_generations": 4, "ga_trials": 0, "study_design": "ga-box", "reevaluate": 1, "validation_trials": 4,
                     "objective": "mean", "converge": 0, "final_trials": 6, "test_trials": 3, "chunk_trials": 6, "seed": 2013},
}


#: The robust edition's settings and their defaults (the paper's experiment): a preset without
#: them is the paper's.
ROBUST_DEFAULTS: dict[str, Any] = {"test_suites": [], "objective": "mean", "study_design": "near-intuitive", "reevaluate": 0, "validation_trials": 0, "converge": 1,
                                   "optimizer_runs": 0, "regime": ["extended"], "test_trials": 0, "decisions": 0}


#: Presets that are smoke tests: their reports say so at the top.
SMOKE_PRESETS = ("quick", "robust-quick")


#: The four evaluations: label -> (weights source, conflicts).
EVALUATIONS: dict[str, tuple[str, bool]] = {
    "ga-cr": ("ga-cr", True),
    "ga-nocr": ("ga-nocr", False),
    "intuitive-nocr": ("intuitive", False),
    "intuitive-cr": ("intuitive", True),
}


GA_KINDS = {"ga-cr": True, "ga-nocr": False}


#: Bounds of a preset's settings: (least, most). Seeds fit SQLite's and the engine's integers.
#: ``ga_trials`` 0 asks the trials study to choose.
BOUNDS: dict[str, tuple[int, int]] = {
    "ga_runs": (1, 1000), "population": (2, 10_000), "max_generations": (1, 100_000), "ga_trials": (0, 10_000),
    "final_trials": (1, 1_000_000), "chunk_trials": (1, 100_000), "seed": (0, 2**63 - 1),
    "reevaluate": (0, 1), "validation_trials": (0, 100_000), "converge": (0, 1), "optimizer_runs": (0, 1000),
    "test_trials": (0, 1_000_000), "decisions": (0, 1),
}


#: The conflict decisions taken apart (``decisions: 1``): label -> the one decision on. Scored with
#: the intuitive weights, so that the weights stay fixed and only the decisions change.
DECISION_ARMS: dict[str, str] = {"intuitive-only-in-process": "in-process", "intuitive-only-in-bound": "in-bound",
                                 "intuitive-only-aiding": "aiding"}


def _test_suites(v: Any) -> list[str]:
    if not isinstance(v, list) or not all(isinstance(x, str) and 0 < len(x) <= 4096 for x in v):
        raise ValueError("must be a list of suite names or paths (empty: none)")
    return v


def _objectives() -> tuple[str, ...]:
    from rescuebots.optim.objectives import OBJECTIVES

    return tuple(OBJECTIVES)


def _bounded(key: str, description: str) -> Any:
    return whole(*BOUNDS[key], description)


class ReproduceSpec(Spec):
    """A reproduction's settings. The robust edition's (from ``test_suites`` on in
    :data:`ROBUST_DEFAULTS`) may be left out: the paper's experiment is then what runs."""

    suite: text("must be a suite name or path") = Field(description="the training suite: a shipped name (paper50) or a folder")
    test_suites: checked(list[str], _test_suites, description="held-out suites scored with every arm (names or folders; none: [])") = ROBUST_DEFAULTS["test_suites"]
    regime: checked(Union[list[Literal[tuple(regime_names())]], Literal[tuple(regime_names())]], as_check(read_regimes),
                    description="the regimes the experiment runs in, each whole (a name or a list)") = ROBUST_DEFAULTS["regime"]
    ga_runs: _bounded("ga_runs", "independent GA runs per arm")
    population: _bounded("population", "the GA's population")
    max_generations: _bounded("max_generations", "generations of each GA run at most")
    ga_trials: _bounded("ga_trials", "trials per evaluation of a weight set in the GA (0: the trials study chooses)")
    final_trials: _bounded("final_trials", "trials of each final evaluation on the training suite")
    chunk_trials: _bounded("chunk_trials", "trials per stored chunk (what a killed run may lose)")
    seed: _bounded("seed", "the experiment's seed")
    objective: checked(str, one_of(_objectives, got=True),
                       description="what a weight set is scored by: the mean, q90, median or trimmed mean of the suite score") = ROBUST_DEFAULTS["objective"]
    study_design: Literal["ga-box", "near-intuitive"] = Field(ROBUST_DEFAULTS["study_design"],
        description="the trials study's weight sets (ga_trials: 0): ga-box, the GA's own [-1, 1]^7; near-intuitive, the earlier study's")
    reevaluate: _bounded("reevaluate", "1: the robust GA draws new trials each generation") = ROBUST_DEFAULTS["reevaluate"]
    validation_trials: _bounded("validation_trials", "trials of the validation batch that picks each run's winner (0: none)") = ROBUST_DEFAULTS["validation_trials"]
    converge: _bounded("converge", "1: a GA run stops when it stalls (the paper's); 0: the whole budget") = ROBUST_DEFAULTS["converge"]
    optimizer_runs: _bounded("optimizer_runs", "runs of each other optimiser at the GA's budget (0: none)") = ROBUST_DEFAULTS["optimizer_runs"]
    test_trials: _bounded("test_trials", "trials of each final evaluation on a held-out suite (0: final_trials)") = ROBUST_DEFAULTS["test_trials"]
    decisions: _bounded("decisions", "1: each conflict decision alone, with the intuitive weights") = ROBUST_DEFAULTS["decisions"]

    @model_validator(mode="before")
    @classmethod
    def _shorthand(cls, data: Any) -> Any:
        """``test_suite: NAME``, the earlier single held-out suite, is ``test_suites: [NAME]``."""
        if isinstance(data, dict) and "test_suite" in data:
            data = dict(data)
            v = data.pop("test_suite")
            data["test_suites"] = [v] if isinstance(v, str) and v else [] if v == "" else v
        return data


def reproduce_schema() -> dict[str, Any]:
    """The JSON Schema of a reproduction's preset files."""
    return preset_schema(ReproduceSpec, "rescuebots reproduction", list(PRESETS), "quick")


def option(settings: dict[str, Any], key: str) -> Any:
    """A robust-edition setting of ``settings``, or its default (the paper's)."""
    return settings.get(key, ROBUST_DEFAULTS[key])


def load_preset(spec: str, regime: str | None = None) -> dict[str, Any]:
    """A preset by name (``paper``, ``quick``) or from a YAML/JSON file, checked in full.

    A file holds ``base`` (``paper`` or ``quick``, default ``quick``) and any keys of
    :data:`PRESETS` to override, e.g. ``{base: paper, ga_runs: 5, final_trials: 200}``. Every
    value is checked against :data:`BOUNDS` and the suites are resolved here, so nothing about the
    settings can fail once the simulation has started. ``regime`` (a regime's name, from
    ``--regime``) replaces the preset's regimes by that one. ``test_suite: NAME`` is kept as a
    shorthand for ``test_suites: [NAME]``.

    Raises:
        RescueError: for an unknown name, a missing file, an unknown key, a bad value, an unknown
            suite or regime, a held-out suite to train on, a held-out suite named twice or equal
            to the training suite, or a population the optimisers would refuse, naming the file and
            the field.
    """
    out, data = read_preset(spec, PRESETS, "quick")
    preset = out.pop("preset")
    # a setting the preset and the file leave out stays out (the paper's; see option()), so that
    # the experiment's identity, its settings' key, names only what was given
    out = check_settings(ReproduceSpec, out | data, spec, keys_hint="base or ", exclude_unset=True) | {"preset": preset}
    if regime is not None:
        out["regime"] = [get_regime(regime).name]
    # what the optimisers themselves would refuse, minutes into the run
    if option(out, "reevaluate") and out["population"] <= 5:
        raise RescueError(f"must exceed the GA's five parents with reevaluate: 1 (got {out['population']})", source=spec, field="population")
    if option(out, "optimizer_runs") and out["population"] < 4:
        raise RescueError(f"must be at least 4 for NSGA-II in the optimiser comparison (optimizer_runs; got {out['population']})",
                          source=spec, field="population")
    check_suites(spec, out["suite"], option(out, "test_suites"))
    return out


def reproduce_settings(preset: str | dict[str, Any]) -> tuple[dict[str, Any], Suite, list[Suite]]:
    """The settings of a preset (a name, or a mapping with the keys of :data:`PRESETS`), its
    training suite and its held-out suites (none, one or several)."""
    p = load_preset(preset) if isinstance(preset, str) else dict(preset)
    suite = load_suite(p["suite"])
    p.setdefault("preset", "custom")
    p["suite_hash"] = suite_hash(suite.scenarios)
    p["n_scenarios"] = len(suite)
    p["regime"] = list(option(p, "regime"))
    tests = [load_suite(t) for t in option(p, "test_suites")]
    p["test_suites"] = list(option(p, "test_suites"))
    p["test_suite_hashes"] = [suite_hash(t.scenarios) for t in tests]
    return p, suite, tests


def ga_settings(settings: dict[str, Any], conflicts: bool, trials: int | None = None, regime: str = "extended") -> dict[str, Any]:
    """The optimiser settings of one GA step (``trials``: the GA's trials, when the study chose
    them) in ``regime``."""
    out = {
        "suite": settings["suite"], "suite_hash": settings["suite_hash"], "conflicts": conflicts, "optimizer": "ga",
        "runs": settings["ga_runs"], "population": settings["population"], "max_generations": settings["max_generations"],
        "trials": trials or settings["ga_trials"], "elitism": 1, "mutation": "uniform", "mutation_rate": 0.1,
        "rel_tol": 0.01 if option(settings, "converge") else 0.0, "window": 3, "seed": settings["seed"] + (0 if conflicts else 1),
        "regime": regime,
    }
    # the robust settings, only where they differ from the paper's
    out |= {k: settings[k] for k in ("objective", "reevaluate", "validation_trials") if option(settings, k) != ROBUST_DEFAULTS[k]}
    if option(settings, "validation_trials"):
        out["validation_seed"] = settings["seed"]  # one validation batch for every GA and optimiser of the experiment
    return out


def suite_tags(settings: dict[str, Any]) -> list[str]:
    """The suites of a reproduction by tag: ``train``, then ``test-1``, ``test-2``, ... for the
    held-out suites in the order the settings list them."""
    return ["train"] + [f"test-{i + 1}" for i in range(len(option(settings, "test_suites")))]


def suite_name(settings: dict[str, Any], tag: str) -> str:
    """The name of the suite a tag of :func:`suite_tags` stands for."""
    return settings["suite"] if tag == "train" else option(settings, "test_suites")[int(tag.split("-")[1]) - 1]


def trials_of(settings: dict[str, Any], tag: str) -> int:
    """Trials of each final evaluation on the suite ``tag``: ``final_trials`` on the training
    suite, ``test_trials`` (or ``final_trials`` when 0) on each held-out one."""
    return settings["final_trials"] if tag == "train" else (option(settings, "test_trials") or settings["final_trials"])


def evaluation_plan(settings: dict[str, Any]) -> list[tuple[str, str, Any, str, str]]:
    """Every final evaluation of a reproduction: (label, weights source, conflicts, suite tag,
    regime), the label being ``REGIME/TAG/ARM``. In each regime the paper's four on the training
    suite come first; with ``decisions: 1`` the intuitive weights with each conflict decision alone
    (on the training suite); with the optimiser comparison, each optimiser's winner (with conflict
    resolution); then every arm but the decisions' on each held-out suite."""
    plan = []
    for regime in option(settings, "regime"):
        arms = [(label, f"{regime}/{source}" if source.startswith("ga-") else source, conflicts)
                for label, (source, conflicts) in EVALUATIONS.items()]
        arms += [(f"opt-{arm}", f"{regime}/opt-{arm}", True) for arm in (OPTIMIZER_ARMS if option(settings, "optimizer_runs") else ())]
        for tag in suite_tags(settings):
            plan += [(f"{regime}/{tag}/{label}", source, conflicts, tag, regime) for label, source, conflicts in arms]
            if tag == "train" and option(settings, "decisions"):
                plan += [(f"{regime}/{tag}/{label}", "intuitive", [decision], tag, regime) for label, decision in DECISION_ARMS.items()]
    return plan


#: The optimisers compared at the GA's budget: label -> optimiser settings.
OPTIMIZER_ARMS: dict[str, dict[str, Any]] = {
    "cma": {"optimizer": "cma"},
    "random": {"optimizer": "random"},
    "nsga2": {"optimizer": "nsga2", "objectives": ["time", "messages"]},
}


def arm_settings(settings: dict[str, Any], arm: str, trials: int, regime: str = "extended") -> dict[str, Any]:
    """The optimiser settings of one arm of the optimiser comparison (the robust GA's budget), in ``regime``."""
    base = ga_settings(settings, True, trials, regime)
    return base | OPTIMIZER_ARMS[arm] | {"runs": settings["optimizer_runs"], "seed": settings["seed"] + 10 + list(OPTIMIZER_ARMS).index(arm)}
