"""Patrol graphs over a real SUMO road network: POIs snapped to roads, patrol edges routed.

A POI list (CSV with ``x,y`` in network metres or ``lat,lon``) gives the patrol vertices. Each
POI is snapped to the nearest road its vehicles may use; its stop is the closest lane position.
Patrol edges come from an edge list (CSV ``from,to`` of POI ids), or from a rule: ``complete``
(every ordered pair) or ``delaunay`` (Delaunay neighbours, both directions). Every patrol edge
is routed over the road network by free-flow time; that time is the edge's nominal time.
"""

from __future__ import annotations

import csv
import io
import logging
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import networkx as nx

from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.graph.patrol_graph import PatrolGraph

log = logging.getLogger("patrol_sumo.graph.road_net")

EDGE_RULES = ("complete", "delaunay")
SNAP_RADIUS = 200.0  # metres searched around a POI for a usable road


@dataclass(frozen=True)
class RoadStop:
    """Where a patrol vertex's stop is on the road network.

    Attributes:
        edge: SUMO edge id.
        pos: Stop position along the edge's first lane (m).
    """

    edge: str
    pos: float


@dataclass(frozen=True)
class RoadNetwork:
    """A patrol graph bound to a SUMO road network.

    Attributes:
        graph: The patrol graph (vertex positions are POI positions in network metres).
        net_file: The SUMO network.
        stops: Stop location per vertex.
        routes: SUMO edge route per patrol edge, from the origin's stop edge to the target's.
    """

    graph: PatrolGraph
    net_file: Path
    stops: tuple[RoadStop, ...]
    routes: dict[tuple[int, int], tuple[str, ...]]


def read_poi_csv(path: Path) -> tuple[list[str], list[tuple[float, float]], bool]:
    """Read POIs: labels and coordinates, and whether the coordinates are (lon, lat).

    Raises:
        InputError: If the file is unreadable or lacks ``x,y`` / ``lat,lon`` columns.
    """
    rows = list(csv.DictReader(io.StringIO(read_text(path), newline="")))
    if not rows:
        raise InputError([Problem(str(path), "", "no POIs: expected a header and at least two rows")])
    cols = set(rows[0])
    geo = {"lat", "lon"} <= cols
    if not geo and not {"x", "y"} <= cols:
        raise InputError([Problem(str(path), "", "expected columns x,y (network metres) or lat,lon")])
    labels, coords = [], []
    problems: list[Problem] = []
    seen: dict[tuple[float, float], int] = {}
    for i, row in enumerate(rows, start=2):
        try:
            a, b = (float(row["lon"]), float(row["lat"])) if geo else (float(row["x"]), float(row["y"]))
        except (TypeError, ValueError):
            problems.append(Problem(str(path), f"line {i}", "coordinates must be numbers"))
            continue
        if not (math.isfinite(a) and math.isfinite(b)):
            problems.append(Problem(str(path), f"line {i}", f"coordinates must be finite, got {a}, {b}"))
            continue
        if geo and not (-180 <= a <= 180 and -90 <= b <= 90):
            problems.append(
                Problem(
                    str(path), f"line {i}", f"lat {b} / lon {a} out of range: expected -90..90 / -180..180"
                )
            )
            continue
        if (a, b) in seen:
            problems.append(
                Problem(str(path), f"line {i}", f"the same place as line {seen[(a, b)]}: POIs must differ")
            )
            continue
        seen[(a, b)] = i
        labels.append(row.get("name") or row.get("id") or str(i - 2))
        coords.append((a, b))
    if problems:
        raise InputError(problems)
    if len(coords) < 2:
        raise InputError([Problem(str(path), "", f"{len(coords)} POI: a patrol needs at least 2")])
    return labels, coords, geo


def _delaunay_pairs(coords: list[tuple[float, float]], file: str = "") -> set[tuple[int, int]]:
    """Delaunay neighbours, both directions; fewer than 3 POIs, or all on one line, form a chain."""
    from scipy.spatial import Delaunay, QhullError

    order = sorted(range(len(coords)), key=lambda k: coords[k])
    chain = {(a, b) for a, b in zip(order, order[1:], strict=False)}
    if len(coords) < 3:
        return chain | {(b, a) for a, b in chain}
    try:
        tri = Delaunay(coords)
    except QhullError:  # every POI on one line: no triangle; neighbours along the line instead
        if file:
            log.warning("%s: the POIs lie on one line; Delaunay neighbours are the line's order", file)
        return chain | {(b, a) for a, b in chain}
    pairs: set[tuple[int, int]] = set()
    for simplex in tri.simplices:
        for i in range(3):
            a, b = int(simplex[i]), int(simplex[(i + 1) % 3])
            pairs.add((a, b))
            pairs.add((b, a))
    return pairs


