"""Where a scenario's patrol graph comes from: generated, a patrolling_sim map, or a SUMO net + POIs."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.generators import (
    PATROLLING_SIM_GRID_ORIGIN,
    PATROLLING_SIM_GRID_SPACING,
    grid_graph,
    random_planar_graph,
    ring_graph,
)
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.graph.patrolling_sim import read_patrolling_sim_graph
from patrol_sumo.graph.road_net import RoadNetwork, load_road_network
from patrol_sumo.params import POSITIVE, Described, Range

#: Patrol edges over POIs: a rule, or an edge-list CSV (``from,to`` of POI ids).
EdgeRule = Annotated[
    Literal["delaunay", "complete"] | Path, Described("'delaunay', 'complete' or an edge-list CSV")
]


@dataclass(frozen=True)
class LoadedGraph:
    """A patrol graph and, for road networks, its binding to the SUMO net.

    Attributes:
        graph: The patrol graph.
        road: The road-network binding, or ``None`` when SUMO's network is built from the graph.
    """

    graph: PatrolGraph
    road: RoadNetwork | None = None


@dataclass(frozen=True)
class GridSource:
    """A generated 4-connected grid (patrolling_sim numbering and geometry by default).

    Vertices are numbered column by column from the top-left, as patrolling_sim's ``grid.graph``:
    vertex ``c * rows + r`` is column ``c`` (left to right), row ``r`` (top to bottom). On the
    default 5 × 5 grid, 0 is top-left, 4 bottom-left, 20 top-right and 24 bottom-right.

    Attributes:
        rows: Rows.
        cols: Columns.
        spacing: Neighbour distance (m).
        origin: Bottom-left vertex position (m).
    """

    rows: Annotated[int, Range(ge=1)] = 5
    cols: Annotated[int, Range(ge=1)] = 5
    spacing: Annotated[float, POSITIVE] = PATROLLING_SIM_GRID_SPACING
    origin: Annotated[tuple[float, float], Described("[x, y] in metres")] = PATROLLING_SIM_GRID_ORIGIN

    def __post_init__(self) -> None:
        if self.rows * self.cols < 2:
            raise ValueError(f"a {self.rows}x{self.cols} grid has one vertex: patrol needs at least 2")

    def load(self, speed: float, vclass: str = "passenger") -> LoadedGraph:
        """Generate the graph with nominal times at ``speed`` (its built network admits every class)."""
        return LoadedGraph(grid_graph(self.rows, self.cols, self.spacing, self.origin, speed=speed))


@dataclass(frozen=True)
class RingSource:
    """A generated ring on a regular polygon.

    Attributes:
        vertices: Number of vertices.
        edge_length: Side length (m).
    """

    vertices: Annotated[int, Range(ge=3)] = 6
    edge_length: Annotated[float, POSITIVE] = 20.0

    def load(self, speed: float, vclass: str = "passenger") -> LoadedGraph:
        """Generate the graph with nominal times at ``speed`` (its built network admits every class)."""
        return LoadedGraph(ring_graph(self.vertices, self.edge_length, speed=speed))


@dataclass(frozen=True)
class RandomSource:
    """A generated random map: points in a rectangle joined to their Delaunay neighbours.

    The same ``seed`` gives the same map (the run's seed does not move it), so a folder of
    scenarios that differ in ``seed`` is a family of maps, e.g. for training a strategy on maps
    it will not be tested on.

    Attributes:
        vertices: Number of vertices.
        width: Rectangle width (m).
        height: Rectangle height (m).
        min_separation: Least distance between two vertices (m).
        seed: The map's seed.
        loops: Edges beyond a spanning tree, per vertex, for a corridor map (unset: every Delaunay
            edge but the hull's long ones).
    """

    vertices: Annotated[int, Range(ge=3)] = 30
    width: Annotated[float, POSITIVE] = 40.0
    height: Annotated[float, POSITIVE] = 30.0
    min_separation: Annotated[float, Range(ge=0.0)] = 3.0
    seed: Annotated[int, Range(ge=0)] = 1
    loops: Annotated[float, Range(ge=0.0)] | None = None

    def load(self, speed: float, vclass: str = "passenger") -> LoadedGraph:
        """Generate the map with nominal times at ``speed`` (its built network admits every class)."""
        name = f"random-{self.vertices}-s{self.seed}"
        graph = random_planar_graph(
            self.vertices, self.width, self.height, self.seed, speed, self.min_separation, name, self.loops
        )
        return LoadedGraph(graph)


@dataclass(frozen=True)
class PatrollingSimSource:
    """A ROS patrolling_sim ``.graph`` map.

    Attributes:
        file: The ``.graph`` file.
        weights: ``"euclidean"`` (MAGESim) or ``"cost"`` (patrolling_sim COST × resolution).
    """

    file: Path
    weights: Literal["euclidean", "cost"] = "euclidean"

    def load(self, speed: float, vclass: str = "passenger") -> LoadedGraph:
        """Read the map with nominal times at ``speed`` (its built network admits every class)."""
        return LoadedGraph(read_patrolling_sim_graph(self.file, weights=self.weights, speed=speed))


@dataclass(frozen=True)
class SumoNetSource:
    """A SUMO road network with POIs: a list of your own, or a number spread over the network.

    Attributes:
        net: The ``.net.xml`` (or ``.net.xml.gz``); may be left out when ``sumo.config`` names one.
        pois: POI CSV (``x,y`` in network metres, or ``lat,lon``), or how many POIs to spread evenly
            over the roads the patrol can drive (written to the run's ``pois.csv`` to edit).
        edges: Patrol edges: an edge-list CSV, ``"delaunay"`` or ``"complete"``.
        snap_radius: How far a POI may be from its road (m).
        seed: Where spread POIs start (with ``pois`` a number); the run seed does not move them.
    """

    net: Path | None = None
    pois: Annotated[Path | int, Range(ge=2)] = 12
    edges: EdgeRule = "delaunay"
    snap_radius: Annotated[float, POSITIVE] = 200.0
    seed: Annotated[int, Range(ge=0)] = 1

    def load(self, speed: float, vclass: str = "passenger") -> LoadedGraph:
        """Snap the POIs and route the patrol edges for ``vclass``, capping lane speeds at ``speed``.

        Raises:
            InputError: If no network is named, or the POIs cannot be placed.
        """
        if self.net is None:
            raise InputError(
                [Problem("scenario", "graph.net", "missing: expected a .net.xml (or sumo.config)")]
            )
        road = load_road_network(
            self.net,
            self.pois,
            self.edges,
            vclass=vclass,
            max_speed=speed,
            snap_radius=self.snap_radius,
            seed=self.seed,
        )
        return LoadedGraph(road.graph, road)


@dataclass(frozen=True)
class PoiGraphSource:
    """An abstract road graph over POIs given by latitude and longitude (no road network).

    Attributes:
        pois: POI CSV with ``lat,lon`` columns.
        edges: ``"delaunay"`` (Delaunay neighbours, both directions), ``"complete"`` or an edge-list CSV.
        detour: Road length / straight-line distance.
    """

    pois: Path
    edges: EdgeRule = "delaunay"
    detour: Annotated[float, POSITIVE] = 1.3

    def load(self, speed: float, vclass: str = "passenger") -> LoadedGraph:
        """Build the graph with nominal times at ``speed`` (its built network admits every class)."""
        from patrol_sumo.graph.poi_graph import poi_patrol_graph

        return LoadedGraph(poi_patrol_graph(self.pois, str(self.edges), self.detour, speed, self.pois.stem))


@dataclass(frozen=True)
class GeoJsonRoadsSource:
    """POIs on a road network built from OSM-derived GeoJSON linestrings (e.g. an arterial extract).

    Attributes:
        geojson: The linestrings (``properties.highway`` = ``"road"``, ``maxspeed`` like ``"30 mph"``).
        pois: POI CSV with ``lat,lon``.
        edges: Patrol edges: ``"delaunay"``, ``"complete"`` or an edge-list CSV.
        snap_radius: How far a POI may be from its road (m).
        margin: Roads this far around the POIs' bounding box are kept (m).
    """

    geojson: Path
    pois: Path
    edges: EdgeRule = "delaunay"
    snap_radius: Annotated[float, POSITIVE] = 800.0
    margin: Annotated[float, POSITIVE] = 1500.0

    def load(self, speed: float, vclass: str = "passenger") -> LoadedGraph:
        """Build (or reuse) the network, snap the POIs and route the patrol edges for ``vclass``."""
        from patrol_sumo.graph.geojson_net import build_geojson_net, poi_box

        net = build_geojson_net(self.geojson, poi_box(self.pois, self.margin))
        road = load_road_network(
            net, self.pois, self.edges, vclass=vclass, max_speed=speed, snap_radius=self.snap_radius
        )
        return LoadedGraph(road.graph, road)


GraphSource = (
    GridSource
    | RingSource
    | RandomSource
    | PatrollingSimSource
    | SumoNetSource
    | PoiGraphSource
    | GeoJsonRoadsSource
)
SOURCES: dict[str, Any] = {
    "grid": GridSource,
    "ring": RingSource,
    "random": RandomSource,
    "patrolling_sim": PatrollingSimSource,
    "sumo_net": SumoNetSource,
    "pois": PoiGraphSource,
    "geojson": GeoJsonRoadsSource,
}


@functools.lru_cache(maxsize=16)
def load_graph(source: GraphSource, speed: float, vclass: str = "passenger") -> LoadedGraph:
    """``source.load(speed, vclass)``, memoised: sweeps load the same map for every run (read-only)."""
    return source.load(speed, vclass)
