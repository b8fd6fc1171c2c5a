"""Patrol graphs over a real SUMO road network: POIs snapped to roads, patrol edges routed.

A POI list (CSV with ``x,y`` in network metres or ``lat,lon``), or a number of POIs spread over
the network, gives the patrol vertices. Each POI is snapped to the nearest road **in the largest
strongly connected part of the road graph for the patrol's vehicle class** (a road outside it can
be left or reached but not both: one-way fringe roads, car parks, roads only buses or bikes may
use), and its stop goes on the rightmost lane of that road the class may use. Patrol edges come
from an edge list (CSV ``from,to`` of POI ids), or from a rule: ``complete`` (every ordered pair)
or ``delaunay`` (Delaunay neighbours, both directions). Every patrol edge is the shortest route
over the roads (by length, as sumolib's ``getShortestPath``, ties broken as it breaks them); its
free-flow time is the edge's nominal time. The result is cached by the inputs' contents.
"""

from __future__ import annotations

import csv
import hashlib
import io
import logging
import math
import pickle
from dataclasses import dataclass, replace
from pathlib import Path

import networkx as nx
import numpy as np

from patrol_sumo.atomic import atomic_path
from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.graph.road_model import VEHICLE_CLASSES, RoadModel, read_road_model

log = logging.getLogger("patrol_sumo.graph.road_net")

EDGE_RULES = ("complete", "delaunay")
SNAP_RADIUS = 200.0  # metres searched around a POI for a usable road
MIN_STOP_ROAD = 10.0  # metres: a stop needs a road at least this long
MOVED_NOTE = 10.0  # metres: a POI moved further than this to its stop is reported
STOP_MARGINS = (5.0, 1.0)  # metres a stop keeps from the start and the end of its road
#: Bump when what a cached road network holds, or how it is made, changes.
CACHE_VERSION = 3
#: Spread POIs: points sampled along the roads at least this far apart (m), and about this many per POI.
SPREAD_SPACING = 20.0
SPREAD_SAMPLES = 32
#: How spread POIs are placed (in the run id of a scenario that spreads them: new placements, new ids).
SPREAD_METHOD = "kmeans-sampled-1"
#: A patrol edge's route is searched up to this many times the straight line to the farthest target
#: of its origin, plus the slack (m), before the whole network is searched.
ROUTE_REACH = 3.0
ROUTE_SLACK = 2000.0


@dataclass(frozen=True)
class RoadStop:
    """Where a patrol vertex's stop is on the road network.

    Attributes:
        edge: SUMO edge id.
        pos: Stop position along the edge (m).
        lane: The lane index of the stop (the rightmost lane the patrol's class may use).
    """

    edge: str
    pos: float
    lane: int = 0


@dataclass(frozen=True)
class PoiSnap:
    """How a POI reached its stop.

    Attributes:
        label: The POI's name.
        moved: Distance from the POI to its stop (m).
        note: Why a nearer road was not taken, if one was ("" when the stop's road is the nearest).
    """

    label: str
    moved: float
    note: str = ""


@dataclass(frozen=True)
class RoadNetwork:
    """A patrol graph bound to a SUMO road network.

    Attributes:
        graph: The patrol graph (vertex positions are POI positions in network metres).
        net_file: The SUMO network.
        stops: Stop location per vertex.
        routes: SUMO edge route per patrol edge, from the origin's stop edge to the target's.
        vclass: The vehicle class the stops and routes are for.
        snaps: How far each POI moved to its stop.
        roads: ``(length, speed limit)`` of every road a route uses (m, m/s).
        road_ids: Every normal road of the network (to check demand files against).
        lanes: The rightmost lane the class may use on every road of the drivable part.
        generated: Whether the POIs were spread over the network (``pois = N``) rather than given.
    """

    graph: PatrolGraph
    net_file: Path
    stops: tuple[RoadStop, ...]
    routes: dict[tuple[int, int], tuple[str, ...]]
    vclass: str = "passenger"
    snaps: tuple[PoiSnap, ...] = ()
    roads: dict[str, tuple[float, float]] | None = None
    road_ids: frozenset[str] = frozenset()
    lanes: dict[str, int] | None = None
    generated: bool = False

    def lane(self, road: str) -> int:
        """The lane a patrol vehicle uses on ``road`` to stop or to join it (0 where unknown)."""
        return (self.lanes or {}).get(road, 0)

    def moved(self, threshold: float = MOVED_NOTE) -> list[tuple[int, PoiSnap]]:
        """The POIs that moved more than ``threshold`` metres to their stops, by vertex."""
        return [(v, s) for v, s in enumerate(self.snaps) if s.moved > threshold]

    def pois_csv(self) -> str:
        """The POIs as a CSV in network metres (``id,name,x,y``), as ``pois.csv`` takes them."""
        rows = ["id,name,x,y"]
        for v in self.graph.vertices:
            x, y = self.graph.position(v)
            rows.append(f"{v},{self.graph.label(v)},{x:.3f},{y:.3f}")
        return "\n".join(rows) + "\n"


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


