"""Ground-truth vertex idleness (spec §6).

Idleness ``I_v(t)`` is the time since vertex v was last visited; every vertex starts at 0 at
time 0. Between visits it grows linearly, so its time integral is exact from the visit times: a gap
of length Δ contributes Δ²/2. The mean graph idleness is that integral over all vertices divided
by ``T·|V|``, the continuous form of the paper's per-second sum (which is lower by about 0.5 s,
since a per-second sawtooth sums to Δ(Δ−1)/2).
"""

from __future__ import annotations

import bisect
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray


class Visit(NamedTuple):
    """An agent reached a vertex (a named tuple: one per visit, made as cheaply as possible).

    Attributes:
        time: When (s).
        vertex: Which vertex.
        agent: Which agent.
        from_vertex: Where the trip started (the vertex itself at the start).
        trip_time: Measured trip time (s); 0 at the start.
    """

    time: float
    vertex: int
    agent: int
    from_vertex: int
    trip_time: float


@dataclass(frozen=True)
class IdlenessSummary:
    """Idleness metrics of one run.

    Attributes:
        duration: The horizon T (s).
        mean_idleness: Time-average mean graph idleness (paper metric, s).
        max_idleness: Largest idleness of any vertex at any time (s).
        visits: Number of visits (start positions included).
        interval_count: Number of visit intervals (patrolling_sim: first visit per vertex only initialises).
        avg_interval_idleness: Mean over vertices of the per-vertex mean interval
            (patrolling_sim avg_idleness).
        worst_vertex_interval: Largest per-vertex mean interval.
        median_vertex_interval: Median of per-vertex mean intervals.
        stddev_vertex_interval: Standard deviation across vertices of per-vertex mean intervals.
        global_interval_min: Shortest interval over all vertices.
        global_interval_mean: Mean of all intervals pooled.
        global_interval_std: Standard deviation of all intervals pooled.
        global_interval_max: Longest interval.
        complete_cycles: Fewest intervals of any vertex (patrolling_sim complete patrol cycles).
        unvisited_vertices: Vertices never visited.
        p95_vertex_interval: The 95th percentile over vertices of each vertex's longest gap: its
            longest idle stretch over the run, from the start to its first visit and from its last
            visit to the end included (numpy's linear interpolation; the 100th is ``max_idleness``).
    """

    duration: float
    mean_idleness: float
    max_idleness: float
    visits: int
    interval_count: int
    avg_interval_idleness: float | None
    worst_vertex_interval: float | None
    median_vertex_interval: float | None
    stddev_vertex_interval: float | None
    global_interval_min: float | None
    global_interval_mean: float | None
    global_interval_std: float | None
    global_interval_max: float | None
    complete_cycles: int
    unvisited_vertices: int
    p95_vertex_interval: float

    def as_dict(self) -> dict[str, float | int | None]:
        """The summary as a plain dict."""
        return asdict(self)


