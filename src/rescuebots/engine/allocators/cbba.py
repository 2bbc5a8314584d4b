"""The consensus-based bundle algorithm, CBBA (MODEL.md 15), with coalition slots.

After Choi, Brunet and How, "Consensus-based decentralized auctions for robust task assignment",
IEEE Trans. Robotics 25(4), 2009: each robot builds a *bundle* of at most ``bundle_length`` tasks
greedily (phase 1), and the robots agree on the winner of every task by exchanging their winning
bids with the robots that hear them (phase 2). A robot outbid on a task of its bundle releases it
and every task it added after it. Everything goes through the same lossy, ranged channel as every
message; a robot knows only the parts it sensed or heard of (a call, or another's bid).

The rules are ours where the paper has none (no published CBBA has coalitions):

- **Tasks are slots.** Part ``j`` offers slots ``(j, 0), (j, 1), ...`` (at most :data:`SLOTS`, or
  the team size). A robot may bid on slot ``s`` only if it believes slots ``0 .. s-1`` are won by
  other robots whose capacities together are short of the part's weight, and it holds at most one
  slot of a part. So a light part has one slot, and a heavy one as many as the capacities of its
  winners need.
- **Score.** A robot's path is executed in order: to a part, then (pushing it) to the goal, then to
  the next. A task's reward is ``DISCOUNT ** (arrival step)``, its arrival time along the path
  (straight lines at full speed): a time-discounted reward, which has the diminishing marginal
  gain CBBA needs to converge. A bid is the best marginal gain of inserting the task into the
  path.
- **Consensus** (a simplification of Choi et al.'s Table 1 that needs no vector of timestamps):
  each robot keeps, per task, the winner it believes, that winner's bid and capacity, and the step
  of the information. A heard entry replaces a robot's own when its bid is higher (ties to the
  lower id), or when it is newer news of the same winner; a winner withdraws a task by a newer
  entry with no winner. Every entry that changes is broadcast again the next step (so news
  travels across a ranged network), and every winner repeats its entries every
  ``recall_interval`` steps; an entry not confirmed for two of those intervals lapses (its winner
  failed, or its news was lost), and the task is free again.
- **Execution.** A free robot goes for the first task of its path; a robot on its way that is
  outbid turns back to search; a robot at its part holds its slot (its bid becomes :data:`HOLD`)
  until the part is delivered or it leaves it (out of patience), when it withdraws.

A searching robot does not go straight for a part it senses: it learns of it, and bids. A busy
robot never leaves a part it is at; the conflict switch does not apply. The weights are not used.

Its hooks (:data:`rescuebots.engine.allocators.registry.HOOKS`): :func:`hear_entry` (another's
winning bid) and :func:`settle` (release, bundle, execution, broadcast); without ``sensed_cost`` a
searching robot picks no part itself (the consensus decides). The seam calls :func:`learn` (a part
sensed or called) for any mission that keeps these tables (CBBA's, and a driven one).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from rescuebots.engine.phases.common import (
    APPROACH,
    EV_BID,
    EV_CLAIM,
    FAILED,
    HELP,
    MSG_ENTRY,
    M_CAP,
    M_COST,
    M_PART,
    M_ROUND,
    M_SUB,
    M_X,
    M_Y,
    PUSH,
    SEARCH,
    WAIT,
    event,
    go_for,
    gone,
    hyp,
    post_at,
)

#: The most slots a part offers (a coalition of at most this many robots).
SLOTS = 6
#: The reward of a task reached ``t`` steps from now is ``DISCOUNT ** t``.
DISCOUNT = 0.999
#: The bid of a robot at its part: nobody outbids it.
HOLD = 1e9


@njit(cache=True, error_model="numpy", inline="always")
def n_slots_for(R: int) -> int:
    """Slots per part in a team of ``R``."""
    return min(R, SLOTS)


@njit(cache=True, error_model="numpy", inline="always")
def n_slots(c) -> int:
    """Slots per part."""
    return n_slots_for(c.R)


@njit(cache=True, error_model="numpy")
def learn(r: int, j: int, x: float, y: float, kn) -> None:
    """Robot ``r`` knows of part ``j`` at (x, y) (it sensed it, or heard of it)."""
    if not kn.known[r, j] or kn.x[r, j] != x or kn.y[r, j] != y:
        kn.known[r, j] = True
        kn.x[r, j] = x
        kn.y[r, j] = y
        kn.dirty[r] = True


@njit(cache=True, error_model="numpy", inline="always")
def _better(y1: float, w1: int, y2: float, w2: int) -> bool:
    return w2 < 0 or y1 > y2 or (y1 == y2 and w1 < w2)


@njit(cache=True, error_model="numpy")
def hear_entry(r: int, m: int, cur: int, t: int, mb) -> None:
    """Robot ``r`` hears another's entry for a task (part ``M_PART``, slot and winner in ``M_SUB``):
    consensus on the highest bid, newer news of the same winner, withdrawals."""
    c, cb, kn, cm = mb.c, mb.cbba, mb.known, mb.cm
    msg = cm.msg
    j = int(msg[cur, m, M_PART])
    S = n_slots(c)
    code = int(msg[cur, m, M_SUB])
    s = code % S
    w = code // S - 1  # -1: withdrawn
    k = j * S + s
    yb = msg[cur, m, M_COST]
    tau = int(msg[cur, m, M_ROUND])
    learn(r, j, msg[cur, m, M_X], msg[cur, m, M_Y], kn)
    z = cb.z[r, k]
    if w < 0:
        who = int(msg[cur, m, M_CAP])  # the robot that withdrew
        if z == who and z != r and tau > cb.tau[r, k]:
            cb.z[r, k] = -1
            cb.y[r, k] = 0.0
            cb.wcap[r, k] = float(who)
            cb.tau[r, k] = tau
            cb.changed[r, k] = True
            kn.dirty[r] = True
        return
    if w == r:
        return  # news of itself: it knows better
    if _better(yb, w, cb.y[r, k], z) and not (z == r and cb.y[r, k] >= HOLD):
        cb.z[r, k] = w
        cb.y[r, k] = yb
        cb.wcap[r, k] = msg[cur, m, M_CAP]
        cb.tau[r, k] = tau
        cb.changed[r, k] = True
        kn.dirty[r] = True
    elif w == z and tau > cb.tau[r, k]:
        cb.y[r, k] = yb
        cb.tau[r, k] = tau
        cb.changed[r, k] = z != r


@njit(cache=True, error_model="numpy")
def _path_score(r: int, path: np.ndarray, n: int, ins: int, at: int, c, kn, rb) -> float:
    """The score of robot ``r``'s path (``path[:n]``, task ``ins`` inserted before position ``at``
    when ``ins >= 0``): each task's reward discounted by its arrival step."""
    S = n_slots(c)
    x = rb.x[r]
    y = rb.y[r]
    T = 0.0
    total = 0.0
    v = c.spd[r]
    m = n + (1 if ins >= 0 else 0)
    for q in range(m):
        if ins >= 0 and q == at:
            k = ins
        elif ins >= 0 and q > at:
            k = path[q - 1]
        else:
            k = path[q]
        j = k // S
        px = kn.x[r, j]
        py = kn.y[r, j]
        T += hyp(px - x, py - y) / v
        total += DISCOUNT ** T
        T += hyp(c.gx - px, c.gy - py) / v
        x = c.gx
        y = c.gy
    return total


