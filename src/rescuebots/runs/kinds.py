"""The kinds of experiment a store holds, in one registry, and opening an experiment by its settings.

A kind (:class:`Kind`) is a name (stored with each experiment), what a report calls one and
several, and where its spec loader, runner, completeness check and report builder live (dotted
names, resolved when used: this layer sits below the optimiser and the experiments, which
register here). :func:`open_experiment` registers an experiment of any kind in the store under
the key of its settings (:func:`settings_key`), or finds it to resume."""

from __future__ import annotations

import hashlib
import importlib
import json
from dataclasses import dataclass
from typing import Any, Callable

from rescuebots.errors import RescueError
from rescuebots.store import Store


@dataclass(frozen=True)
class Kind:
    """One kind of experiment.

    Attributes:
        name: Stored with each experiment of the kind (the store's ``experiments.kind``), and the
            command that runs it (``rescuebots NAME``).
        one: What a report or a message calls one ("a comparison").
        many: And several ("2 comparisons").
        load: Where its spec is read (``"module:function"``; ``(spec, regime) -> settings``: a preset's
            name or a file, and a regime to override the spec's), or ``""`` for a kind without one.
        run: Where it is run into a store (``"module:function"``; ``(spec, store, *, resume, dask,
            progress, command) -> key``).
        finished: Where it is asked whether an experiment is stored in full (``(store, key, settings) -> bool``).
        report: Where its report is built from a store alone (``(store, out, key) -> Path``), or ``""``
            for a kind that has none of its own.
        parts: The prefix of the kinds its parts are stored under (a reproduction's optimiser runs are
            ``reproduce-ga-cr``, ...), or ``""``.
        schema: Where the JSON Schema of its spec files is made (``() -> dict``; from its pydantic
            settings model), or ``""``.
    """

    name: str
    one: str
    many: str
    load: str
    run: str
    finished: str = ""
    report: str = ""
    parts: str = ""
    schema: str = ""

    def function(self, what: str) -> Callable[..., Any]:
        """The function its ``what`` (``"load"``, ``"run"``, ``"finished"``, ``"report"``, ``"schema"``) names, imported."""
        ref = getattr(self, what)
        if not ref:
            raise LookupError(f"an experiment of kind {self.name!r} has no {what}")
        module, name = ref.split(":")
        return getattr(importlib.import_module(module), name)

    def count(self, n: int) -> str:
        """``a comparison``, ``an optimisation``, ``3 studies``."""
        if n == 1:
            return f"{'an' if self.one[0] in 'aeiou' else 'a'} {self.one}"
        return f"{n} {self.many}"


_KINDS: dict[str, Kind] = {}


def register(kind: Kind) -> Kind:
    """Add ``kind`` to the registry (its name must be new); returns it.

    Raises:
        ValueError: a kind of that name is registered already.
    """
    if kind.name in _KINDS:
        raise ValueError(f"an experiment kind named {kind.name!r} is registered already")
    _KINDS[kind.name] = kind
    return kind


def kinds(reported: bool = False) -> tuple[Kind, ...]:
    """Every registered kind, in registry order (``reported``: only those with a report of their own)."""
    return tuple(k for k in _KINDS.values() if k.report or not reported)


def kind(name: str) -> Kind:
    """The kind called ``name``; a part's kind (``reproduce-ga-cr``) is its whole's.

    Raises:
        KeyError: no kind has that name.
    """
    if name in _KINDS:
        return _KINDS[name]
    for k in _KINDS.values():
        if k.parts and name.startswith(k.parts):
            return k
    raise KeyError(f"no experiment kind is called {name!r}")


def find_experiment(store: Store, name: str, prefix: str | None) -> str:
    """The key of the one experiment of kind ``name`` in ``store`` (or the one whose key starts with ``prefix``).

    Raises:
        RescueError: none, or several without a prefix that picks one (listing them).
    """
    keys = [k for k in store.experiments(name) if prefix is None or k.startswith(prefix)]
    if len(keys) == 1:
        return keys[0]
    what = kind(name)
    if not keys:
        raise RescueError(f"holds no {what.one}" + (f" with id {prefix!r}" if prefix else "") + f"; see 'rescuebots runs list --store "
                          f"{store.path}'", source=str(store.path), field="--experiment" if prefix else None)
    raise RescueError(f"holds {what.count(len(keys))} ({', '.join(keys)}); choose one with --experiment ID", source=str(store.path),
                      field="--experiment")


