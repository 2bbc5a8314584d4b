"""The allocation policies, one entry each: what the engine compiles for a mission's policy.

A policy is a module of hooks (compiled functions with the names and signatures of
:data:`HOOKS`, all optional) and one :class:`Policy` entry here. The seam
(:mod:`rescuebots.engine.phases.allocation`) is written from this registry while compiling: it
calls the hooks of the mission's policy. The engine is compiled for the group of every registered
policy (:func:`group_key`), so one compilation serves any of them; a process that registers a
policy compiles an engine that includes it, and the shipped policies' cached engine stays as it
is. A hook a policy does not define is skipped (``sensed_cost``: the robot does not pick a part it
senses, the policy decides).

This module is plain Python (no numba): the registry is read while compiling, never inside
compiled code. Adding a policy is its module and one :func:`register` call (the how-to in the
documentation shows one end to end)::

    from rescuebots.engine.allocators.registry import Policy, register

    register(Policy("nearest", "mypackage.nearest", "each searching robot takes the part it senses nearest"))
"""

from __future__ import annotations

import hashlib
import importlib
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import ModuleType

#: The hooks a policy may define, each with its signature. ``mb`` is the mission's handle, whose
#: fields are the mission's records: ``mb.c``, ``mb.rb``, ``mb.bd`` (the robots' bids), ``mb.pt``,
#: ``mb.cm``, ``mb.log``, ``mb.sc``, ``mb.count``, and the records of policy state ``mb.immune``,
#: ``mb.auction``, ``mb.oracle``, ``mb.cbba``, ``mb.known`` and ``mb.orders`` (:data:`STATE_GROUPS`);
#: ``cur`` is the buffer of the messages heard, ``nb`` the one being filled this step, ``t`` the step.
HOOKS = {
    "hear_call": "(r, m, j, sender, cur, nb, t, mb) -> None: robot r hears call m from sender for part j",
    "hear_bid": "(r, m, j, sender, cur, mb) -> None: robot r hears bid m for part j from sender",
    "hear_claim": "(r, m, j, sender, cur, t, mb) -> None: robot r hears claim m from sender: it took part j",
    "hear_award": "(r, m, j, cur, t, mb) -> None: robot r hears that part j was awarded (message m)",
    "hear_entry": "(r, m, cur, t, mb) -> None: robot r hears another's entry for a task (message m)",
    "settle": "(nb, t, mb) -> None: once a step, after the messages, pending decisions are settled",
    "sensed_cost": "(r, j, dist, theta, mb) -> float: what searching robot r minimises over the parts it senses "
                   "(j at dist, angle theta); without it the robot does not pick one itself",
    "took": "(r, j, nb, t, mb) -> None: searching robot r has just gone for part j, which it sensed (replies into buffer nb)",
    "compete": "(r, best, best_c, nb, t, mb) -> None: busy robot r sensed part best, cheaper by best_c than its own",
}


#: Bits of :attr:`Policy.flags`, read by :func:`rescuebots.engine.state.new_mission`.
FLAG_CONFLICTS, FLAG_FULL, FLAG_QUIET = 1, 2, 4
#: The records of policy state a policy may ask for (:attr:`Policy.state`), each with its bit of
#: :attr:`Policy.flags`: the mission's record of that name is sized under the policies that ask for
#: it and empty under the others (:mod:`rescuebots.engine.fields`).
STATE_GROUPS = {"immune": 8, "auction": 16, "oracle": 32, "cbba": 64, "known": 128, "orders": 256}
FLAG_IMMUNE, FLAG_AUCTION, FLAG_ORACLE, FLAG_CBBA, FLAG_KNOWN, FLAG_ORDERS = STATE_GROUPS.values()
#: What a mission driven from outside (:mod:`rescuebots.env`) needs whatever its policy: what each
#: robot knows of the parts, and room for its orders.
FLAG_DRIVEN = FLAG_KNOWN | FLAG_ORDERS


@dataclass(frozen=True)
class Policy:
    """One allocation policy.

    Attributes:
        name: The name users give (``--allocator``, ``run_mission(allocator=...)``, study files).
        module: The dotted name of its module of hooks (:data:`HOOKS`).
        summary: One line: what it implements.
        full_information: It knows what no robot could (the whole map and every part from the start):
            a reference, not a competitor; its robots keep no knowledge of their own (MODEL.md 15).
        conflicts: The conflict switch (MODEL.md 9) applies to it (only the immune protocol's robots make
            conflict decisions).
        quiet: Its robots send no messages (a centralised policy needs none).
        state: The records of policy state it needs sized (:data:`STATE_GROUPS`; each declared in
            :mod:`rescuebots.engine.fields`): ``"immune"``, ``"auction"`` (an auctioneer's book of bids),
            ``"oracle"``, ``"cbba"`` (CBBA's bids, bundles and paths; ``protocol.bundle_length``),
            ``"known"`` (what each robot knows of the parts) and ``"orders"`` (orders from outside). Every
            policy has the robots' bids (``Bids``).
        listed: Offered to users (False: the learning environment's driven policy, which alone delivers nothing).
        key: Its compile-time constant (set by the registry, see :func:`register`).
    """

    name: str
    module: str
    summary: str
    full_information: bool = False
    conflicts: bool = False
    quiet: bool = False
    state: tuple[str, ...] = ()
    listed: bool = True
    key: str = field(default="", compare=False)

    @property
    def flags(self) -> int:
        """What the engine sets up for its missions, a bit mask of the ``FLAG_`` constants."""
        return ((FLAG_CONFLICTS if self.conflicts else 0) | (FLAG_FULL if self.full_information else 0)
                | (FLAG_QUIET if self.quiet else 0) | sum(STATE_GROUPS[g] for g in set(self.state)))

    def hooks(self) -> ModuleType:
        """Its module of hooks, imported."""
        return importlib.import_module(self.module)


