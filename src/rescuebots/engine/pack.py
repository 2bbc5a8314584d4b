"""Scenarios packed as flat arrays (struct of arrays) for the compiled engine.

A :class:`PackedSuite` concatenates the robots, parts, obstacles and task graphs of several
scenarios; per-scenario rows of ``sf`` (floats) and ``si`` (ints) hold each scenario's constants
and its offsets into the shared arrays. Column meanings are the constants below.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from rescuebots.engine.rng import scenario_key
from rescuebots.model.cost import normalisation
from rescuebots.model.geometry import pack_obstacles
from rescuebots.model.io import canonical, suite_hash  # noqa: F401 - the engine's names for them too
from rescuebots.model.scenario import FAULT_KINDS, Scenario, conflict_mask
from rescuebots.model.taskgraph import adjacency

# Scenario float columns.
F_W, F_H, F_GX, F_GY, F_GR, F_LOSS, F_RANGE, F_THR, F_NAVCELL, F_EXPCELL, F_P0, F_FPROB = range(12)
F_NORM = 12  # seven columns: the cost terms' divisors
F_NORM_END = F_NORM + 7
F_INFLATE = F_NORM_END  # navigation grid inflation: largest body radius plus half a cell
F_INBOUND = F_INFLATE + 1  # cosine of the in-bound angle
NF = F_INBOUND + 1
# Scenario int columns.
# ``I_CONFLICTS``: the conflict decisions the scenario lists (``protocol.conflicts``), as the engine's bit mask.
(I_STEPS, I_PENALTY, I_RECALL, I_AID, I_RELAY, I_FW0, I_FW1, I_FDUR, I_ROFF, I_NR, I_POFF, I_NP, I_OOFF, I_NO,
 I_DOFF, I_ND, I_AOFF, I_PATIENCE, I_BUNDLE, I_FCOUNT, I_FKIND, I_COLLIDE, I_KNOW, I_CONFLICTS) = range(24)
NI = 24
# Robot columns.
R_X, R_Y, R_H, R_SPEED, R_TURN, R_RAD, R_CAP, R_COST, R_RANGE = range(9)
NRF = 9
# Part columns.
P_X, P_Y, P_RAD, P_W, P_EFF = range(5)
NPF = 5
# Dynamic obstacle columns.
D_X, D_Y, D_RAD, D_SPEED, D_H, D_WALK, D_SD = range(7)
NDF = 7


@dataclass
class PackedSuite:
    """Scenarios as arrays. Shapes: ``S`` scenarios, ``R``/``P``/``O``/``D`` robots, parts,
    obstacles and dynamic obstacles summed over them."""

    names: list[str]
    capabilities: list[str]
    sf: np.ndarray  # (S, NF) float64
    si: np.ndarray  # (S, NI) int64
    skey: np.ndarray  # (S,) uint64
    rf: np.ndarray  # (R, NRF) float64
    rcap: np.ndarray  # (R,) int64 capability bitmask
    pf: np.ndarray  # (P, NPF) float64
    pcap: np.ndarray  # (P,) int64 capability bit index
    obs: np.ndarray  # (O, 5) float64
    df: np.ndarray  # (D, NDF) float64
    aptr: np.ndarray  # (P + S,) int64 adjacency pointers (absolute into aidx)
    aidx: np.ndarray  # (2 * edges,) int64 neighbour part indices (local to the scenario)

    @property
    def n(self) -> int:
        """Number of scenarios."""
        return len(self.names)

    def arrays(self) -> tuple[np.ndarray, ...]:
        """The arrays in the order of the fields of :class:`rescuebots.engine.records.Suite`."""
        return (self.sf, self.si, self.skey, self.rf, self.rcap, self.pf, self.pcap, self.obs, self.df, self.aptr, self.aidx)


def pack(scenarios: Sequence[Scenario]) -> PackedSuite:
    """Pack scenarios for the engine.

    Raises:
        RescueError: when the scenarios use more distinct capabilities together than the engine
            keeps as bits (:data:`~rescuebots.model.scenario.MAX_CAPABILITIES`).
    """
    from rescuebots.model.scenario import check_suite_capabilities

    check_suite_capabilities(scenarios, scenarios[0].name if scenarios else None)
    caps = sorted({c for s in scenarios for r in s.robots for c in r.capabilities})
    bit = {c: i for i, c in enumerate(caps)}
    S = len(scenarios)
    sf = np.zeros((S, NF))
    si = np.zeros((S, NI), dtype=np.int64)
    skey = np.zeros(S, dtype=np.uint64)
    rf, rcap, pf, pcap, obs, df, aptr, aidx = [], [], [], [], [], [], [], []
    r_off = p_off = o_off = d_off = a_off = 0
    for k, s in enumerate(scenarios):
        c = s.communication
        sf[k, :F_NORM] = (
            s.world.width, s.world.height, s.goal.position[0], s.goal.position[1], s.goal.radius,
            c.loss, math.inf if c.range is None else c.range, s.limits.difficulty_threshold,
            s.protocol.nav_cell, s.protocol.explore_cell, s.priority, s.faults.probability,
        )
        sf[k, F_NORM:F_NORM_END] = normalisation(s)
        clearance = max([r.radius for r in s.robots] + [p.radius for p in s.parts])
        sf[k, F_INFLATE] = clearance + 0.5 * s.protocol.nav_cell
        sf[k, F_INBOUND] = math.cos(s.protocol.inbound_angle)
        f = s.faults
        index = {p.id: j for j, p in enumerate(s.parts)}
        edges = [(index[a], index[b]) for a, b in s.edges]
        ptr, idx = adjacency(len(s.parts), edges)
        si[k] = (
            s.limits.step_limit, s.limits.penalty, s.protocol.recall_interval, s.protocol.aid_interval, int(c.relay),
            f.window[0], f.window[1], -1 if f.duration is None else f.duration,
            r_off, len(s.robots), p_off, len(s.parts), o_off, len(s.obstacles), d_off, len(s.dynamic_obstacles), p_off + k,
            -1 if s.protocol.wait_patience is None else s.protocol.wait_patience, s.protocol.bundle_length,
            -1 if f.count is None else f.count, FAULT_KINDS.index(f.kind), int(s.world.robot_collisions),
            int(c.knowledge == "own"), conflict_mask(s.protocol.conflicts),
        )
        skey[k] = scenario_key(s.name)  # the name only: settings a study varies leave the luck alone
        for r in s.robots:
            rf.append((r.position[0], r.position[1], r.heading, r.speed, r.turn_rate, r.radius, r.capacity, r.cost, r.detection_range))
            rcap.append(sum(1 << bit[cap] for cap in set(r.capabilities)))
        for p in s.parts:
            pf.append((p.position[0], p.position[1], p.radius, p.weight, p.effort))
            pcap.append(bit[p.capability])
        obs.append(pack_obstacles(s))
        for d in s.dynamic_obstacles:
            df.append((d.position[0], d.position[1], d.radius, d.speed, d.heading, 1.0 if d.motion == "random_walk" else 0.0, d.turn_sd))
        aptr.append(ptr + a_off)
        aidx.append(idx)
        r_off += len(s.robots)
        p_off += len(s.parts)
        o_off += len(s.obstacles)
        d_off += len(s.dynamic_obstacles)
        a_off += len(idx)
    return PackedSuite(
        names=[s.name for s in scenarios], capabilities=caps, sf=sf, si=si, skey=skey,
        rf=np.array(rf, dtype=np.float64).reshape(-1, NRF), rcap=np.array(rcap, dtype=np.int64),
        pf=np.array(pf, dtype=np.float64).reshape(-1, NPF), pcap=np.array(pcap, dtype=np.int64),
        obs=np.concatenate(obs).reshape(-1, 5) if obs else np.zeros((0, 5)),
        df=np.array(df, dtype=np.float64).reshape(-1, NDF),
        aptr=np.concatenate(aptr).astype(np.int64), aidx=np.concatenate(aidx).astype(np.int64) if aidx else np.zeros(0, np.int64),
    )
