"""Where patrol vertices are on a SUMO network and how vehicles drive between them."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.graph.road_net import RoadNetwork
from patrol_sumo.graph.sumo_net import edge_id
from patrol_sumo.kinematics import ramp_time, rest_to_rest
from patrol_sumo.world.vehicles import VehicleSpec

STOP_BEFORE_END = 0.1  # metres: stops sit just before the end of an edge, at its junction


@dataclass(frozen=True)
class Trip:
    """A route for one trip and the stop that ends it.

    Attributes:
        edges: SUMO edges; the first is the edge the vehicle stands on (or departs from).
        stop_edge: Edge of the stop at the target vertex.
        stop_pos: Position of that stop along the edge (m).
        depart_pos: Where a newly inserted vehicle starts on ``edges[0]`` (m).
        stop_lane: Lane index of the stop.
        depart_lane: Lane index a newly inserted vehicle starts on.
    """

    edges: tuple[str, ...]
    stop_edge: str
    stop_pos: float
    depart_pos: float = 0.0
    stop_lane: int = 0
    depart_lane: int = 0


class Layout(ABC):
    """Maps patrol vertices and edges onto a SUMO network.

    Args:
        graph: The patrol graph.
        net_file: The SUMO network file.
    """

    #: Whether stops are parking stops (off the lane, so traffic can pass).
    parking: bool = False

    def __init__(self, graph: PatrolGraph, net_file: Path) -> None:
        self.graph = graph
        self.net_file = net_file

    @abstractmethod
    def first_trip(self, start: int, target: int) -> Trip:
        """The trip of a vehicle inserted at ``start`` and sent to ``target``."""

    @abstractmethod
    def trip(self, current_edge: str, at: int, target: int) -> Trip:
        """The trip of a vehicle stopped on ``current_edge`` at vertex ``at``, sent to ``target``."""

    @abstractmethod
    def sumo_edges(self, u: int, v: int) -> tuple[str, ...]:
        """The SUMO edges a trip along patrol edge ``(u, v)`` drives on (their speeds follow its factor)."""

    @abstractmethod
    def free_flow_times(
        self, vehicle: VehicleSpec, step: float, factors: NDArray[np.float64] | None = None
    ) -> NDArray[np.float64]:
        """Stop-to-stop trip time of every patrol edge (in ``graph.edges`` order), whole steps.

        Args:
            vehicle: The patrol vehicle.
            step: SUMO's step length; trips last whole steps, rounded up.
            factors: Speed factor per edge (default 1): the time at the slowed speed.
        """

    def lane(self, road: str) -> int:
        """The lane a patrol vehicle joins ``road`` on (the rightmost one its class may use)."""
        return 0

    def vertex_path(self, at: int, target: int) -> list[int]:
        """Vertices visited from ``at`` to ``target`` (direct if adjacent, else the fastest path)."""
        if self.graph.has_edge(at, target):
            return [at, target]
        return self.graph.shortest_path(at, target)


class JunctionLayout(Layout):
    """A network built from the patrol graph: vertex = junction, patrol edge = road ``v{u}_v{v}``.

    A vehicle at vertex v stands at the end of the road it arrived by, so the next trip starts
    on that road and turns (or U-turns) into the first patrol edge.
    """

    def sumo_edges(self, u: int, v: int) -> tuple[str, ...]:  # noqa: D102
        return (edge_id(u, v),)

    def free_flow_times(  # noqa: D102
        self, vehicle: VehicleSpec, step: float, factors: NDArray[np.float64] | None = None
    ) -> NDArray[np.float64]:
        lengths = self.graph.edge_lengths
        speed = vehicle.max_speed * (np.ones_like(lengths) if factors is None else np.asarray(factors))
        return whole_steps(rest_to_rest(lengths, speed, vehicle.accel, vehicle.decel), step)

    def _stop(self, last: str, u: int, v: int) -> tuple[str, float]:
        return last, max(self.graph.length(u, v) - STOP_BEFORE_END, 0.0)

    def first_trip(self, start: int, target: int) -> Trip:  # noqa: D102
        path = self.vertex_path(start, target)
        edges = tuple(edge_id(a, b) for a, b in zip(path, path[1:], strict=False))
        stop_edge, stop_pos = self._stop(edges[-1], path[-2], path[-1])
        return Trip(edges, stop_edge, stop_pos, depart_pos=0.0)

    def trip(self, current_edge: str, at: int, target: int) -> Trip:  # noqa: D102
        path = self.vertex_path(at, target)
        edges = (current_edge, *(edge_id(a, b) for a, b in zip(path, path[1:], strict=False)))
        stop_edge, stop_pos = self._stop(edges[-1], path[-2], path[-1])
        return Trip(edges, stop_edge, stop_pos)


class RoadLayout(Layout):
    """A real road network: each vertex has one stop on a road, patrol edges are routed roads.

    Stops are parking stops, so a patrol car waiting at a POI does not block traffic.
    """

    parking = True

    def __init__(self, road: RoadNetwork) -> None:
        super().__init__(road.graph, road.net_file)
        self.road = road

    def sumo_edges(self, u: int, v: int) -> tuple[str, ...]:  # noqa: D102
        return self.road.routes[(u, v)]

    def free_flow_times(  # noqa: D102
        self, vehicle: VehicleSpec, step: float, factors: NDArray[np.float64] | None = None
    ) -> NDArray[np.float64]:
        # the routed free-flow time at the slowed speed, plus one acceleration and one braking
        cruise = self.graph.edge_nominal_times
        f = np.ones_like(cruise) if factors is None else np.asarray(factors)
        v = vehicle.max_speed * f
        return whole_steps(cruise / f + ramp_time(v, vehicle.accel, vehicle.decel), step)

    def _route(self, at: int, target: int) -> tuple[str, ...]:
        path = self.vertex_path(at, target)
        edges: list[str] = list(self.road.routes[(path[0], path[1])])
        for a, b in zip(path[1:], path[2:], strict=False):
            edges.extend(self.road.routes[(a, b)][1:])
        return tuple(edges)

    def lane(self, road: str) -> int:  # noqa: D102
        return self.road.lane(road)

    def first_trip(self, start: int, target: int) -> Trip:  # noqa: D102
        stop, first = self.road.stops[target], self.road.stops[start]
        return Trip(self._route(start, target), stop.edge, stop.pos, first.pos, stop.lane, first.lane)

    def trip(self, current_edge: str, at: int, target: int) -> Trip:  # noqa: D102
        stop = self.road.stops[target]
        return Trip(self._route(at, target), stop.edge, stop.pos, stop_lane=stop.lane)


def whole_steps(seconds: NDArray[np.float64], step: float) -> NDArray[np.float64]:
    """Round up to whole simulation steps (SUMO reports arrivals at step ends)."""
    return np.asarray(np.ceil(seconds / step - 1e-6) * step)
