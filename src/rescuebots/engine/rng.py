"""The engine's random numbers: SplitMix64 streams owned by each mission.

A mission's streams are derived from ``(seed, scenario key, trial)`` alone (:func:`mission_key`),
never from numba's global generator, so a mission's result does not depend on the thread that
runs it, on what else is in its batch, or on the process. The scenario key is a hash of the
scenario's *name* (:func:`scenario_key`): not of its text, so a description, a step limit, a loss
rate, a range or any other setting a study varies leaves the mission's luck as it was
(MODEL.md 16: common random numbers across settings). Nor do the weights enter it.

One stream per purpose (:func:`stream`), so that a draw for one purpose never shifts another's:
the moving obstacles (:data:`STREAM_MOVING`), the faults (:data:`STREAM_FAULTS`), each robot's
search (:data:`STREAM_SEARCH`, one stream per robot) and the order in which the robots act each
step (:data:`STREAM_ORDER`). A waiting robot's patience is a counter-based draw of (robot, the step
its wait began) (:func:`draw`, :data:`STREAM_PATIENCE`). Message loss draws from no stream at all: whether the
message sent at step ``t`` by robot ``a`` reaches robot ``b`` is decided by a counter-based hash
of ``(root, t, a, b)`` compared with the loss rate (:func:`link_draw`). So missions at 10% loss
lose every message they lose at 1% (as long as they have not diverged), and a range or relay
setting changes who receives without moving anyone's draws.

SplitMix64 (Steele, Lea and Flood 2014) passes BigCrush; a stream's state is one uint64 in an
array (shape (1,), or one row per robot for the search streams).
"""

from __future__ import annotations

import hashlib
import math

import numpy as np
from numba import njit

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_S30 = np.uint64(30)
_S27 = np.uint64(27)
_S31 = np.uint64(31)
_S11 = np.uint64(11)
_INV53 = 1.0 / 9007199254740992.0


@njit(cache=True)
def mix(z: np.uint64) -> np.uint64:
    """SplitMix64's finaliser: a bijective scramble of a uint64."""
    z = (z ^ (z >> _S30)) * _M1
    z = (z ^ (z >> _S27)) * _M2
    return z ^ (z >> _S31)


@njit(cache=True, inline="always")
def next_u64(state: np.ndarray) -> np.uint64:
    """Advance ``state`` (uint64, shape (1,)) and return the next 64 random bits."""
    state[0] += _GOLDEN
    return mix(state[0])


@njit(cache=True, inline="always")
def uniform(state: np.ndarray) -> float:
    """A float64 uniform on [0, 1) from ``state``."""
    return float(next_u64(state) >> _S11) * _INV53


@njit(cache=True, inline="always")
def uniform_at(states: np.ndarray, i: int) -> float:
    """A float64 uniform on [0, 1) from stream ``i`` of ``states`` (uint64, shape (n,))."""
    states[i] += _GOLDEN
    return float(mix(states[i]) >> _S11) * _INV53


#: Purposes of the streams (MODEL.md 16). Distinct numbers; named apart from the robot states and
#: part statuses (``SEARCH``, ``MOVING``) that they would otherwise shadow.
STREAM_SEARCH, STREAM_MOVING, STREAM_FAULTS, STREAM_LOSS, STREAM_ORDER, STREAM_PATIENCE = 0, 1, 2, 4, 5, 6


@njit(cache=True)
def stream(root: np.uint64, purpose: int, index: int) -> np.uint64:
    """The starting state of the stream of ``purpose`` (and ``index``: a robot) of the mission ``root``."""
    return mix(root ^ mix(np.uint64(purpose) * _GOLDEN + np.uint64(index) * _M1 + np.uint64(1)))


@njit(cache=True)
def link_key(root: np.uint64, step: int) -> np.uint64:
    """The part of :func:`link_draw` shared by every link of one step (computed once a step)."""
    z = mix(root ^ (np.uint64(STREAM_LOSS) * _GOLDEN))
    return mix(z ^ (np.uint64(step) * _M2 + np.uint64(1)))


@njit(cache=True)
def link_draw_at(key: np.uint64, sender: int, recipient: int) -> float:
    """:func:`link_draw` for the step whose :func:`link_key` is ``key``."""
    z = mix(key ^ (np.uint64(sender) * np.uint64(0x100000001B3) + np.uint64(recipient) + np.uint64(1)))
    return float(z >> _S11) * _INV53


@njit(cache=True)
def link_draw(root: np.uint64, step: int, sender: int, recipient: int) -> float:
    """Uniform on [0, 1) for the link from ``sender`` to ``recipient`` at ``step``: the message is
    lost when this is below the loss rate. A pure function of its arguments (counter-based)."""
    return link_draw_at(link_key(root, step), sender, recipient)


@njit(cache=True)
def draw(root: np.uint64, purpose: int, a: int, b: int) -> float:
    """Uniform on [0, 1), a pure function of the mission ``root``, a ``purpose`` and two counters
    (counter-based, like :func:`link_draw`: no stream advances)."""
    z = mix(root ^ mix(np.uint64(purpose) * _GOLDEN + np.uint64(a) * _M1 + np.uint64(1)))
    z = mix(z ^ (np.uint64(b) * _M2 + np.uint64(1)))
    return float(z >> _S11) * _INV53


@njit(cache=True)
def normal(state: np.ndarray, spare: np.ndarray) -> float:
    """A standard normal draw from ``state``: Box-Muller gives two from two uniforms; the second is
    kept in ``spare`` (float64 (2,): [whether one is kept, its value]) for the next call."""
    if spare[0] != 0.0:
        spare[0] = 0.0
        return spare[1]
    u1 = uniform(state)
    u2 = uniform(state)
    m = math.sqrt(-2.0 * math.log(1.0 - u1))
    a = 2.0 * math.pi * u2
    spare[0] = 1.0
    spare[1] = m * math.sin(a)
    return m * math.cos(a)


@njit(cache=True)
def mission_key(seed: np.uint64, scenario_key: np.uint64, trial: np.uint64) -> np.uint64:
    """The root of a mission's streams, from its seed, scenario and trial alone."""
    z = mix(seed + _GOLDEN)
    z = mix(z ^ scenario_key)
    return mix(z ^ (trial * _GOLDEN + np.uint64(1)))


def scenario_key(name: str) -> np.uint64:
    """A stable 64-bit key of a scenario from its name (the same name, the same luck)."""
    return np.uint64(int.from_bytes(hashlib.blake2b(name.encode(), digest_size=8).digest(), "little"))