class IdlenessMonitor:
    """Records visits and computes ground-truth idleness.

    Args:
        n_vertices: Number of vertices.
        t0: Start time (every vertex has idleness 0 then).
    """

    def __init__(self, n_vertices: int, t0: float = 0.0) -> None:
        self.n = n_vertices
        self.t0 = t0
        self.visits: list[Visit] = []
        self._times: list[list[float]] = [[] for _ in range(n_vertices)]

    @classmethod
    def from_visits(cls, n_vertices: int, visits: Iterable[tuple[float, int, int]]) -> IdlenessMonitor:
        """A run's monitor again, from its visits' ``(time, vertex, agent)`` (``visits.parquet``'s rows)."""
        monitor = cls(n_vertices)
        for t, vertex, agent in sorted(visits, key=lambda row: row[0]):  # stable: ties keep their order
            monitor.visit(int(vertex), float(t), int(agent))
        return monitor

    def visit(
        self, vertex: int, t: float, agent: int, from_vertex: int | None = None, trip_time: float = 0.0
    ) -> None:
        """Record that ``agent`` reached ``vertex`` at ``t``."""
        if self._times[vertex] and t < self._times[vertex][-1]:
            raise ValueError("visits must be recorded in time order")
        self.visits.append(Visit(t, vertex, agent, vertex if from_vertex is None else from_vertex, trip_time))
        self._times[vertex].append(t)

    def last_visit(self, v: int) -> float:
        """When ``v`` was last visited (``t0`` if never)."""
        return self._times[v][-1] if self._times[v] else self.t0

    def idleness_at(self, t: float) -> NDArray[np.float64]:
        """Idleness of every vertex at ``t`` (from the visits up to ``t``; ``t - t0`` if none)."""
        last = [ts[k - 1] if (k := bisect.bisect_right(ts, t + 1e-9)) else self.t0 for ts in self._times]
        return np.asarray(t - np.array(last, dtype=float))

    def per_vertex(self, horizon: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Time-mean and longest idleness of every vertex over ``[t0, horizon]``."""
        span = horizon - self.t0
        gaps = [self._gaps(v, horizon) for v in range(self.n)]
        mean = np.array([sum(g * g for g in gs) / (2 * span) if span > 0 else 0.0 for gs in gaps])
        return mean, np.array([max(gs) for gs in gaps])

    def longest_gaps(self, horizon: float) -> NDArray[np.float64]:
        """Each vertex's longest idle stretch over ``[t0, horizon]`` (the whole span if never visited)."""
        return np.array([max(self._gaps(v, horizon)) for v in range(self.n)], dtype=float)

    def _gaps(self, v: int, horizon: float) -> list[float]:
        """Lengths of the idle stretches of ``v`` over ``[t0, horizon]``."""
        points = [self.t0, *[t for t in self._times[v] if t <= horizon], horizon]
        return [b - a for a, b in zip(points, points[1:], strict=False)]

    def series(self, horizon: float, interval: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Idleness sampled every ``interval`` seconds from ``t0`` to ``horizon``.

        Returns:
            The sample times ``(k,)`` and idleness ``(k, n)``.
        """
        times = np.arange(self.t0, horizon + 1e-9, interval)
        values = np.empty((len(times), self.n))
        for v in range(self.n):
            visits = np.asarray(self._times[v], dtype=float)
            if len(visits) == 0:
                values[:, v] = times - self.t0
                continue
            idx = np.searchsorted(visits, times, side="right")
            values[:, v] = times - np.where(idx > 0, visits[np.maximum(idx - 1, 0)], self.t0)
        return times, values

    def intervals(self, v: int) -> list[float]:
        """Intervals between successive visits of ``v`` (the first visit only initialises)."""
        ts = self._times[v]
        return [b - a for a, b in zip(ts, ts[1:], strict=False)]

    def summary(self, horizon: float) -> IdlenessSummary:
        """Metrics over ``[t0, horizon]``."""
        span = horizon - self.t0
        if span <= 0:
            raise ValueError("horizon must be after the start")
        integral = 0.0
        longest = np.empty(self.n)
        for v in range(self.n):
            gaps = self._gaps(v, horizon)
            integral += sum(g * g for g in gaps) / 2
            longest[v] = max(gaps)
        per_vertex = [self.intervals(v) for v in range(self.n)]
        means = [float(np.mean(iv)) for iv in per_vertex if iv]
        pooled = [x for iv in per_vertex for x in iv]

        def stat(values: list[float], fn: str) -> float | None:
            if not values:
                return None
            return float(getattr(np, fn)(values))

        return IdlenessSummary(
            duration=span,
            mean_idleness=integral / (span * self.n),
            max_idleness=float(longest.max()) if self.n else 0.0,
            visits=len(self.visits),
            interval_count=len(pooled),
            avg_interval_idleness=stat(means, "mean"),
            worst_vertex_interval=stat(means, "max"),
            median_vertex_interval=stat(means, "median"),
            stddev_vertex_interval=stat(means, "std"),
            global_interval_min=stat(pooled, "min"),
            global_interval_mean=stat(pooled, "mean"),
            global_interval_std=stat(pooled, "std"),
            global_interval_max=stat(pooled, "max"),
            complete_cycles=min(len(iv) for iv in per_vertex),
            unvisited_vertices=sum(1 for v in range(self.n) if not self._times[v]),
            p95_vertex_interval=float(np.percentile(longest, 95)) if self.n else 0.0,
        )
