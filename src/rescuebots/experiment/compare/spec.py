"""A comparison's settings: the arms (a policy with its weights), the presets, the conditions
(message loss and range), and reading a preset."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, Any, Literal, Optional

from pydantic import Field

from rescuebots.engine.pack import suite_hash
from rescuebots.errors import RescueError
from rescuebots.experiment.presets import Spec, check_settings, checked, names_from, number, one_regime, preset_schema, read_preset, text, whole
from rescuebots.model.scenario import MAX_LENGTH, LocatedError
from rescuebots.scenarios.library import Suite, load_suite
from rescuebots.scenarios.regimes import LEGACY, get_regime, regime_names

#: The arms, by label: (policy, weights: ``intuitive`` or ``ga``, what it is).
ARMS: dict[str, tuple[str, str, str]] = {
    "immune-intuitive": ("immune", "intuitive", "the paper's protocol, intuitive weights (Table 1), conflict resolution"),
    "immune-ga": ("immune", "ga", "the paper's protocol, its best GA weights (the setting ga_weights: by default paper-ga, the paper's "
                                  "own Table 2; a weights file from `rescuebots optimize` for yours), conflict resolution"),
    "greedy": ("greedy", "intuitive", "each free robot takes the known part it reaches soonest"),
    "greedy-claim": ("greedy-claim", "intuitive", "greedy, and a robot that moves a part alone claims it in one message: the "
                                                  "others leave it alone (one on its way yields; of two claims, the lower id keeps it)"),
    "auction": ("auction", "intuitive", "MURDOCH-style single-item auction (Gerkey and Mataric 2002): announce, bid, award, "
                                        "re-announce when the awarded helpers are overdue, one auction per auctioneer at "
                                        "a time, with coalitions"),
    "cbba": ("cbba", "intuitive", "consensus-based bundle algorithm (bundles of protocol.bundle_length), with coalition slots"),
    "oracle": ("oracle", "intuitive", "full information: centralised, knows every part and the whole map from the start, and "
                                      "matches free robots to parts by travel time (myopic); neither optimal nor a bound"),
}


#: The arm every other is measured against.
REFERENCE = "immune-intuitive"


PRESETS: dict[str, dict[str, Any]] = {
    "compare-paper": {"suite": "paper50", "trials": 200, "chunk_trials": 50, "seed": 2013, "losses": [0.0, 0.01, 0.1, 0.3],
                      "ranges": [None, 25.0], "arms": list(ARMS), "ga_weights": "paper-ga", "regime": "extended"},
    "compare-small": {"suite": "small", "trials": 200, "chunk_trials": 50, "seed": 2013, "losses": [0.0, 0.01, 0.1, 0.3],
                      "ranges": [None, 25.0], "arms": list(ARMS), "ga_weights": "paper-ga", "regime": "extended"},
    "compare-quick": {"suite": "smoke", "trials": 8, "chunk_trials": 4, "seed": 2013, "losses": [0.0, 0.3],
                      "ranges": [None, 25.0], "arms": list(ARMS), "ga_weights": "paper-ga", "regime": "extended"},
}


def _losses(v: Any) -> list[float]:
    if not isinstance(v, list) or not v or not all(number(x) and 0 <= x <= 1 for x in v):
        raise ValueError("must be a list of loss probabilities from 0 to 1, e.g. [0, 0.01, 0.1]")
    return _once([float(x) for x in v], "losses")


def _ranges(v: Any) -> list[float | None]:
    if not isinstance(v, list) or not v or not all(x is None or (number(x) and 0 < x <= MAX_LENGTH) for x in v):
        raise ValueError(f"must be a list of ranges: numbers above 0 and at most {MAX_LENGTH:,g}, or null for global messaging")
    return _once([None if x is None else float(x) for x in v], "ranges")


_arm_names = names_from(ARMS, "list of arms")


def _arms(v: Any) -> list[str]:
    _arm_names(v)
    if REFERENCE not in v:
        raise ValueError(f"must include {REFERENCE}, the arm the others are measured against")
    return _once(v, "arms")


class CompareSpec(Spec):
    """A comparison's settings (every key of a preset; a file gives ``base`` and those it changes)."""

    suite: text("must be a name or a path") = Field(description="the suite: a shipped name (paper50) or a folder of scenario files")
    trials: whole(1, 1_000_000, "trials of each arm in each condition, on common random numbers")
    chunk_trials: whole(1, 100_000, "trials per stored chunk (what a killed run may lose)")
    seed: whole(0, 2**63 - 1, "the seed of the trials")
    losses: checked(list[Annotated[float, Field(ge=0, le=1)]], _losses, min_length=1,
                    description="message loss levels: the probability a recipient misses a message")
    ranges: checked(list[Optional[Annotated[float, Field(gt=0, le=MAX_LENGTH)]]], _ranges, min_length=1,
                    description="communication ranges in world units; null: global messaging")
    arms: checked(list[Literal[tuple(ARMS)]], _arms, min_length=1, description=f"the arms compared; must include {REFERENCE}")
    ga_weights: text("must be a name or a path") = Field(description="the weights of immune-ga: paper-ga, or a weights file")
    regime: checked(Literal[tuple(regime_names())], one_regime("a comparison"), description="the regime the comparison runs in")


