"""Per-road speed factors that make routed patrol trips take a travel-time table's durations (NNLS).

On a real road network a patrol edge is a route over several roads, and roads are shared between
routes. For each slot we look for one travel-time multiplier ``x_r`` per road such that every
route's time ``Σ_r t_re · x_r`` (``t_re`` the free-flow time of the part of road r the route
drives) matches the table's duration less the acceleration and braking time, by non-negative
least squares on ``x_r - x_min``, with a weak pull of every road towards its free-flow speed
(rows ``λ (x_r - 1)``) so that roads no route constrains stay at nominal. The speed factor of a
road is ``1 / x_r``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import nnls

if TYPE_CHECKING:
    from patrol_sumo.graph.road_net import RoadNetwork


@dataclass(frozen=True)
class RoadFit:
    """Fitted road speed factors per slot.

    Attributes:
        roads: SUMO road ids.
        times: Slot start times (s).
        factors: ``(len(roads), len(times))`` speed factors (1 = free flow).
        residuals: Per slot, the RMS relative error of the fitted route times.
        max_residual: Largest relative error of any route in any slot.
    """

    roads: tuple[str, ...]
    times: NDArray[np.float64]
    factors: NDArray[np.float64]
    residuals: NDArray[np.float64]
    max_residual: float

    def window(self, first: int, begin: float) -> RoadFit:
        """The slots from ``first`` on, their times counted from ``begin`` (as ``SpeedProfile.window``)."""
        times = np.concatenate([[0.0], self.times[first + 1 :] - begin])
        return RoadFit(self.roads, times, self.factors[:, first:], self.residuals[first:], self.max_residual)


def fit_road_factors(
    usage: NDArray[np.float64],
    targets: NDArray[np.float64],
    roads: tuple[str, ...],
    times: NDArray[np.float64],
    *,
    min_multiplier: float = 0.5,
    pull: float = 0.3,
) -> RoadFit:
    """Fit per-road multipliers slot by slot.

    Args:
        usage: ``(routes, roads)`` free-flow seconds each route spends on each road.
        targets: ``(routes, slots)`` cruise times to match (s).
        roads: Road ids (columns of ``usage``).
        times: Slot start times.
        min_multiplier: Lowest travel-time multiplier (a road at most ``1/min_multiplier`` × faster).
        pull: Weight of the rows pulling each road to free flow. Stronger pulls leave larger fit
            residuals but fewer abrupt speed changes between roads, which SUMO's cars cannot follow
            without extra braking and accelerating (0.3: 13 % RMS fit residual and 13 % median
            replay error on the Bristol arterial extract, against 11 % and 18 % at 0.05).
    """
    n_routes, n_roads = usage.shape
    # rows weighted by 1 / target: the fit minimises relative errors, so short routes count too
    floor = min_multiplier * usage.sum(axis=1, keepdims=True)
    targets = np.maximum(targets, floor)
    lam = pull * np.sqrt(n_routes / max(n_roads, 1))
    factors = np.ones((n_roads, targets.shape[1]))
    residuals = np.zeros(targets.shape[1])
    worst = 0.0
    ridge = lam * np.eye(n_roads)
    for s in range(targets.shape[1]):
        w = 1.0 / targets[:, s]
        a = np.vstack([usage * w[:, None], ridge])
        b = np.concatenate([np.ones(n_routes), lam * np.ones(n_roads)])  # route rows: fitted/target = 1
        y, _ = nnls(a, b - a @ np.full(n_roads, min_multiplier), maxiter=50 * n_roads)
        x = y + min_multiplier
        rel = usage @ x / targets[:, s] - 1.0
        residuals[s] = float(np.sqrt(np.mean(rel**2)))
        worst = max(worst, float(np.abs(rel).max()))
        factors[:, s] = 1.0 / x
    return RoadFit(roads, times, factors, residuals, worst)


def route_usage(
    road: RoadNetwork, max_speed: float = float("inf")
) -> tuple[tuple[str, ...], NDArray[np.float64]]:
    """Roads used by the patrol routes and the free-flow seconds each route spends on each.

    Args:
        road: A :class:`~patrol_sumo.graph.road_net.RoadNetwork`.
        max_speed: The vehicle's top speed (it caps fast roads, as in the nominal times).
    """
    lengths = road.roads  # (length, speed) of every road a route uses
    assert lengths is not None, "a road network with its routes built"
    edges = list(road.graph.edges)
    roads: dict[str, int] = {}
    cells: list[tuple[int, int, float]] = []
    for i, (u, v) in enumerate(edges):
        path = road.routes[(u, v)]
        su, sv = road.stops[u], road.stops[v]
        for k, rid in enumerate(path):
            full, speed = lengths[rid]
            seg = full
            if k == 0:
                seg -= su.pos
            if k == len(path) - 1:
                seg = seg - full + sv.pos if len(path) > 1 else sv.pos - su.pos
            if seg > 0:
                cells.append((i, roads.setdefault(rid, len(roads)), seg / min(speed, max_speed)))
    usage = np.zeros((len(edges), len(roads)))
    for i, j, t in cells:
        usage[i, j] += t
    return tuple(roads), usage
