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


class TripOracle:
    """The trip time a vehicle departing now would need on each edge, from the profile's future.

    Each edge's nominal cruise time is covered at the profile's speed factor as it will be: the
    trip ends when ``∫ f_e(τ) dτ`` from the departure reaches the cruise time. The mean factor over
    the trip then gives the stop-to-stop time by the layout's own kinematics (ramps, whole steps),
    so with a constant factor it equals :class:`TrueWeights`. A linearly interpolated profile is
    taken at every step.

    Args:
        layout: The network binding.
        vehicle: The patrol vehicle.
        step: SUMO's step length.
        profile: The run's speed profile (its future is known).
        horizon: The run's duration (s), for sampling a linear profile.
    """

    def __init__(
        self, layout: Layout, vehicle: VehicleSpec, step: float, profile: SpeedProfile, horizon: float
    ) -> None:
        self.layout, self.vehicle, self.step, self.horizon = layout, vehicle, step, horizon
        graph = layout.graph
        self.cruise = np.array([graph.nominal_time(u, v) for u, v in graph.edges], dtype=float)
        self.set_profile(profile)

    def set_profile(self, profile: SpeedProfile) -> None:
        """Replace the profile (a manual speed change); later readings follow it."""
        if profile.interpolation == "linear":  # sampled at every step, then held
            times = np.arange(0.0, max(self.horizon, float(profile.times[-1])) + self.step, self.step)
            factors = np.stack([profile.at(float(t)) for t in times], axis=1)
            profile = SpeedProfile(profile.edges, times, factors, "hold", profile.kind)
        self.profile = profile
        self.times, self.factors = profile.times, profile.factors
        # ∫ f from 0 to each sample time, per edge
        area = self.factors[:, :-1] * np.diff(self.times)
        self.cumulative = np.concatenate([np.zeros((len(self.cruise), 1)), np.cumsum(area, axis=1)], axis=1)
        self._cache: tuple[float, NDArray[np.float64]] | None = None

    def trip_times(self, t: float) -> NDArray[np.float64]:
        """Stop-to-stop time of every patrol edge (``graph.edges`` order) for a departure at ``t``."""
        k = self.profile.slot(t)
        start = self.cumulative[:, k] + self.factors[:, k] * (t - self.times[k])
        target = start + self.cruise
        ends = np.empty(len(self.cruise))
        for e in range(len(self.cruise)):
            row = self.cumulative[e]
            j = max(int(np.searchsorted(row, target[e], side="right")) - 1, k)
            ends[e] = self.times[j] + (target[e] - row[j]) / self.factors[e, j]
        duration = np.maximum(ends - t, 1e-9)
        mean_factor = np.where(self.cruise > 0, self.cruise / duration, 1.0)
        return self.layout.free_flow_times(self.vehicle, self.step, mean_factor)

    def at(self, t: float) -> NDArray[np.float64]:
        """:meth:`trip_times` as an ``n × n`` matrix (read-only, the same array within one time)."""
        if self._cache is not None and self._cache[0] == t:
            return self._cache[1]
        m = edge_matrix(self.layout.graph, self.trip_times(t))
        m.setflags(write=False)
        self._cache = (t, m)
        return m