@dataclass(frozen=True)
class Condition:
    """Message loss (probability per recipient) and communication range (world units; None: global)."""

    loss: float
    crange: float | None

    @property
    def label(self) -> str:
        return f"loss {self.loss:g}, range {'global' if self.crange is None else f'{self.crange:g}'}"


def conditions(settings: dict[str, Any]) -> list[Condition]:
    """Every condition of a comparison, range by range, loss by loss."""
    return [Condition(float(loss), None if r is None else float(r)) for r in settings["ranges"] for loss in settings["losses"]]


def load_compare_preset(spec: str, regime: str | None = None) -> dict[str, Any]:
    """A comparison preset by name (``compare-paper``, ``compare-small``, ``compare-quick``) or from a YAML/JSON file.

    A file holds ``base`` (a preset name, default ``compare-quick``) and any keys of :data:`PRESETS`
    to override, e.g. ``{base: compare-paper, trials: 50, losses: [0, 0.1], regime: paper}``.
    ``regime`` (a regime's name, from ``--regime``) replaces the preset's. Everything is checked
    here, before anything runs.

    Raises:
        RescueError: naming the file and the field, for an unknown name, key or regime, a bad
            value, or a loss, range or arm listed twice (or two that the report writes alike).
    """
    from rescuebots.model.weights import load_weights

    out, data = read_preset(spec, PRESETS, "compare-quick")
    name = out.pop("preset")
    out = check_settings(CompareSpec, out | data, spec, keys_hint="base or ") | {"preset": name}
    if regime is not None:
        out["regime"] = get_regime(regime).name
    try:
        load_suite(out["suite"])
    except RescueError as e:
        raise RescueError(e.detail, source=spec, field="suite") from None
    if "immune-ga" in out["arms"]:
        try:
            load_weights(out["ga_weights"])
        except RescueError as e:
            raise RescueError(e.detail, source=spec, field="ga_weights") from None
    return out


def compare_schema() -> dict[str, Any]:
    """The JSON Schema of a comparison's preset files."""
    return preset_schema(CompareSpec, "rescuebots comparison", list(PRESETS), "compare-quick")


def _once(levels: list[Any], key: str) -> list[Any]:
    """``levels``, refused when one is listed twice or two read the same in the report (a
    condition is stored by its label: the run would stop on the store's unique key)."""
    seen: dict[str, Any] = {}
    for i, x in enumerate(levels):
        text = x if key == "arms" else "global" if x is None else f"{x:g}"
        if text in seen:
            same = "is listed twice" if seen[text] == x else f"repeats {seen[text]!r}: both are {text} in the report"
            raise LocatedError((key, i), f"{'null' if x is None else repr(x)} {same}; list each "
                                         f"{dict(losses='loss', ranges='range', arms='arm')[key]} once")
        seen[text] = x
    return levels


def compare_settings(preset: str | dict[str, Any]) -> tuple[dict[str, Any], Suite]:
    """The settings of a comparison (a preset name or file, or a mapping of its keys) and its suite."""
    p = load_compare_preset(preset) if isinstance(preset, str) else dict(preset)
    suite = load_suite(p["suite"])
    p.setdefault("preset", "custom")
    p["regime"] = get_regime(p.get("regime", LEGACY), field="regime").name
    p["suite_hash"] = suite_hash(suite.scenarios)
    p["n_scenarios"] = len(suite)
    return p, suite


def arm_weights(settings: dict[str, Any], arm: str) -> list[float]:
    """The weights an arm runs with (only the immune protocol reads them)."""
    from rescuebots.model.weights import load_weights

    source = settings["ga_weights"] if ARMS[arm][1] == "ga" else "intuitive"
    return [float(v) for v in load_weights(source)]


def condition_suite(suite: Suite, cond: Condition, regime: str = LEGACY) -> list[Any]:
    """The suite's scenarios in ``regime``, then with the condition's message loss and range
    (everything else as it is)."""
    return [s.model_copy(update={"communication": s.communication.model_copy(update={"loss": cond.loss, "range": cond.crange})})
            for s in get_regime(regime).apply_all(suite.scenarios)]