def load_road_network(
    net_file: Path,
    pois: Path,
    edges: str | Path,
    *,
    vclass: str = "passenger",
    max_speed: float = 13.89,
    snap_radius: float | None = None,
) -> RoadNetwork:
    """Snap POIs onto ``net_file`` and route the patrol edges.

    Args:
        net_file: SUMO ``.net.xml``.
        pois: POI CSV.
        edges: An edge-list CSV path, or a rule name from :data:`EDGE_RULES`.
        vclass: SUMO vehicle class that must be allowed on stop edges.
        max_speed: Vehicle max speed, capping lane speeds for nominal times.
        snap_radius: How far a POI may be from its road (m; default :data:`SNAP_RADIUS`).

    Raises:
        InputError: If a POI cannot be snapped, two POIs share a road, or an edge has no route.
    """
    import sumolib

    radius = SNAP_RADIUS if snap_radius is None else snap_radius
    net = sumolib.net.readNet(str(net_file))
    labels, coords, geo = read_poi_csv(pois)
    if geo:
        coords = [tuple(net.convertLonLat2XY(lon, lat)) for lon, lat in coords]
    problems: list[Problem] = []
    stops: list[RoadStop] = []
    used: dict[str, int] = {}
    for i, (x, y) in enumerate(coords):
        with warnings.catch_warnings():
            # without the optional rtree module sumolib searches edges by brute force: fine for POI lists
            warnings.filterwarnings("ignore", message="Module 'rtree' not available")
            nearby = net.getNeighboringEdges(x, y, radius)
        candidates = [(dist, e) for e, dist in nearby if e.allows(vclass) and e.getLength() > 10]
        if not candidates:
            problems.append(Problem(str(pois), labels[i], f"no road for {vclass} within {radius:.0f} m"))
            stops.append(RoadStop("", 0.0))
            continue
        candidates.sort(key=lambda c: (c[0], c[1].getID()))
        edge = next((e for _, e in candidates if e.getID() not in used), candidates[0][1])
        if edge.getID() in used:
            problems.append(
                Problem(str(pois), labels[i], f"snaps to the same road as {labels[used[edge.getID()]]}")
            )
        used[edge.getID()] = i
        lane = edge.getLane(0)
        pos, _ = lane.getClosestLanePosAndDist((x, y))
        pos = min(max(pos, 5.0), lane.getLength() - 1.0)
        stops.append(RoadStop(edge.getID(), float(pos)))
    if problems:
        raise InputError(problems)

    if isinstance(edges, Path):
        pairs = _read_edge_list(edges, labels)
    elif edges == "complete":
        pairs = {(a, b) for a in range(len(coords)) for b in range(len(coords)) if a != b}
    elif edges == "delaunay":
        pairs = _delaunay_pairs(coords, str(pois))
    else:
        raise ValueError(f"edges must be a CSV path or one of {EDGE_RULES}")

    g = nx.DiGraph()
    for i, (x, y) in enumerate(coords):
        g.add_node(i, pos=(float(x), float(y)), label=labels[i])
    routes: dict[tuple[int, int], tuple[str, ...]] = {}
    for a, b in sorted(pairs):
        sa, sb = stops[a], stops[b]
        path, _ = net.getShortestPath(net.getEdge(sa.edge), net.getEdge(sb.edge), vClass=vclass)
        if not path:
            problems.append(Problem(str(pois), f"{labels[a]}->{labels[b]}", "no route on the road network"))
            continue
        length = 0.0
        time = 0.0
        for k, e in enumerate(path):
            seg = e.getLength()
            if k == 0:
                seg -= sa.pos
            if k == len(path) - 1:
                seg = seg - e.getLength() + sb.pos if len(path) > 1 else sb.pos - sa.pos
            seg = max(seg, 0.0)
            length += seg
            time += seg / min(e.getSpeed(), max_speed)
        if length <= 0:
            problems.append(Problem(str(pois), f"{labels[a]}->{labels[b]}", "route has zero length"))
            continue
        routes[(a, b)] = tuple(e.getID() for e in path)
        g.add_edge(a, b, length=length, nominal_time=time)
    if problems:
        raise InputError(problems)
    log.info("road network %s: %d POIs, %d patrol edges", net_file.name, len(coords), len(routes))
    name = Path(net_file.name.removesuffix(".gz")).stem  # city.net.xml(.gz) -> city.net
    return RoadNetwork(PatrolGraph(g, name=name), net_file, tuple(stops), routes)


def _read_edge_list(path: Path, labels: list[str]) -> set[tuple[int, int]]:
    index = {label: i for i, label in enumerate(labels)} | {str(i): i for i in range(len(labels))}
    rows = list(csv.DictReader(io.StringIO(read_text(path), newline="")))
    pairs: set[tuple[int, int]] = set()
    problems = []
    for i, row in enumerate(rows, start=2):
        a, b = index.get(str(row.get("from"))), index.get(str(row.get("to")))
        if a is None or b is None or a == b:
            problems.append(Problem(str(path), f"line {i}", "expected from,to naming two different POIs"))
            continue
        pairs.add((a, b))
    if problems:
        raise InputError(problems)
    return pairs
