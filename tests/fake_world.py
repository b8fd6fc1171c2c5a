"""A World without SUMO: each trip takes the layout's free-flow time at the factor when it starts.

It keeps the contract the run loop relies on (arrivals at step ends, ordered by agent; speed
edits from the next step on), so the agent/monitor loop can be tested with known values.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.world.base import Arrival, World, WorldStats
from patrol_sumo.world.layout import JunctionLayout, Layout
from patrol_sumo.world.sumo_world import SumoOptions


def fake_layout(graph: PatrolGraph) -> JunctionLayout:
    """A junction layout whose network file is never read."""
    return JunctionLayout(graph, Path("/nonexistent/patrol.net.xml"))


class FakeWorld(World):
    """Agents jump along patrol edges; a trip's time is fixed when it departs."""

    def __init__(self, layout: Layout, vehicle: Any, options: SumoOptions) -> None:
        self.layout, self.vehicle, self.step_length = layout, vehicle, options.step_length
        self.graph = layout.graph
        self._time = 0.0
        self._stats = WorldStats()
        self._factors = np.ones(len(self.graph.edges))
        self._row = {e: i for i, e in enumerate(self.graph.edges)}
        self.at: list[int] = []
        self._trips: dict[int, tuple[int, float, float]] = {}  # agent -> (target, departed, arrives)
        self._held: dict[int, tuple[int, float, float]] = {}  # broken down: (target, departed, rest of trip)
        self._interrupted: set[int] = set()  # trips broken off and resumed
        self.closed = False

    def start(self, starts: Sequence[int]) -> None:  # noqa: D102
        self.at = list(starts)

    def dispatch(self, agent: int, vertex: int) -> None:  # noqa: D102
        u = self.at[agent]
        if vertex == u or not self.graph.has_edge(u, vertex):
            raise ValueError(f"agent {agent} cannot go {u} -> {vertex}")
        times = self.layout.free_flow_times(self.vehicle, self.step_length, self._factors)
        self._trips[agent] = (vertex, self._time, self._time + float(times[self._row[(u, vertex)]]))

    def advance(self, until: float) -> list[Arrival]:  # noqa: D102
        while self._time < until - 1e-9:
            self._time = round(self._time + self.step_length, 9)
            self._stats.steps += 1
            done = sorted(a for a, (_, _, end) in self._trips.items() if end <= self._time + 1e-9)
            if done:
                out = []
                for a in done:
                    target, departed, _ = self._trips.pop(a)
                    cut = a in self._interrupted
                    self._interrupted.discard(a)
                    out.append(Arrival(a, target, self.at[a], self._time, departed, cut))
                    self.at[a] = target
                return out
        return []

    def remove(self, agent: int) -> None:  # noqa: D102
        if agent in self._trips:
            target, departed, end = self._trips.pop(agent)
            self._held[agent] = (target, departed, end - self._time)  # the rest of the trip

    def restore(self, agent: int) -> None:  # noqa: D102
        if agent in self._held:
            target, departed, rest = self._held.pop(agent)
            self._trips[agent] = (target, departed, self._time + rest)
            self._interrupted.add(agent)

    def apply_speed_factors(self, factors: NDArray[np.float64]) -> None:  # noqa: D102
        self._stats.speed_edits += int(np.count_nonzero(factors != self._factors))
        self._factors = np.array(factors, dtype=float)

    def apply_road_factors(self, roads: tuple[str, ...], factors: NDArray[np.float64]) -> None:  # noqa: D102
        raise NotImplementedError("the fake world has no roads")

    def current_edge_times(self) -> NDArray[np.float64]:  # noqa: D102
        return self.layout.free_flow_times(self.vehicle, self.step_length, self._factors)

    def agent_positions(self) -> NDArray[np.float64]:  # noqa: D102
        return np.array([self.graph.position(v) for v in self.at], dtype=float)

    @property
    def time(self) -> float:  # noqa: D102
        return self._time

    @property
    def stats(self) -> WorldStats:  # noqa: D102
        return self._stats

    def close(self) -> None:  # noqa: D102
        self.closed = True


def ring_mean_idleness(n: int, trip: float, horizon: float) -> float:
    """Exact time-averaged idleness of a ring of ``n`` vertices driven round by one agent from 0."""
    total = 0.0
    lap = n * trip
    for k in range(n):
        visits = [0.0] if k == 0 else []
        t = k * trip if k else lap
        while t <= horizon + 1e-9:
            visits.append(t)
            t += lap
        points = [0.0, *visits, horizon]
        total += sum((b - a) ** 2 / 2 for a, b in zip(points, points[1:], strict=False))
    return total / (n * horizon)


__all__ = ["FakeWorld", "fake_layout", "ring_mean_idleness"]
