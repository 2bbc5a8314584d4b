"""Regimes: a named, coherent set of settings applied over any suite (MODEL.md 17).

* ``paper``: the paper's protocol. A robot waiting at a part for helpers waits for ever, repeating
  its call (``protocol.wait_patience: None``), as the paper's robots do; the paper's deadlocks,
  and the penalties they cost, are then part of the result, and only here do suite scores land on
  the paper's scale.
* ``extended``: our defaults as the scenario states them (a waiting robot gives up after
  ``protocol.wait_patience``, 300 steps by default), which answer questions the paper could not
  ask.

What the paper regime changes, and why only that: each of our defaults was checked against the
**paper** lines of MODEL.md. The only one that departs from the paper in a way that changes
results is the waiting robot's patience. The others either are the paper's (message loss 1%,
global messaging with no range, robots and pushed parts as bodies, moving obstacles, robots that
do not know where the parts are) or fill a silence of the paper (each robot's own map and view of
the deliveries, the seeded order in which robots decide, the in-bound angle), so no choice of the
paper's exists to put back. What repairs our own world's artefacts (a robot backing out of debris
it has just learnt, a moving obstacle turned round when wedged) holds in both regimes: the paper's
world had no such jams, so the paper regime drops our protocol choices, not our repairs.

A regime overrides the settings it names in every scenario of a suite, whatever the scenario
file says; settings it does not name stay as the file gives them. A study or comparison applies
its regime first and its own levels after, so a study of patience under the paper regime still
varies patience. Every stored result records its regime, and every report names it.

Add a regime with :func:`register`; look one up with :func:`get_regime`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterable, Sequence

from rescuebots.errors import RescueError
from rescuebots.model.scenario import Scenario

#: The regime of a stored result that records none: results stored before regimes were named ran
#: each scenario with its own settings, which is what ``extended`` does.
LEGACY = "extended"


@dataclass(frozen=True)
class Regime:
    """A named set of scenario settings.

    Attributes:
        name: The name (``paper``, ``extended``, or one registered).
        summary: One line for reports and ``--help``.
        settings: Dotted paths of scenario fields (``"protocol.wait_patience"``) to the value the
            regime gives them in every scenario.
    """

    name: str
    summary: str
    settings: dict[str, Any] = field(default_factory=dict)

    def apply(self, scenario: Scenario) -> Scenario:
        """``scenario`` with this regime's settings (validated as a scenario file would be)."""
        out = scenario
        for path, value in self.settings.items():
            out = _set(out, path.split("."), value)
        return out

    def apply_all(self, scenarios: Iterable[Scenario]) -> tuple[Scenario, ...]:
        """Every scenario of a suite under this regime, in order."""
        return tuple(self.apply(s) for s in scenarios)

    def describe(self) -> str:
        """``paper (the paper's protocol: ...; protocol.wait_patience none)``: the regime in words."""
        what = ", ".join(f"{k} {'none' if v is None else v}" for k, v in self.settings.items())
        return f"{self.name} ({self.summary}{'; ' + what if what else ''})"


def _set(model: Any, path: list[str], value: Any) -> Any:
    """A copy of the pydantic ``model`` with the field at ``path`` set to ``value`` (the regime's
    own values, checked by the tests against the fields' bounds; nothing else is revalidated)."""
    head, *rest = path
    if not hasattr(model, head):
        raise ValueError(f"a regime sets {'.'.join(path)!r}, which scenarios do not have")
    return model.model_copy(update={head: _set(getattr(model, head), rest, value) if rest else value})


_REGIMES: dict[str, Regime] = {}


def register(regime: Regime) -> Regime:
    """Add ``regime`` to the registry (a name can be registered once); returns it."""
    if regime.name in _REGIMES:
        raise ValueError(f"regime {regime.name!r} is already registered")
    _REGIMES[regime.name] = regime
    return regime


register(Regime("paper", "the paper's protocol: robots wait for helpers for ever", {"protocol.wait_patience": None}))
register(Regime("extended", "our defaults: each scenario's own settings, a waiting robot gives up after its patience"))


def regime_names() -> list[str]:
    """The registered regimes' names, ``paper`` first."""
    return list(_REGIMES)


def get_regime(name: Any, *, source: str | None = None, field: str = "--regime") -> Regime:
    """The regime called ``name``.

    Raises:
        RescueError: for a name no regime has, naming it, the field and the regimes there are.
    """
    if not isinstance(name, str) or name not in _REGIMES:
        raise RescueError(f"unknown regime {name!r}; use one of {', '.join(_REGIMES)}", source=source, field=field)
    return _REGIMES[name]


def read_regimes(value: Any, *, source: str | None = None, field: str = "regime") -> list[str]:
    """A ``regime:`` setting (a name, or a list of distinct names) as a list of known names.

    Raises:
        RescueError: for an unknown or repeated name, an empty list or a value of another type.
    """
    names: Sequence[Any] = value if isinstance(value, list) else [value]
    if not names:
        raise RescueError(f"must name at least one regime ({', '.join(_REGIMES)})", source=source, field=field)
    for n in names:
        get_regime(n, source=source, field=field)
    if len(set(names)) != len(names):
        raise RescueError(f"names a regime twice ({', '.join(names)}); list each once", source=source, field=field)
    return list(names)


def stored_regime(settings: dict[str, Any]) -> str:
    """The regime a stored experiment ran in (:data:`LEGACY` when it records none)."""
    return str(settings.get("regime", LEGACY))