_SHIPPED = (
    Policy("immune", "rescuebots.engine.allocators.immune", "the paper's immune protocol: calls, bids, suppression and "
           "the three conflict decisions", conflicts=True, state=("immune",)),
    Policy("greedy", "rescuebots.engine.allocators.greedy", "each free robot takes the known part it reaches soonest"),
    Policy("auction", "rescuebots.engine.allocators.auction", "a MURDOCH-style single-item auction over the lossy channel",
           state=("auction",)),
    Policy("oracle", "rescuebots.engine.allocators.oracle", "a centralised, omniscient myopic matching (a reference, "
           "neither optimal nor a bound)", full_information=True, quiet=True, state=("oracle",)),
    Policy("cbba", "rescuebots.engine.allocators.cbba", "the consensus-based bundle algorithm with coalition slots",
           state=("cbba", "known")),
    Policy("none", "rescuebots.engine.allocators.driven", "no policy of its own: robots search until an order from "
           "outside sends them (the learning environment's)", listed=False, state=("known", "orders")),
    Policy("greedy-claim", "rescuebots.engine.allocators.greedy_claim", "greedy, and a robot that moves a part alone "
           "claims it in one message; others leave a claimed part alone"),
)
_POLICIES: list[Policy] = [replace(p, key=p.name) for p in _SHIPPED]


def _key(p: Policy) -> str:
    """The compile-time constant that names policy ``p`` in compiled code (and in numba's cache): a shipped
    policy's name; a registered one's name and a digest of its module's source, so that an edited
    module never meets machine code compiled from the old one."""
    path = getattr(p.hooks(), "__file__", None)
    digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16] if path else "nofile"
    return f"{p.name}@{digest}"


def register(policy: Policy) -> int:
    """Add ``policy`` to the registry; returns its number (``c.allocator`` in its missions).

    Raises:
        ValueError: a policy of that name is registered, one of its hooks is not compiled, or it asks for a
            state group there is not.
    """
    if any(p.name == policy.name for p in _POLICIES):
        raise ValueError(f"an allocation policy named {policy.name!r} is registered already")
    bad = [g for g in policy.state if g not in STATE_GROUPS]
    if bad:
        raise ValueError(f"policy {policy.name}: state {', '.join(bad)} is not a group (groups: {', '.join(STATE_GROUPS)})")
    mod = policy.hooks()
    from numba import config  # (plain Python, NUMBA_DISABLE_JIT=1, has no compiled functions to check)

    for name in HOOKS:
        if hasattr(mod, name) and not config.DISABLE_JIT and not hasattr(getattr(mod, name), "py_func"):
            raise ValueError(f"policy module {policy.module}: its hook {name} is not a compiled function (decorate it with numba.njit)")
    _POLICIES.append(replace(policy, key=_key(policy)))
    return len(_POLICIES) - 1


def policies() -> tuple[Policy, ...]:
    """Every registered policy, by number."""
    return tuple(_POLICIES)


def names() -> tuple[str, ...]:
    """The names users may give, in registry order (the driven policy is not one)."""
    return tuple(p.name for p in _POLICIES if p.listed)


def number(name: str) -> int:
    """The number of the policy called ``name`` (listed or not).

    Raises:
        ValueError: no policy has that name.
    """
    for i, p in enumerate(_POLICIES):
        if p.name == name:
            return i
    raise ValueError(f"unknown allocator {name!r}: choose one of {', '.join(names())}")


def by_key(key: str) -> Policy:
    """The policy whose compile-time constant is ``key``."""
    for p in _POLICIES:
        if p.key == key:
            return p
    raise KeyError(f"no allocation policy has the key {key!r}")


_GROUPS: dict[str, tuple[tuple[int, Policy], ...]] = {}


def group_key() -> str:
    """The key of every policy registered now, as one group: the engine compiled for it serves a
    mission of any of them (choosing by ``c.allocator`` at run time). It names the group's policies
    by their keys, so a process that registers one compiles the engine anew (once), and one that
    does not shares the shipped policies' cached engine."""
    key = "all@" + hashlib.sha256("|".join(p.key for p in _POLICIES).encode()).hexdigest()[:16]
    _GROUPS.setdefault(key, tuple(enumerate(_POLICIES)))
    return key


def members(key: str) -> tuple[tuple[int, Policy], ...]:
    """The policies (with their numbers) a compile-time key stands for: one policy's key, or a
    :func:`group_key`."""
    if key in _GROUPS:
        return _GROUPS[key]
    p = by_key(key)
    return ((_POLICIES.index(p), p),)
