"""Allocation: the seam between the world and an allocation policy (MODEL.md 8, 9 and 15).

The phases call these functions and nothing of a policy directly; each calls the hook of the
mission's policy (:data:`rescuebots.engine.allocators.registry.HOOKS`) that says what it decides:

- :func:`hear_call`: a robot hears a call for a part (who answers, and how: a bid, a move, or
  only remembering the part as free);
- :func:`hear_bid`, :func:`hear_claim`, :func:`hear_award` and :func:`hear_entry`: a robot hears
  another's bid, claim, award or consensus entry (how bids are compared);
- :func:`settle`: once a step, after the messages, pending decisions are settled (who wins);
- :func:`sensed_cost`: what a searching robot that senses parts minimises when it picks one,
  and :func:`took`: what it does once it has picked one (a claim, say);
- :func:`compete`: a busy robot senses a part that costs it less than its own (when a busy robot
  may leave its task).

The first argument, ``pol``, is a compile-time constant: the key of one registered policy
(:class:`~rescuebots.engine.allocators.registry.Policy`) or of the group of all of them
(:func:`~rescuebots.engine.allocators.registry.group_key`). Each function here is written while
compiling, from the registry: for one policy its body calls that policy's hook (or nothing, if the
policy has none); for the group it calls the hook of the mission's policy (``c.allocator``),
which is how the engine runs (one compiled engine serves every policy, as a comparison needs).
The key names the policies by their own keys, so numba's cache never serves an engine compiled
for another registry. ``pol`` enters compiled code at the entry points made per key
(:func:`rescuebots.engine.kernel.simulate_for`, :func:`rescuebots.engine.kernel.run_chunk_for`,
:func:`rescuebots.engine.mission.advance_for`) and is passed down the step unchanged. Run as plain
Python (``NUMBA_DISABLE_JIT=1``), the same bodies are written at the call.

What every policy shares stays here: a searching robot goes for the part it picked
(:func:`found_by_search`), a robot waiting at a part too heavy for it calls for helpers
(:func:`call_for_helpers`), orders from outside are obeyed (:func:`obey`), and a mission that keeps
CBBA's tables of what each robot knows (CBBA's, and a driven one) learns of parts heard of or seen.
Adding a policy is its module and one registry entry: nothing here changes.

Policies (MODEL.md 15; :func:`rescuebots.engine.allocators.registry.policies`):

- ``immune`` (:mod:`~rescuebots.engine.allocators.immune`): the paper's protocol, bids and
  suppression, and with conflicts on the three conflict decisions (each switchable: ``protocol.conflicts``);
- ``greedy`` (:mod:`~rescuebots.engine.allocators.greedy`): each free robot takes the known part
  it can reach soonest; heavy parts gather helpers first-come; a busy robot never leaves its task
  (the conflict switch does not apply, and no aid is called for);
- ``greedy-claim`` (:mod:`~rescuebots.engine.allocators.greedy_claim`): greedy, and a robot that
  goes for a part it moves alone claims it in one message; a robot that hears a claim leaves the
  part alone for ``recall_interval`` steps and, on its way to it, yields (of two claims in one step
  the lower id keeps the part);
- ``auction`` (:mod:`~rescuebots.engine.allocators.auction`): a MURDOCH-style single-item auction,
  announce, bid and award over the lossy channel, the caller the auctioneer, with coalitions of
  the cheapest bids for parts that need several robots;
- ``oracle`` (:mod:`~rescuebots.engine.allocators.oracle`): the full-information reference,
  centralised and omniscient, a myopic matching of the free robots to the work left whenever the
  situation changes, and no messages: neither optimal nor a bound;
- ``cbba`` (:mod:`~rescuebots.engine.allocators.cbba`): the consensus-based bundle algorithm,
  bundles of ``bundle_length`` tasks and consensus over the robots that hear each other, with
  coalition slots for parts that need several robots;
- ``none`` (:mod:`~rescuebots.engine.allocators.driven`): no hook at all, for missions driven from
  outside (:mod:`rescuebots.env`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numba import njit, types
from numba.core.errors import TypingError
from numba.extending import overload

from rescuebots.engine.allocators import cbba
from rescuebots.engine.allocators.registry import HOOKS, members, names, policies
from rescuebots.engine.phases.common import (
    APPROACH,
    CALL_WAIT,
    DELIVERED,
    EV_CALL,
    EV_CLAIM,
    EV_DROP,
    EV_FOUND,
    EV_LEAVE,
    FAILED,
    HELP,
    LEAVE_ORDERED,
    M_X,
    M_Y,
    MSG_CLAIM,
    NO_ORDER,
    ORDER_SEARCH,
    PUSH,
    SEARCH,
    WAIT,
    announce_free,
    detach,
    event,
    go_for,
    post,
    post_call,
)

#: The names users may give, in the registry's order (``c.allocator`` is a policy's number there).
ALLOCATOR_NAMES = names()
#: Policies that know what no robot could (the whole map and every part from the start): references, not competitors.
FULL_INFORMATION = tuple(p.name for p in policies() if p.full_information)

_JIT = {"error_model": "numpy"}


@njit(cache=True)
def _nothing(*args) -> None:
    """The hook of a policy that does not define one."""
    return None


@njit(cache=True)
def _unwilling(*args) -> float:
    """``sensed_cost`` of a policy that defines none: the robot picks no part itself (the policy decides)."""
    return np.inf


def _key(pol) -> str:
    """The policy key ``pol`` (a string in plain Python, a string literal's type while compiling)."""
    if isinstance(pol, str):
        return pol
    if isinstance(pol, types.StringLiteral):
        return pol.literal_value
    raise TypingError(f"the allocation policy must be a compile-time constant (a registered policy's key), not {pol}")


_BODIES: dict[tuple[str, str], Callable] = {}
_HOOKS: dict[tuple[str, str], Callable] = {}


def _hook_for(key: str, hook: str, default) -> Callable:
    """Hook ``hook`` of the policies key ``key`` stands for (:func:`~rescuebots.engine.allocators.registry.members`):
    one policy's own (``default`` if it has none), or, for a group, a function that calls the hook
    of the mission's policy (``mb.c.allocator``), written from the registry."""
    if (key, hook) in _HOOKS:
        return _HOOKS[key, hook]
    group = members(key)
    if len(group) == 1:
        fn = getattr(group[0][1].hooks(), hook, default)
    else:
        params = HOOKS[hook][1:HOOKS[hook].index(")")]
        env = {"default": default}
        lines = [f"def {hook}_of_the_mission({params}):", "    a = mb.c.allocator"]
        for n, p in group:
            if hasattr(p.hooks(), hook):
                env[f"h{n}"] = getattr(p.hooks(), hook)
                lines += [f"    {'elif' if len(env) > 2 else 'if'} a == {n}:", f"        return h{n}({params})"]
        lines.append(f"    return default({params})")
        exec("\n".join(lines), env)  # noqa: S102 - the source is ours, from the registry's names
        fn = njit(error_model="numpy", inline="always")(env[f"{hook}_of_the_mission"])
    _HOOKS[key, hook] = fn
    return fn


def _seam(hook: str, default, inline: str = "always"):
    """Make the seam function whose body ``make(h)`` calls hook ``h``, the policy's ``hook`` (``default`` when
    the policy has none): compiled, resolved for the policy while compiling (an overload); as plain
    Python, resolved at the call."""

    def deco(make: Callable) -> Callable:
        def body(key: str) -> Callable:
            if (hook, key) not in _BODIES:
                _BODIES[hook, key] = make(_hook_for(key, hook, default))
            return _BODIES[hook, key]

        def seam(pol, *args):
            return body(_key(pol))(pol, *args)

        seam.__name__ = seam.__qualname__ = make.__name__
        seam.__doc__ = make.__doc__
        seam.__module__ = make.__module__

        @overload(seam, inline=inline, prefer_literal=True, strict=False, jit_options=_JIT)
        def _typed(pol, *args):
            return make(_hook_for(_key(pol), hook, default))

        return seam

    return deco


def policy_flags(pol, allocator: int) -> int:
    """What the engine sets up for a mission of policy number ``allocator``, one of those key ``pol``
    stands for (:attr:`~rescuebots.engine.allocators.registry.Policy.flags`)."""
    return dict(members(_key(pol)))[allocator].flags


@overload(policy_flags, prefer_literal=True, jit_options=_JIT)
def _policy_flags(pol, allocator):
    group = members(_key(pol))
    flags = tuple(p.flags for _, p in group)
    first = group[0][0]  # a group's numbers are 0, 1, ...; one policy's is its own
    return lambda pol, allocator: flags[allocator - first]


@_seam("hear_call", _nothing)
def hear_call(h):
    """``hear_call(pol, r, m, j, sender, cur, nb, t, mb)``: robot ``r`` hears call ``m`` (of buffer ``cur``)
    from ``sender`` for part ``j``; replies go into buffer ``nb`` (``mb``: the mission's handle)."""

    def f(pol, r, m, j, sender, cur, nb, t, mb):
        h(r, m, j, sender, cur, nb, t, mb)
        kn = mb.known
        if kn.known.shape[0] > 0:  # CBBA's robots, and those of a driven mission, learn of the part
            cbba.learn(r, j, mb.cm.msg[cur, m, M_X], mb.cm.msg[cur, m, M_Y], kn)
    return f


@_seam("hear_bid", _nothing)
def hear_bid(h):
    """``hear_bid(pol, r, m, j, sender, cur, mb)``: robot ``r`` hears bid ``m`` for part ``j`` from ``sender``."""

    def f(pol, r, m, j, sender, cur, mb):
        h(r, m, j, sender, cur, mb)
    return f


@_seam("hear_claim", _nothing)
def hear_claim(h):
    """``hear_claim(pol, r, m, j, sender, cur, t, mb)``: robot ``r`` hears claim ``m`` (of buffer ``cur``)
    from ``sender``: it took part ``j``."""

    def f(pol, r, m, j, sender, cur, t, mb):
        h(r, m, j, sender, cur, t, mb)
    return f


@_seam("took", _nothing)
def took(h):
    """``took(pol, r, j, nb, t, mb)``: searching robot ``r`` has just gone for part ``j``, which it
    sensed (:func:`found_by_search`); what it says goes into buffer ``nb``."""

    def f(pol, r, j, nb, t, mb):
        h(r, j, nb, t, mb)
    return f


@_seam("hear_award", _nothing)
def hear_award(h):
    """``hear_award(pol, r, m, j, cur, t, mb)``: robot ``r`` hears that part ``j`` was awarded (message ``m`` of buffer ``cur``)."""

    def f(pol, r, m, j, cur, t, mb):
        h(r, m, j, cur, t, mb)
    return f


@_seam("hear_entry", _nothing)
def hear_entry(h):
    """``hear_entry(pol, r, m, cur, t, mb)``: robot ``r`` hears another's entry for a task (CBBA's consensus, message ``m``)."""

    def f(pol, r, m, cur, t, mb):
        h(r, m, cur, t, mb)
    return f


@_seam("settle", _nothing, inline="never")
def settle(h):
    """``settle(pol, nb, t, mb)``: step 1b, pending decisions are settled; winners go (messages into buffer ``nb``)."""

    def f(pol, nb, t, mb):
        h(nb, t, mb)
    return f


@_seam("sensed_cost", _unwilling)
def sensed_cost(h):
    """``sensed_cost(pol, r, j, dist, theta, mb)``: what searching robot ``r`` minimises over the parts it senses
    (``j`` at ``dist``, angle ``theta``); infinite for a policy that decides for its robots."""

    def f(pol, r, j, dist, theta, mb):
        return h(r, j, dist, theta, mb)
    return f


@_seam("compete", _nothing)
def compete(h):
    """``compete(pol, r, best, best_c, nb, t, mb)``: busy robot ``r`` sensed part ``best``, cheaper for it by
    ``best_c`` than its own: it may compete for it."""

    def f(pol, r, best, best_c, nb, t, mb):
        h(r, best, best_c, nb, t, mb)
    return f


@njit(cache=True, error_model="numpy", inline="always")
def saw(r: int, j: int, c, kn, pt) -> None:
    """Robot ``r`` senses part ``j`` lying (every policy's robots see it; CBBA's, and those of a mission
    that keeps what each robot knows, learn of it)."""
    if kn.known.shape[0] > 0:
        cbba.learn(r, j, pt.px[j], pt.py[j], kn)


@njit(cache=True, error_model="numpy")
def obey(nb: int, t: int, c, rb, bd, pt, cm, mb, log) -> None:
    """Step 0b, after the faults and before anything else: the orders given from outside (``orders.order``, set by
    :mod:`rescuebots.env` between two steps, on what the robots were doing then) are carried out,
    and cleared; messages go into buffer ``nb``, sent this step.

    An order is ``ORDER_SEARCH`` (leave any task and search) or a part (go for it, where the robot
    believes it is, and broadcast a claim). A robot that leaves a part it holds lets go of it and
    announces it as free, as a conflict's loser does (MODEL.md 9); a robot given a new task drops
    its pending bid (the policy does not send it elsewhere on an old bid). Orders that change
    nothing are no-ops: searching while searching, the part it already has, a part delivered, a
    part it cannot move, or a failed robot. A mission not driven from outside has no orders (its
    record is empty).
    """
    order = mb.orders.order
    if order.shape[0] == 0:
        return
    kn = mb.known
    sc = mb.sc
    count = mb.count
    for r in range(c.R):
        a = order[r]
        if a == NO_ORDER:
            continue
        order[r] = NO_ORDER
        st = rb.state[r]
        j0 = rb.target[r]
        if st == FAILED or (a == ORDER_SEARCH and st == SEARCH):
            continue
        if a >= 0 and (pt.status[a] == DELIVERED or ((c.caps[r] >> c.pbit[a]) & 1) == 0 or (a == j0 and st != SEARCH)):
            continue
        bd.part[r] = -1
        if st == WAIT or st == PUSH:
            detach(r, j0, c, pt)
            if log.on:
                event(log, t, EV_DROP, r, j0, 0.0, 0.0)
            announce_free(r, j0, nb, t, c, rb, pt, cm, sc, count, log)
        if a == ORDER_SEARCH:
            rb.state[r] = SEARCH
            rb.target[r] = -1
            rb.wp_until[r] = 0
            if log.on and j0 >= 0:
                event(log, t, EV_LEAVE, r, j0, float(LEAVE_ORDERED), 0.0)
            continue
        x = pt.px[a]
        y = pt.py[a]
        if kn.known.shape[0] > 0 and kn.known[r, a]:
            x = kn.x[r, a]  # where it believes the part is (MODEL.md 14)
            y = kn.y[r, a]
        go_for(r, a, HELP, t, x, y, rb)
        if post(nb, MSG_CLAIM, 0, r, a, 0.0, c.rcapy[r], t, c, cm, count, pt) and log.on:
            event(log, t, EV_CLAIM, r, a, 0.0, 0.0)


@njit(cache=True, error_model="numpy", inline="always")
def found_by_search(r: int, best: int, best_c: float, t: int, rb, pt, log):
    """A searching robot goes for the part it sensed that costs it least (equation 3), where it sees it."""
    go_for(r, best, APPROACH, t, pt.px[best], pt.py[best], rb)
    if log.on:
        event(log, t, EV_FOUND, r, best, best_c, 0.0)




@njit(cache=True, error_model="numpy")
def call_for_helpers(r: int, t: int, nb: int, c, rb, pt, cm, count: np.ndarray, log):
    """Robot ``r`` waits at a part too heavy for the robots there: the lowest-id robot waiting calls
    for helpers, and again every ``recall_interval`` steps."""
    j = rb.target[r]
    lowest = True
    for q in range(r):
        if rb.target[q] == j and rb.state[q] == WAIT:
            lowest = False
            break
    if lowest and t - pt.last_call[j] >= c.recall:
        pt.last_call[j] = t
        need = c.pw[j] - pt.att_cap[j]
        if post_call(nb, CALL_WAIT, r, j, need, t, c, rb, pt, cm, count) and log.on:
            event(log, t, EV_CALL, r, j, float(CALL_WAIT), need)
