"""Compiled entry points made per policy key.

Inside compiled code the policies the engine serves are a compile-time constant (a key, see
:mod:`rescuebots.engine.phases.allocation`). Python cannot pass a constant, so each entry point a
Python caller meets (a whole mission, a batch's chunk, a number of steps, the learning
environment's step) is made per key: a small compiled function whose key is fixed, built once per
process and cached by numba like every other (one cached entry per key).
"""

from __future__ import annotations

from collections.abc import Callable

from numba import njit

_MADE: dict[tuple[str, str, str], Callable] = {}


def per_policy(build: Callable[[str], Callable], key: str, **jit) -> Callable:
    """The compiled function ``build(key)`` returns (a closure over the policy key ``key``), made once.

    Args:
        build: Returns the entry point's Python function for a key; it calls the generic compiled
            function with the key as its policy argument.
        key: The policy's key (:attr:`rescuebots.engine.allocators.registry.Policy.key`).
        **jit: Options for numba beyond ``cache=True`` and ``error_model="numpy"`` (``nogil=True``).
    """
    k = (build.__module__, build.__qualname__, key)
    if k not in _MADE:
        _MADE[k] = njit(cache=True, error_model="numpy", **jit)(build(key))
    return _MADE[k]