@njit(cache=True, error_model="numpy")
def _open(r: int, k: int, t: int, c, rb, cb, kn, pt) -> bool:
    """Whether robot ``r`` may bid on task ``k`` (slot ``s`` of part ``j``)."""
    S = n_slots(c)
    j = k // S
    s = k - j * S
    if not kn.known[r, j] or gone(r, j, c, rb, pt) or ((c.caps[r] >> c.pbit[j]) & 1) == 0 or rb.taken_until[r, j] > t:
        return False
    got = 0.0
    for q in range(S):
        z = cb.z[r, j * S + q]
        if q < s:
            if z < 0 or z == r:
                return False  # an earlier slot is free, or its own
            got += cb.wcap[r, j * S + q]
        elif q > s and z == r:
            return False  # it holds a later slot of this part
    return got < c.pw[j]


@njit(cache=True, error_model="numpy")
def _withdraw(r: int, k: int, t: int, cb) -> None:
    if cb.z[r, k] == r:
        cb.z[r, k] = -1
        cb.y[r, k] = 0.0
        cb.wcap[r, k] = float(r)
        cb.tau[r, k] = t
        cb.changed[r, k] = True


@njit(cache=True, error_model="numpy")
def _release_from(r: int, q0: int, t: int, cb, kn) -> None:
    """Robot ``r`` releases the tasks of its bundle from position ``q0`` on (and withdraws those it still holds)."""
    n = cb.nbundle[r]
    for q in range(q0, n):
        k = cb.bundle[r, q]
        _withdraw(r, k, t, cb)
        # out of the path too
        m = cb.npath[r]
        for a in range(m):
            if cb.path[r, a] == k:
                for b in range(a, m - 1):
                    cb.path[r, b] = cb.path[r, b + 1]
                cb.npath[r] = m - 1
                break
    cb.nbundle[r] = min(n, q0)
    kn.dirty[r] = True