#: The kinds shipped: the paper's reproduction, the comparison of policies, studies, the weights' landscape, optimisers compared over runs, and a weight optimisation.
for _k in (
    Kind("reproduce", "reproduction", "reproductions", "rescuebots.experiment.reproduce.spec:load_preset",
         "rescuebots.experiment.reproduce.runner:run_reproduce", "rescuebots.experiment.reproduce.runner:is_finished",
         "rescuebots.experiment.reproduce.report:build_report", parts="reproduce-",
         schema="rescuebots.experiment.reproduce.spec:reproduce_schema"),
    Kind("compare", "comparison", "comparisons", "rescuebots.experiment.compare.spec:load_compare_preset",
         "rescuebots.experiment.compare.runner:run_compare", "rescuebots.experiment.compare.runner:is_finished",
         "rescuebots.experiment.compare.report:build_compare_report", schema="rescuebots.experiment.compare.spec:compare_schema"),
    Kind("study", "study", "studies", "rescuebots.experiment.study.spec:load_study", "rescuebots.experiment.study.runner:run_study",
         "rescuebots.experiment.study.runner:is_finished", "rescuebots.experiment.study.report:build_study_report",
         schema="rescuebots.experiment.study.spec:study_schema"),
    Kind("landscape", "landscape", "landscapes", "rescuebots.experiment.landscape.spec:load_landscape_preset",
         "rescuebots.experiment.landscape.runner:run_landscape", "rescuebots.experiment.landscape.runner:is_finished",
         "rescuebots.experiment.landscape.report:build_landscape_report", schema="rescuebots.experiment.landscape.spec:landscape_schema"),
    Kind("optimizers", "comparison of optimisers", "comparisons of optimisers", "rescuebots.experiment.optimizers.spec:load_optimizers_preset",
         "rescuebots.experiment.optimizers.runner:run_optimizers", "rescuebots.experiment.optimizers.runner:is_finished",
         "rescuebots.experiment.optimizers.report:build_optimizers_report", parts="optimizers-",
         schema="rescuebots.experiment.optimizers.spec:optimizers_schema"),
    Kind("optimize", "optimisation", "optimisations", "", "rescuebots.optim.loop:optimize"),
):
    register(_k)


def settings_key(settings: dict[str, Any]) -> str:
    """A stable key of an experiment's settings."""
    return hashlib.sha256(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:16]


def legacy_key(settings: dict[str, Any], existing: dict[str, dict[str, Any]]) -> str | None:
    """The key in ``existing`` of the experiment of ``settings`` stored before regimes were named:
    one whose settings are these without ``regime``, when these are in the regime such an
    experiment ran in (:data:`rescuebots.scenarios.regimes.LEGACY`, ``extended``); else None."""
    from rescuebots.scenarios.regimes import LEGACY

    if settings.get("regime") != LEGACY:
        return None
    old = settings_key({k: v for k, v in settings.items() if k != "regime"})
    return old if old in existing and "regime" not in existing[old] else None


def open_experiment(store: Store, settings: dict[str, Any], resume: bool, kind: str = "optimize") -> str:
    """Register (or, with ``resume``, find) the experiment of ``settings`` in ``store``.

    With ``resume``, an experiment of these settings stored before regimes were named (no
    ``regime`` in its settings: it ran in ``extended``) is the one resumed when ``settings`` are in
    ``extended`` (:func:`legacy_key`); in another regime it is a different experiment, refused.

    Raises:
        RescueError: without ``resume`` when the store already holds this experiment; with
            ``resume`` when it holds one of this kind with other settings (naming them).
    """
    key = settings_key(settings)
    existing = store.experiments(kind)
    old = legacy_key(settings, existing) if resume and key not in existing else None
    if old is not None:
        store.add_experiment(old, kind, existing[old])
        return old
    if key in existing and not resume:
        raise RescueError("already holds this experiment; add --resume to continue it, or give a new store", source=str(store.path))
    if resume and existing and key not in existing:
        other = next(iter(existing.values()))
        diff = sorted(k for k in set(other) | set(settings) if other.get(k) != settings.get(k))
        raise RescueError(f"holds an experiment with other settings ({', '.join(diff)}); resume with the same settings or use a new store",
                          source=str(store.path))
    store.add_experiment(key, kind, settings)
    return key


@dataclass
class Progress:
    """Progress callbacks: ``step(label, total)`` starts a step, ``advance(label, n)`` moves it."""

    step: Callable[[str, int], None] = lambda label, total: None
    advance: Callable[[str, int], None] = lambda label, n: None
