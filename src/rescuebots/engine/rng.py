"""The engine's random numbers: SplitMix64 streams owned by each mission.

A mission's streams are derived from ``(seed, scenario key, trial)`` alone (:func:`mission_key`),
never from numba's global generator, so a mission's result does not depend on the thread that
runs it, on what else is in its batch, or on the process. Each mission has two streams: the
environment's (dynamic obstacles, faults) and the team's (search waypoints, message loss); the
weights do not enter the seed, so weight sets are compared under common random numbers.

SplitMix64 (Steele, Lea and Flood 2014) passes BigCrush; a state is one uint64 in an array of
shape (1,).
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


@njit(cache=True, inline="always")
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


@njit(cache=True)
def normal(state: np.ndarray) -> float:
    """A standard normal draw (Box-Muller) from ``state``."""
    u1 = uniform(state)
    u2 = uniform(state)
    return math.sqrt(-2.0 * math.log(1.0 - u1)) * math.cos(2.0 * math.pi * u2)


@njit(cache=True)
def mission_key(seed: np.uint64, scenario_key: np.uint64, trial: np.uint64) -> np.uint64:
    """The root of a mission's streams, from its seed, scenario and trial alone."""
    z = mix(seed + _GOLDEN)
    z = mix(z ^ scenario_key)
    return mix(z ^ (trial * _GOLDEN + np.uint64(1)))


def scenario_key(canonical: str) -> np.uint64:
    """A stable 64-bit key of a scenario from its canonical text (same content, same key)."""
    return np.uint64(int.from_bytes(hashlib.blake2b(canonical.encode(), digest_size=8).digest(), "little"))
