"""The true current travel times of the patrol edges, for the omniscient belief and for recording."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.dynamics import SpeedProfile
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.world.base import World
from patrol_sumo.world.layout import Layout
from patrol_sumo.world.vehicles import VehicleSpec


def edge_matrix(graph: PatrolGraph, values: NDArray[np.float64]) -> NDArray[np.float64]:
    """An ``n × n`` matrix with ``values`` (in ``graph.edges`` order) on the edges, 0 elsewhere."""
    m = np.zeros((graph.n, graph.n))
    if graph.edges:
        u, v = np.array(graph.edges).T
        m[u, v] = values
    return m


class TrueWeights:
    """True travel times now: free-flow trip times at the profile's current factors, or SUMO's view.

    Returns the same (read-only) array until the truth changes, so strategies' caches hold.

    Args:
        layout: The network binding (for free-flow trip times).
        vehicle: The patrol vehicle.
        step: SUMO's step length.
        free_flow: Free-flow times, ``n × n``.
        profile: The run's speed profile, if any.
        world: The world to ask for current edge times when congestion comes from traffic.
        window: Time constant (s) of the exponential average over the world's readings, which
            change with every car that stops or starts.
    """

    def __init__(
        self,
        layout: Layout,
        vehicle: VehicleSpec,
        step: float,
        free_flow: NDArray[np.float64],
        profile: SpeedProfile | None,
        world: World | None,
        window: float = 60.0,
    ) -> None:
        self.layout, self.vehicle, self.step = layout, vehicle, step
        self.profile, self.world = profile, world
        self._static = free_flow.copy()
        self._static.setflags(write=False)
        self._cache: tuple[object, NDArray[np.float64]] | None = None
        self.window = window
        self._smoothed: tuple[float, NDArray[np.float64]] | None = None

    def set_profile(self, profile: SpeedProfile | None) -> None:
        """Replace the profile (a manual speed change); the next reading reflects it."""
        self.profile = profile
        self._cache = None

    def at(self, t: float) -> NDArray[np.float64]:
        """The true travel times at time ``t``."""
        if self.world is not None:
            key: object = ("world", self.world.time)
        elif self.profile is not None:
            k = self.profile.slot(t)
            key = ("slot", k) if self.profile.interpolation == "hold" else ("time", t)
        else:
            return self._static
        if self._cache is not None and self._cache[0] == key:
            return self._cache[1]
        graph = self.layout.graph
        if self.world is not None:
            values = self._smooth(self.world.time, np.asarray(self.world.current_edge_times()))
        else:
            assert self.profile is not None
            values = self.layout.free_flow_times(self.vehicle, self.step, self.profile.at(t))
        m = edge_matrix(graph, values)
        m.setflags(write=False)
        self._cache = (key, m)
        return m

    def _smooth(self, now: float, reading: NDArray[np.float64]) -> NDArray[np.float64]:
        if self._smoothed is None or self.window <= 0:
            value = reading
        else:
            then, last = self._smoothed
            keep = np.exp(-(now - then) / self.window)
            value = keep * last + (1 - keep) * reading
        self._smoothed = (now, value)
        return value