@njit(cache=True, error_model="numpy")
def _build(r: int, t: int, c, rb, cb, kn, pt, log) -> None:
    """Phase 1: add tasks to the bundle, best marginal gain first, while they beat the winning bids."""
    S = n_slots(c)
    T = c.P * S
    L = cb.bundle.shape[1]
    while cb.nbundle[r] < L:
        base = _path_score(r, cb.path[r], cb.npath[r], -1, 0, c, kn, rb)
        best_k = -1
        best_g = 0.0
        best_at = 0
        for k in range(T):
            if cb.z[r, k] == r or not _open(r, k, t, c, rb, cb, kn, pt):
                continue
            g = -1.0
            at = 0
            for a in range(cb.npath[r] + 1):
                if rb.state[r] != SEARCH and a == 0 and cb.npath[r] > 0:
                    continue  # the task under way stays first
                v = _path_score(r, cb.path[r], cb.npath[r], k, a, c, kn, rb) - base
                if v > g:
                    g = v
                    at = a
            if g > 0.0 and _better(g, r, cb.y[r, k], cb.z[r, k]) and g > best_g:
                best_g = g
                best_k = k
                best_at = at
        if best_k < 0:
            break
        n = cb.nbundle[r]
        cb.bundle[r, n] = best_k
        cb.nbundle[r] = n + 1
        m = cb.npath[r]
        for b in range(m, best_at, -1):
            cb.path[r, b] = cb.path[r, b - 1]
        cb.path[r, best_at] = best_k
        cb.npath[r] = m + 1
        cb.z[r, best_k] = r
        cb.y[r, best_k] = best_g
        cb.wcap[r, best_k] = c.rcapy[r]
        cb.tau[r, best_k] = t
        cb.changed[r, best_k] = True
        if log.on:
            event(log, t, EV_BID, r, best_k // S, best_g, float(best_k - (best_k // S) * S))


@njit(cache=True, error_model="numpy")
def settle(nb: int, t: int, mb) -> None:
    """Step 1b, robot by robot: lapsed entries freed, tasks done or outbid released, the bundle
    built, the first task of the path executed, and every changed entry broadcast."""
    c, rb, cb, kn, pt, cm, count, log = mb.c, mb.rb, mb.cbba, mb.known, mb.pt, mb.cm, mb.count, mb.log
    S = n_slots(c)
    T = c.P * S
    lapse = 2 * c.recall
    for r in range(c.R):
        if rb.state[r] == FAILED:
            continue
        # entries of others not confirmed for two recall intervals lapse
        for k in range(T):
            z = cb.z[r, k]
            if z >= 0 and z != r and t - cb.tau[r, k] > lapse:
                cb.z[r, k] = -1
                cb.y[r, k] = 0.0
                kn.dirty[r] = True
        # a winner repeats its entries
        if t % c.recall == r % c.recall:
            for q in range(cb.nbundle[r]):
                k = cb.bundle[r, q]
                cb.tau[r, k] = t
                cb.changed[r, k] = True
        # release: the first task of the bundle delivered, left, or won by another, and all after it
        for q in range(cb.nbundle[r]):
            k = cb.bundle[r, q]
            j = k // S
            if gone(r, j, c, rb, pt) or cb.z[r, k] != r or (rb.taken_until[r, j] > t and rb.target[r] != j):
                _release_from(r, q, t, cb, kn)
                break
        if kn.dirty[r]:
            kn.dirty[r] = False
            _build(r, t, c, rb, cb, kn, pt, log)
        # execution
        st = rb.state[r]
        if cb.npath[r] > 0:
            k = cb.path[r, 0]
            j = k // S
            if st == SEARCH:
                go_for(r, j, HELP, t, kn.x[r, j], kn.y[r, j], rb)
                if log.on:
                    event(log, t, EV_CLAIM, r, j, cb.y[r, k], float(k - j * S))
            elif (st == HELP or st == APPROACH) and rb.target[r] != j:
                rb.state[r] = SEARCH  # outbid on the way: it turns back (and goes for its new first task next step)
                rb.target[r] = -1
                rb.wp_until[r] = 0
            elif (st == WAIT or st == PUSH) and rb.target[r] == j and cb.y[r, k] < HOLD:
                cb.y[r, k] = HOLD  # at its part: it holds the slot
                cb.tau[r, k] = t
                cb.changed[r, k] = True
        elif st == HELP or st == APPROACH:
            rb.state[r] = SEARCH
            rb.target[r] = -1
            rb.wp_until[r] = 0
        # broadcast every entry that changed (the winner's capacity; for a withdrawal, who withdrew)
        for k in range(T):
            if not cb.changed[r, k]:
                continue
            cb.changed[r, k] = False
            j = k // S
            code = (k - j * S) + S * (cb.z[r, k] + 1)
            post_at(nb, MSG_ENTRY, code, r, j, cb.y[r, k], cb.wcap[r, k], cb.tau[r, k], (kn.x[r, j], kn.y[r, j]), c, cm,
                    count)
