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
- Between speed edits the factors are constant, so each vehicle's arrival step is known: the world
  jumps from one arrival to the next instead of stepping (the same step ends, computed at once).
- Breakdowns hold a vehicle where it is; it resumes the rest of its trip (an interrupted trip, no
  measurement). There are no roads, no background traffic and no SUMO outputs: a scenario that needs
  them (``dynamics.source = "traffic"``, route files, a per-road fit, the GUI) is refused or, for the
  fit, driven by the patrol edges' own factors.
"""

from __future__ import annotations

import heapq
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

    Each driving vehicle's arrival step is known from its progress and its edge's factor; it is
    worked out again only when that factor changes, so a step with no arrival costs nothing and
    :meth:`advance` pops the next arrivals off a heap.

    Args:
        layout: A :class:`GraphLayout` (any layout's graph is used as it is).
        vehicle: The patrol vehicle (its speed is the graph's nominal one).
        options: The run's SUMO options (only the step length is read).
    """

    def __init__(self, layout: Any, vehicle: Any, options: Any) -> None:
        self.layout, self.graph, self.step = layout, layout.graph, float(options.step_length)
        edges = list(self.graph.edges)
        self._row = {e: i for i, e in enumerate(edges)}
        self._nominal = [float(x) for x in self.graph.edge_nominal_times]
        self._factors = [1.0] * len(edges)
        self._factor_array = np.ones(len(edges))  # the same, for comparing a whole profile column
        self._positions = np.array([self.graph.position(v) for v in range(self.graph.n)], dtype=float)
        self._k = 0  # steps since the start
        self._stats = WorldStats()
        self._at: list[int] = []
        # per agent: its trip (edge row, target, departure time), the nominal seconds covered by step
        # _since, the step it arrives at (None: standing or broken down)
        self._trip: list[tuple[int, int, float] | None] = []
        self._covered: list[float] = []
        self._since: list[int] = []
        self._due: list[int | None] = []
        self._heap: list[tuple[int, int]] = []  # (due step, agent); stale entries are skipped
        self._down: set[int] = set()
        self._interrupted: set[int] = set()

    def start(self, starts: Sequence[int]) -> None:  # noqa: D102
        n = len(starts)
        self._at = list(starts)
        self._trip, self._covered, self._since = [None] * n, [0.0] * n, [0] * n
        self._due = [None] * n

    def _schedule(self, agent: int) -> None:
        """Work out ``agent``'s arrival step from its progress at the current factor."""
        trip = self._trip[agent]
        assert trip is not None
        row = trip[0]
        per_step = self._factors[row] * self.step  # nominal seconds covered per step
        rest = self._nominal[row] - self._covered[agent]
        if per_step <= 0:
            self._due[agent] = None  # stopped (a factor of 0): it waits for the next edit
            return
        steps = max(1, math.ceil(rest / per_step - _ARRIVED / self.step))  # at least one step
        due = self._since[agent] + steps
        self._due[agent] = due
        heapq.heappush(self._heap, (due, agent))

    def _catch_up(self, agent: int) -> None:
        """Bring ``agent``'s covered time to the current step (before its factor changes)."""
        trip = self._trip[agent]
        if trip is not None and agent not in self._down:
            self._covered[agent] += self._factors[trip[0]] * self.step * (self._k - self._since[agent])
        self._since[agent] = self._k

    def dispatch(self, agent: int, vertex: int) -> None:  # noqa: D102
        u = self._at[agent]
        row = self._row.get((u, vertex))
        if row is None:
            raise ValueError(f"agent {agent} cannot go {u} -> {vertex}: not a patrol edge")
        self._trip[agent] = (row, vertex, self.time)
        self._covered[agent], self._since[agent] = 0.0, self._k
        if agent in self._down:
            self._due[agent] = None
        else:
            self._schedule(agent)

    def advance(self, until: float) -> list[Arrival]:  # noqa: D102
        last = self._k + math.floor((until - self.time) / self.step + 1e-9)  # the last step to take
        if last <= self._k:
            return []
        heap, due = self._heap, self._due
        while heap and due[heap[0][1]] != heap[0][0]:  # stale: rescheduled, arrived or broken down
            heapq.heappop(heap)
        if not heap or heap[0][0] > last:
            self._stats.steps += last - self._k
            self._k = last
            return []
        k = heap[0][0]
        self._stats.steps += k - self._k
        self._k = k
        done = set()  # an agent rescheduled to the same step has two entries
        while heap and heap[0][0] == k:
            _, a = heapq.heappop(heap)
            if due[a] == k:
                done.add(a)
        now = self.time
        out = []
        for a in sorted(done):
            trip = self._trip[a]
            assert trip is not None
            cut = a in self._interrupted
            self._interrupted.discard(a)
            out.append(Arrival(a, trip[1], self._at[a], now, trip[2], cut))
            self._at[a], self._trip[a], due[a] = trip[1], None, None
        return out

    def remove(self, agent: int) -> None:  # noqa: D102
        self._catch_up(agent)
        self._down.add(agent)
        self._due[agent] = None

    def restore(self, agent: int) -> None:  # noqa: D102
        if agent not in self._down:
            return
        self._down.discard(agent)
        self._since[agent] = self._k
        if self._trip[agent] is not None:
            self._interrupted.add(agent)
            self._schedule(agent)

    def apply_speed_factors(self, factors: NDArray[np.float64]) -> None:  # noqa: D102
        new = np.asarray(factors, dtype=float)
        if new.shape != self._factor_array.shape:
            raise ValueError(f"expected {len(self._factor_array)} speed factors, got {new.shape}")
        # one comparison over the column: profiles change a few edges per step, or none
        moved = np.flatnonzero(np.abs(new - self._factor_array) > 1e-9)
        self._stats.speed_edits += len(moved)
        if not len(moved):
            return
        changed = set(moved.tolist())
        driving = [
            a for a, t in enumerate(self._trip) if t is not None and t[0] in changed and a not in self._down
        ]
        for a in driving:
            self._catch_up(a)
        self._factors, self._factor_array = new.tolist(), new.copy()
        for a in driving:
            self._schedule(a)

    def apply_road_factors(self, roads: tuple[str, ...], factors: NDArray[np.float64]) -> None:  # noqa: D102
        raise NotImplementedError("the graph world has no roads: it takes the patrol edges' factors")

    def current_edge_times(self) -> NDArray[np.float64]:  # noqa: D102
        with np.errstate(divide="ignore"):
            return np.asarray(np.array(self._nominal) / np.array(self._factors))

    def agent_positions(self) -> NDArray[np.float64]:  # noqa: D102
        out = self._positions[self._at].copy()
        for a, trip in enumerate(self._trip):
            if trip is None:
                continue
            row, target, _ = trip
            covered = self._covered[a]
            if a not in self._down:
                covered += self._factors[row] * self.step * (self._k - self._since[a])
            share = min(max(covered / self._nominal[row], 0.0), 1.0) if self._nominal[row] > 0 else 1.0
            out[a] += share * (self._positions[target] - out[a])
        return out

    @property
    def time(self) -> float:  # noqa: D102
        return round(self._k * self.step, 9)

    @property
    def stats(self) -> WorldStats:  # noqa: D102
        return self._stats

    def close(self) -> None:  # noqa: D102
        pass