def _digest(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def load_road_network(
    net_file: Path,
    pois: Path | int,
    edges: str | Path,
    *,
    vclass: str = "passenger",
    max_speed: float = 13.89,
    snap_radius: float | None = None,
    seed: int = 1,
    cache_dir: Path | None = None,
) -> RoadNetwork:
    """Snap POIs onto ``net_file`` and route the patrol edges (cached by the inputs' contents).

    Args:
        net_file: SUMO ``.net.xml`` (or ``.net.xml.gz``).
        pois: A POI CSV, or how many POIs to spread over the network.
        edges: An edge-list CSV path, or a rule name from :data:`EDGE_RULES`.
        vclass: SUMO vehicle class of the patrol (stops and routes use only lanes it may use).
        max_speed: Vehicle max speed, capping lane speeds for nominal times.
        snap_radius: How far a POI may be from its road (m; default :data:`SNAP_RADIUS`).
        seed: Where spread POIs start (with ``pois`` a number).
        cache_dir: Cache root (default: the patrol-sumo cache).

    Raises:
        InputError: If a POI cannot be snapped, two POIs share a road, the network has no road for
            ``vclass``, or an edge has no route.
    """
    from patrol_sumo.sumo_env import default_cache_dir

    radius = SNAP_RADIUS if snap_radius is None else snap_radius
    if vclass not in VEHICLE_CLASSES:
        raise ValueError(f"unknown SUMO vehicle class {vclass!r}")
    parts = [
        f"v{CACHE_VERSION}",
        _digest(net_file),
        f"pois:{pois}" if isinstance(pois, int) else _digest(pois),
        _digest(edges) if isinstance(edges, Path) else str(edges),
        vclass,
        repr(float(max_speed)),
        repr(float(radius)),
        str(seed) if isinstance(pois, int) else "",
    ]
    key = hashlib.sha256("\0".join(parts).encode()).hexdigest()[:24]
    cache = (cache_dir or default_cache_dir()) / "roads" / f"{key}.pickle"
    if cache.is_file():
        try:
            with open(cache, "rb") as fh:
                road: RoadNetwork = pickle.load(fh)
            return replace(road, net_file=net_file)
        except Exception as exc:  # a cache file of another version: build it again
            log.debug("road cache %s unreadable (%s): rebuilding", cache, exc)
    road = _build(net_file, pois, edges, vclass, max_speed, radius, seed)
    try:
        with atomic_path(cache) as tmp:
            tmp.write_bytes(pickle.dumps(road, protocol=pickle.HIGHEST_PROTOCOL))
    except OSError as exc:  # a read-only cache costs time, not results
        log.info("could not cache the road network at %s: %s", cache, exc)
    return road


def _build(
    net_file: Path,
    pois: Path | int,
    edges: str | Path,
    vclass: str,
    max_speed: float,
    radius: float,
    seed: int,
) -> RoadNetwork:
    model = read_road_model(net_file)
    part = model.largest_part(vclass)
    if not part.any():
        raise InputError(
            [Problem(str(net_file), "", f"no road allows the patrol's vehicle class {vclass!r}")]
        )
    usable = part & (model.length > MIN_STOP_ROAD)
    if isinstance(pois, int):
        labels, coords = spread_pois(model, usable, pois, seed)
        where, generated = f"{net_file} (pois = {pois})", True
    else:
        labels, coords, geo = read_poi_csv(pois)
        if geo:
            convert = model.lonlat_to_xy()
            coords = [convert(lon, lat) for lon, lat in coords]
        where, generated = str(pois), False
    stops, snaps = _snap(model, part, usable, labels, coords, vclass, radius, where)

    if isinstance(edges, Path):
        pairs = _read_edge_list(edges, labels)
    elif edges == "complete":
        pairs = {(a, b) for a in range(len(coords)) for b in range(len(coords)) if a != b}
    elif edges == "delaunay":
        pairs = _delaunay_pairs(coords, where)
    else:
        raise ValueError(f"edges must be a CSV path or one of {EDGE_RULES}")

    g = nx.DiGraph()
    for i, (x, y) in enumerate(coords):
        g.add_node(i, pos=(float(x), float(y)), label=labels[i])
    reach: dict[int, float] = {}
    for a, b in pairs:
        reach[a] = max(reach.get(a, 0.0), math.dist(coords[a], coords[b]))
    paths = _shortest_paths(model, vclass, [model.index[s.edge] for s in stops], sorted(pairs), reach)
    routes: dict[tuple[int, int], tuple[str, ...]] = {}
    problems: list[Problem] = []
    length_of, speed_of = model.length, model.speed
    for (a, b), path in zip(sorted(pairs), paths, strict=True):
        sa, sb = stops[a], stops[b]
        if path is None:
            problems.append(Problem(where, f"{labels[a]}->{labels[b]}", "no route on the road network"))
            continue
        length = 0.0
        time = 0.0
        for k, e in enumerate(path):
            full = float(length_of[e])
            seg = full
            if k == 0:
                seg -= sa.pos
            if k == len(path) - 1:
                seg = seg - full + sb.pos if len(path) > 1 else sb.pos - sa.pos
            seg = max(seg, 0.0)
            length += seg
            time += seg / min(float(speed_of[e]), max_speed)
        if length <= 0:
            problems.append(Problem(where, f"{labels[a]}->{labels[b]}", "route has zero length"))
            continue
        routes[(a, b)] = tuple(model.ids[e] for e in path)
        g.add_edge(a, b, length=length, nominal_time=time)
    if problems:
        raise InputError(problems)
    used = {e for route in routes.values() for e in route}
    roads = {e: (float(length_of[model.index[e]]), float(speed_of[model.index[e]])) for e in used}
    log.info("road network %s: %d POIs, %d patrol edges", net_file.name, len(coords), len(routes))
    name = Path(net_file.name.removesuffix(".gz")).stem  # city.net.xml(.gz) -> city.net
    graph = PatrolGraph(g, name=name)
    lanes = {model.ids[e]: model.lane_for(int(e), vclass) or 0 for e in np.flatnonzero(part)}
    return RoadNetwork(
        graph,
        net_file,
        tuple(stops),
        routes,
        vclass,
        tuple(snaps),
        roads,
        frozenset(model.ids),
        lanes,
        generated,
    )


def _snap(
    model: RoadModel,
    part: np.ndarray,
    usable: np.ndarray,
    labels: list[str],
    coords: list[tuple[float, float]],
    vclass: str,
    radius: float,
    where: str,
) -> tuple[list[RoadStop], list[PoiSnap]]:
    """Each POI's stop on the nearest usable road that no earlier POI took (every problem at once)."""
    from sumolib.geomhelper import (
        distancePointToPolygon,
        polygonOffsetAndDistanceToPoint,
        polyLength,
        positionAtShapeOffset,
    )

    boxes = model.boxes
    xmin, ymin, xmax, ymax = model.boundary
    problems: list[Problem] = []
    stops: list[RoadStop] = []
    snaps: list[PoiSnap] = []
    used: dict[str, int] = {}
    shapes: dict[int, list[tuple[float, float]]] = {}

    def shape(e: int) -> list[tuple[float, float]]:
        if e not in shapes:
            shapes[e] = model.edge_shape(e)
        return shapes[e]

    for i, ((x, y), near) in enumerate(zip(coords, _near_boxes(boxes, coords, radius), strict=True)):
        # roads whose box is within the radius; the exact distance (sumolib's) decides among them
        found = [(float(distancePointToPolygon((x, y), shape(int(e)))), int(e)) for e in near]
        found = [(d, e) for d, e in found if d < radius]
        candidates = sorted(((d, model.ids[e]), e) for d, e in found if usable[e])
        if not candidates:
            outside = not (xmin - radius <= x <= xmax + radius and ymin - radius <= y <= ymax + radius)
            if outside:
                what = (
                    f"({x:.0f}, {y:.0f}) is outside the network (x {xmin:.0f}..{xmax:.0f}, "
                    f"y {ymin:.0f}..{ymax:.0f}) by more than the snap radius ({radius:.0f} m)"
                )
            else:
                what = f"no road for {vclass} within {radius:.0f} m"
                if found:
                    why = _why(found, part, model)
                    what += f" in the largest strongly connected part of the network ({why})"
            problems.append(Problem(where, labels[i], what))
            stops.append(RoadStop("", 0.0))
            snaps.append(PoiSnap(labels[i], math.inf))
            continue
        (dist, eid), e = next((c for c in candidates if c[0][1] not in used), candidates[0])
        if eid in used:
            problems.append(Problem(where, labels[i], f"snaps to the same road as {labels[used[eid]]}"))
        lane_index = model.lane_for(e, vclass)
        assert lane_index is not None  # usable roads have a lane the class may use
        lane = model.lanes[e][lane_index]
        lane_shape = [(p[0], p[1]) for p in lane.shape]
        drawn = polyLength(lane_shape)
        factor = lane.length / drawn if drawn > 0 else 1.0  # positions along the lane scale by it
        offset, _ = polygonOffsetAndDistanceToPoint((x, y), lane_shape)
        pos = min(max(offset * factor, STOP_MARGINS[0]), lane.length - STOP_MARGINS[1])
        at = positionAtShapeOffset(lane_shape, pos / factor)
        nearest = min(found)
        note = "" if nearest[1] == e else _why([nearest], part, model, used, labels)
        used[eid] = i
        stops.append(RoadStop(eid, float(pos), lane_index))
        snaps.append(PoiSnap(labels[i], float(math.dist((x, y), at)), note))
    if problems:
        raise InputError(problems)
    return stops, snaps


def _near_boxes(boxes: np.ndarray, coords: list[tuple[float, float]], radius: float) -> list[np.ndarray]:
    """For each point, the rows of the boxes less than ``radius`` from it (a few dozen points at a time)."""
    out: list[np.ndarray] = []
    xy = np.asarray(coords, dtype=float).reshape(-1, 2)
    for start in range(0, len(xy), 64):
        x, y = xy[start : start + 64, :1], xy[start : start + 64, 1:]
        gx = np.maximum(np.maximum(boxes[None, :, 0] - x, x - boxes[None, :, 2]), 0.0)
        gy = np.maximum(np.maximum(boxes[None, :, 1] - y, y - boxes[None, :, 3]), 0.0)
        within = gx * gx + gy * gy < radius * radius
        out += [np.flatnonzero(row) for row in within]
    return out


def _why(
    found: list[tuple[float, int]],
    part: np.ndarray,
    model: RoadModel,
    used: dict[str, int] | None = None,
    labels: list[str] | None = None,
) -> str:
    """Why the nearest of ``found`` holds no stop: ``"the nearest road, X, 3 m away, is outside …"``."""
    d, e = min(found)
    road = model.ids[e]
    if not part[e]:
        reason = "is outside the largest strongly connected part, or the class may not use it"
    elif model.length[e] <= MIN_STOP_ROAD:
        reason = f"is shorter than {MIN_STOP_ROAD:.0f} m"
    elif used is not None and labels is not None and road in used:
        reason = f"holds the stop of {labels[used[road]]}"
    else:
        reason = "holds another POI's stop"
    return f"the nearest road, {road}, {d:.0f} m away, {reason}"


def spread_pois(
    model: RoadModel, usable: np.ndarray, count: int, seed: int
) -> tuple[list[str], list[tuple[float, float]]]:
    """``count`` POIs spread evenly over the usable roads: k-means centres moved onto distinct roads.

    Points are sampled along every usable road (every :data:`SPREAD_SPACING` metres, sparser on a
    large network so that there are about :data:`SPREAD_SAMPLES` per POI, and at least one per
    road) and clustered by k-means: k-means++ from the seed, then Lloyd's iterations with each
    point's nearest centre from a k-d tree. Each centre becomes the nearest sampled point on a road
    no other POI holds. The work grows with the points times the POIs at most, never with the
    square of the network.

    Raises:
        InputError: If the network has fewer usable roads than ``count``.
    """
    from scipy.spatial import cKDTree

    rows = np.flatnonzero(usable)
    if len(rows) < count:
        raise InputError(
            [
                Problem(
                    str(model.file),
                    "graph.pois",
                    f"{count} POIs need as many roads; the network has {len(rows)}",
                )
            ]
        )
    pts, own = _sample_along(model, rows, count)
    rng = np.random.default_rng(np.random.SeedSequence([seed, count]))
    centres = _kmeans(pts, count, rng)
    tree = cKDTree(pts)
    taken: set[int] = set()
    chosen: list[tuple[float, float]] = []
    for centre in centres[np.lexsort((centres[:, 1], centres[:, 0]))]:
        k = 8
        while True:  # the nearest sampled point whose road is free (more neighbours if all are taken)
            _, near = tree.query(centre, k=min(k, len(pts)))
            free = [int(j) for j in np.atleast_1d(near) if int(own[j]) not in taken]
            if free or k >= len(pts):
                break
            k *= 4
        j = free[0]
        taken.add(int(own[j]))
        chosen.append((float(pts[j, 0]), float(pts[j, 1])))
    return [f"poi{i}" for i in range(count)], chosen


def _sample_along(model: RoadModel, rows: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Points along each road of ``rows`` (its lane 0), and the road of each: about SPREAD_SAMPLES per POI.

    A road gets a point every ``spacing`` metres from half a spacing in, or one at its middle if
    it is shorter than one and a half spacings; all roads' shapes are walked at once.
    """
    lanes = model.lane_points
    lane = lanes.first[rows]
    sizes = lanes.count[lane]
    # the shape points of every road's lane 0, road after road: row k of lane l is start[l] + k
    take = np.repeat(lanes.start[lane], sizes) + (
        np.arange(int(sizes.sum())) - np.repeat(np.cumsum(sizes) - sizes, sizes)
    )
    x, y, r = lanes.xy[take, 0], lanes.xy[take, 1], np.repeat(rows, sizes)
    same = r[1:] == r[:-1]  # segments join consecutive points of one road
    seg = np.where(same, np.hypot(np.diff(x), np.diff(y)), 0.0)
    along = np.concatenate([[0.0], np.cumsum(seg)])  # distance along the concatenated shapes
    first = np.flatnonzero(np.concatenate([[True], ~same]))  # each road's first point
    last = np.concatenate([first[1:], [len(x)]]) - 1
    start, total = along[first], along[last] - along[first]
    spacing = max(SPREAD_SPACING, float(total.sum()) / (SPREAD_SAMPLES * count))
    many = total > 1.5 * spacing
    per_road = np.where(many, np.floor((total - spacing / 2) / spacing).astype(np.int64) + 1, 1)
    # sample k of a road lies k spacings (from half a spacing in) along it, or at its middle
    owner = np.repeat(np.arange(len(first)), per_road)
    k = np.arange(len(owner)) - np.repeat(np.cumsum(per_road) - per_road, per_road)
    offset = np.where(many[owner], spacing / 2 + k * spacing, total[owner] / 2)
    at = start[owner] + offset
    # the segment of each point: the last shape point at or before it, within its own road
    j = np.clip(
        np.searchsorted(along, at, side="right") - 1, first[owner], np.maximum(last[owner] - 1, first[owner])
    )
    length = np.where(seg[np.minimum(j, len(seg) - 1)] > 0, seg[np.minimum(j, len(seg) - 1)], 1.0)
    t = np.clip((at - along[j]) / length, 0.0, 1.0) if len(seg) else np.zeros(len(j))
    nxt = np.minimum(j + 1, last[owner])
    pts = np.stack([x[j] + t * (x[nxt] - x[j]), y[j] + t * (y[nxt] - y[j])], axis=1)
    return pts, rows[owner]


def _kmeans(points: np.ndarray, k: int, rng: np.random.Generator, iterations: int = 20) -> np.ndarray:
    """k-means++ centres of ``points`` refined by Lloyd's iterations (an empty cluster keeps its centre)."""
    from scipy.spatial import cKDTree

    px, py = np.ascontiguousarray(points[:, 0]), np.ascontiguousarray(points[:, 1])
    centres = np.empty((k, 2))
    centres[0] = points[rng.integers(len(points))]
    nearest = (px - centres[0, 0]) ** 2 + (py - centres[0, 1]) ** 2
    dx, dy = np.empty_like(px), np.empty_like(py)
    for i in range(1, k):  # each next centre drawn in proportion to the squared distance to the nearest
        cumulative = np.cumsum(nearest)
        total = cumulative[-1]
        j = int(np.searchsorted(cumulative, rng.uniform() * total)) if total > 0 else 0
        centres[i] = points[min(j, len(points) - 1)]
        np.subtract(px, centres[i, 0], out=dx)
        np.subtract(py, centres[i, 1], out=dy)
        dx *= dx
        dy *= dy
        dx += dy
        np.minimum(nearest, dx, out=nearest)
    for _ in range(iterations):
        _, label = cKDTree(centres).query(points)
        counts = np.bincount(label, minlength=k)
        moved = centres.copy()
        filled = counts > 0
        for axis in (0, 1):
            moved[filled, axis] = (
                np.bincount(label, weights=points[:, axis], minlength=k)[filled] / counts[filled]
            )
        if np.allclose(moved, centres):
            break
        centres = moved
    return centres


def _shortest_paths(
    model: RoadModel,
    vclass: str,
    stop_edges: list[int],
    pairs: list[tuple[int, int]],
    reach: dict[int, float] | None = None,
) -> list[list[int] | None]:
    """The shortest road path (by length) of every pair of POIs, as sumolib finds it.

    One Dijkstra per distinct origin, which stops at ``ROUTE_REACH`` times the straight-line
    distance from the origin to its farthest target (plus ``ROUTE_SLACK``) and searches again
    without a bound if a target lies beyond it; each path is then walked back from its target,
    taking at every road the predecessor sumolib's search settles first among those on a
    shortest path (the lowest distance, then the lowest road id), so ties go the same way. A
    bounded search gives every road within its bound the exact distance, and a path's roads are
    all within it.

    Args:
        model: The road network.
        vclass: The patrol's vehicle class.
        stop_edges: The road of each POI's stop.
        pairs: The ``(origin POI, target POI)`` pairs to route.
        reach: Per origin POI, the straight-line distance to its farthest target (m); without
            it, every search covers the whole network.
    """
    from scipy.sparse.csgraph import dijkstra

    graph = model.successors(vclass)
    targets: dict[int, list[int]] = {}
    for a, b in pairs:
        targets.setdefault(a, []).append(b)
    dist: dict[int, np.ndarray] = {}
    for a, ends in targets.items():
        src = stop_edges[a]
        if src in dist:
            continue
        bound = ROUTE_REACH * reach[a] + ROUTE_SLACK if reach is not None else np.inf
        d = dijkstra(graph, directed=True, indices=src, limit=bound)
        if bound < np.inf and not all(math.isfinite(d[stop_edges[b]]) for b in ends):
            d = dijkstra(graph, directed=True, indices=src)
        dist[src] = d
    incoming = graph.tocsc()
    ids, length = model.ids, model.length
    preds: dict[int, list[int]] = {}
    out: list[list[int] | None] = []
    for a, b in pairs:
        src, dst = stop_edges[a], stop_edges[b]
        d = dist[src]
        if not math.isfinite(d[dst]):
            out.append(None)
            continue
        path = [dst]
        node = dst
        while node != src:
            if node not in preds:
                preds[node] = incoming.indices[incoming.indptr[node] : incoming.indptr[node + 1]].tolist()
            target = d[node]
            best = min(
                (p for p in preds[node] if d[p] + length[node] == target),
                key=lambda p: (d[p], ids[p]),
            )
            path.append(best)
            node = best
        out.append(path[::-1])
    return out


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
