"""The graph world: the same run without SUMO, vehicles moving along the patrol edges.

What it simulates, so that its numbers can be put beside MAGESim's and SUMO's:

- **Time** advances in steps of ``sumo.step_length`` (1 s by default), as SUMO's does; an agent
  arrives at the end of the step in which its trip is complete, so a trip lasts a whole number of
  steps. Arrivals of one step are reported in agent order, like SUMO's.
- **Motion** is constant speed with no acceleration, braking, dwell or other vehicles: a vehicle on
  edge ``e`` covers ``f_e(t) · dt`` of the edge's nominal time per step, where ``f_e`` is the speed
  factor the dynamics set (held from the next step on, as a SUMO speed edit is), and arrives when it
  has covered the whole nominal time ``length / speed``: the integral of the speed factor over the
  trip, as the oracle computes it. With no dynamics a trip takes the nominal time rounded up to
  whole steps; that is also the graph world's free-flow prior.
- Between speed edits the factors are constant, so the world jumps from one arrival to the next
  instead of stepping (the same step ends, computed at once).
- Breakdowns hold a vehicle where it is; it resumes the rest of its trip (an interrupted trip, no
  measurement). There are no roads, no background traffic and no SUMO outputs: a scenario that needs
  them (``dynamics.source = "traffic"``, route files, a per-road fit, the GUI) is refused or, for the
  fit, driven by the patrol edges' own factors.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.world.base import Arrival, World, WorldStats
from patrol_sumo.world.layout import JunctionLayout, whole_steps
from patrol_sumo.world.vehicles import VehicleSpec

#: Progress within this many seconds of the nominal time counts as arrived (float rounding).
_ARRIVED = 1e-9


class GraphLayout(JunctionLayout):
    """The patrol graph itself as the world's network: no SUMO network is built or read.

    Args:
        graph: The patrol graph.
    """

    def __init__(self, graph: PatrolGraph) -> None:
        super().__init__(graph, None)  # type: ignore[arg-type]

    def free_flow_times(  # noqa: D102
        self, vehicle: VehicleSpec, step: float, factors: NDArray[np.float64] | None = None
    ) -> NDArray[np.float64]:
        # constant speed: the nominal time at the factor, in whole steps
        nominal = self.graph.edge_nominal_times
        f = np.ones_like(nominal) if factors is None else np.asarray(factors, dtype=float)
        with np.errstate(divide="ignore"):
            return whole_steps(nominal / f, step)


class GraphWorld(World):
    """Vehicles at the dynamics' speed along patrol edges, in SUMO's steps (see the module).

    Args:
        layout: A :class:`GraphLayout` (any layout's graph is used as it is).
        vehicle: The patrol vehicle (its speed is the graph's nominal one).
        options: The run's SUMO options (only the step length is read).
    """

    def __init__(self, layout: Any, vehicle: Any, options: Any) -> None:
        self.layout, self.graph, self.step = layout, layout.graph, float(options.step_length)
        edges = list(self.graph.edges)
        self._row = {e: i for i, e in enumerate(edges)}
        self._nominal = np.asarray(self.graph.edge_nominal_times, dtype=float)
        self._factors = np.ones(len(edges))
        self._positions = np.array([self.graph.position(v) for v in range(self.graph.n)], dtype=float)
        self._time = 0.0
        self._stats = WorldStats()
        self._at: list[int] = []
        # per agent: the edge row it drives (-1: standing), its target, when it left, and how much of
        # the edge's nominal time it has covered
        self._edge = np.zeros(0, dtype=np.int64)
        self._target = np.zeros(0, dtype=np.int64)
        self._departed = np.zeros(0)
        self._covered = np.zeros(0)
        self._driving = np.zeros(0, dtype=bool)  # on an edge and not broken down
        self._down: set[int] = set()
        self._interrupted: set[int] = set()

    def start(self, starts: Sequence[int]) -> None:  # noqa: D102
        n = len(starts)
        self._at = list(starts)
        self._edge = np.full(n, -1, dtype=np.int64)
        self._target = np.array(starts, dtype=np.int64)
        self._departed = np.zeros(n)
        self._covered = np.zeros(n)
        self._driving = np.zeros(n, dtype=bool)

    def dispatch(self, agent: int, vertex: int) -> None:  # noqa: D102
        u = self._at[agent]
        row = self._row.get((u, vertex))
        if row is None:
            raise ValueError(f"agent {agent} cannot go {u} -> {vertex}: not a patrol edge")
        self._edge[agent], self._target[agent] = row, vertex
        self._departed[agent], self._covered[agent] = self._time, 0.0
        self._driving[agent] = agent not in self._down

    def advance(self, until: float) -> list[Arrival]:  # noqa: D102
        step = self.step
        left = math.floor((until - self._time) / step + 1e-9)  # whole steps before ``until``
        if left <= 0:
            return []
        moving = np.flatnonzero(self._driving)
        rates = self._factors[self._edge[moving]] * step  # nominal seconds covered per step
        rest = self._nominal[self._edge[moving]] - self._covered[moving]
        with np.errstate(divide="ignore", invalid="ignore"):
            need = np.where(rates > 0, np.ceil(rest / rates - _ARRIVED / step), np.inf)
        need = np.maximum(need, 1.0)  # a trip takes at least one step
        steps = int(min(left, need.min())) if len(need) else left
        self._covered[moving] += rates * steps
        self._time = round(self._time + steps * step, 9)
        self._stats.steps += steps
        done = moving[need <= steps]
        out = []
        for a in sorted(done.tolist()):
            cut = a in self._interrupted
            self._interrupted.discard(a)
            u, v = self._at[a], int(self._target[a])
            out.append(Arrival(a, v, u, self._time, float(self._departed[a]), cut))
            self._at[a], self._edge[a], self._driving[a] = v, -1, False
        return out

    def remove(self, agent: int) -> None:  # noqa: D102
        self._down.add(agent)
        self._driving[agent] = False

    def restore(self, agent: int) -> None:  # noqa: D102
        if agent in self._down:
            self._down.discard(agent)
            if self._edge[agent] >= 0:
                self._interrupted.add(agent)
                self._driving[agent] = True

    def apply_speed_factors(self, factors: NDArray[np.float64]) -> None:  # noqa: D102
        factors = np.asarray(factors, dtype=float)
        self._stats.speed_edits += int(np.count_nonzero(np.abs(factors - self._factors) > 1e-9))
        self._factors = factors.copy()

    def apply_road_factors(self, roads: tuple[str, ...], factors: NDArray[np.float64]) -> None:  # noqa: D102
        raise NotImplementedError("the graph world has no roads: it takes the patrol edges' factors")

    def current_edge_times(self) -> NDArray[np.float64]:  # noqa: D102
        with np.errstate(divide="ignore"):
            return np.asarray(self._nominal / self._factors)

    def agent_positions(self) -> NDArray[np.float64]:  # noqa: D102
        out = self._positions[self._at].copy()
        moving = np.flatnonzero(self._edge >= 0)
        if len(moving):
            share = np.clip(self._covered[moving] / self._nominal[self._edge[moving]], 0.0, 1.0)[:, None]
            ends = self._positions[self._target[moving]]
            out[moving] = out[moving] + share * (ends - out[moving])
        return out

    @property
    def time(self) -> float:  # noqa: D102
        return self._time

    @property
    def stats(self) -> WorldStats:  # noqa: D102
        return self._stats

    def close(self) -> None:  # noqa: D102
        pass
