"""A SUMO network's roads as flat tables: what snapping POIs and routing patrol edges need.

sumolib builds a Python object for every lane and connection of a network, which takes seconds on
a city. This reader keeps the normal edges, their lanes (speed, length, permissions, shape), the
connections between normal edges and the network's projection, read in one pass of the C XML
parser. Its definitions are sumolib's, so that snapping and routing give what sumolib would: an
edge's length is its first lane's and its speed its last lane's (``Edge.getLength``,
``Edge.getSpeed``); an edge's shape is its middle lane's (or the mean of its lanes') with the
junctions added (``Edge.getShape(True)``); a connection is usable by a vehicle class when both
lanes and the connection allow it (``Edge.getAllowedOutgoing``).
"""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import IO, Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.errors import InputError, Problem

#: SUMO's vehicle classes (sumolib's list, deprecated names included); "all" in a permission means these.
VEHICLE_CLASSES = frozenset(
    [
        "public_emergency",
        "public_authority",
        "public_army",
        "public_transport",
        "transport",
        "lightrail",
        "cityrail",
        "rail_slow",
        "rail_fast",
        "private",
        "emergency",
        "authority",
        "army",
        "vip",
        "passenger",
        "hov",
        "taxi",
        "bus",
        "coach",
        "delivery",
        "truck",
        "trailer",
        "tram",
        "rail_urban",
        "rail",
        "rail_electric",
        "motorcycle",
        "moped",
        "bicycle",
        "pedestrian",
        "evehicle",
        "ship",
        "container",
        "cable_car",
        "subway",
        "aircraft",
        "wheelchair",
        "scooter",
        "drone",
        "custom1",
        "custom2",
    ]
)

Point3 = tuple[float, float, float]


def permissions(allow: str | None, disallow: str | None) -> frozenset[str]:
    """The vehicle classes a lane or connection admits, from its ``allow``/``disallow`` attributes."""
    if allow is None and disallow is None:
        return VEHICLE_CLASSES
    if disallow is None:
        assert allow is not None
        return VEHICLE_CLASSES if allow == "all" else frozenset(allow.split())
    if disallow == "all":
        return frozenset()
    return VEHICLE_CLASSES - frozenset(disallow.split())


def _shape(text: str) -> tuple[Point3, ...]:
    """A SUMO shape attribute (``"x,y x,y"`` or with z) as 3-D points."""
    out = []
    for point in text.split():
        p = [float(c) for c in point.split(",")]
        out.append((p[0], p[1], p[2] if len(p) > 2 else 0.0))
    return tuple(out)


@dataclass(frozen=True)
class Lane:
    """One lane of a road.

    Attributes:
        speed: Speed limit (m/s).
        length: Length (m).
        allowed: The vehicle classes that may use it.
        shape: Its centre line, 3-D points.
    """

    speed: float
    length: float
    allowed: frozenset[str]
    shape: tuple[Point3, ...]


@dataclass(frozen=True)
class Connection:
    """A lane-to-lane link between two normal roads.

    Attributes:
        from_edge: Row of the road it leaves.
        to_edge: Row of the road it enters.
        from_lane: Lane index it leaves from.
        to_lane: Lane index it enters.
        allowed: The classes the connection itself admits.
    """

    from_edge: int
    to_edge: int
    from_lane: int
    to_lane: int
    allowed: frozenset[str]


@dataclass(frozen=True, eq=False)
class RoadModel:
    """The normal roads of a SUMO network, in file order, with their lanes and connections.

    Attributes:
        file: The network file.
        ids: Road ids.
        from_node: The junction each road leaves.
        to_node: The junction each road enters.
        lanes: Each road's lanes, lane 0 first (the rightmost).
        connections: Links between normal roads (pedestrian crossings and internal lanes are left out).
        nodes: Junction positions (3-D).
        net_offset: What the network adds to projected coordinates.
        boundary: ``(xmin, ymin, xmax, ymax)`` of the network (its ``convBoundary``).
        projection: The proj string of a geo-referenced network ("!" or empty if it has none).
    """

    file: Path
    ids: tuple[str, ...]
    from_node: tuple[str, ...]
    to_node: tuple[str, ...]
    lanes: tuple[tuple[Lane, ...], ...]
    connections: tuple[Connection, ...]
    nodes: dict[str, Point3]
    net_offset: tuple[float, float] = (0.0, 0.0)
    boundary: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    projection: str = ""
    _successors: dict[str, Any] = field(default_factory=dict, init=False, repr=False)

    @cached_property
    def index(self) -> dict[str, int]:
        """Row of each road id."""
        return {e: i for i, e in enumerate(self.ids)}

    @cached_property
    def length(self) -> NDArray[np.float64]:
        """Each road's length (its first lane's, as sumolib's ``Edge.getLength``)."""
        return np.array([lanes[0].length for lanes in self.lanes])

    @cached_property
    def speed(self) -> NDArray[np.float64]:
        """Each road's speed limit (its last lane's, as sumolib's ``Edge.getSpeed``)."""
        return np.array([lanes[-1].speed for lanes in self.lanes])

    def allows(self, vclass: str) -> NDArray[np.bool_]:
        """Which roads have a lane that ``vclass`` may use."""
        return np.array([any(vclass in lane.allowed for lane in lanes) for lanes in self.lanes], dtype=bool)

    def lane_for(self, edge: int, vclass: str) -> int | None:
        """The rightmost lane of ``edge`` that ``vclass`` may use (``None`` if none may)."""
        return next((k for k, lane in enumerate(self.lanes[edge]) if vclass in lane.allowed), None)

    def successors(self, vclass: str) -> Any:
        """The road graph for ``vclass``: a sparse matrix with ``[a, b]`` = length of b where a leads to b.

        An arc exists where some connection from a to b is usable by the class (both lanes and the
        connection allow it).
        """
        made = self._successors.get(vclass)
        if made is None:
            from scipy.sparse import csr_matrix

            pairs = {
                (c.from_edge, c.to_edge)
                for c in self.connections
                if vclass in c.allowed
                and vclass in self.lanes[c.from_edge][c.from_lane].allowed
                and vclass in self.lanes[c.to_edge][c.to_lane].allowed
            }
            rows, cols = (
                (np.array(x, dtype=np.int64) for x in zip(*sorted(pairs), strict=True))
                if pairs
                else (
                    np.zeros(0, dtype=np.int64),
                    np.zeros(0, dtype=np.int64),
                )
            )
            n = len(self.ids)
            made = self._successors[vclass] = csr_matrix((self.length[cols], (rows, cols)), shape=(n, n))
        return made

    def largest_part(self, vclass: str) -> NDArray[np.bool_]:
        """The roads in the largest strongly connected part of the road graph for ``vclass``.

        Every road of it can be reached from every other (the part a patrol can drive for ever);
        ties between parts of the same size go to the one holding the lowest road row.
        """
        from scipy.sparse.csgraph import connected_components

        usable = self.allows(vclass)
        if not usable.any():
            return usable
        _, labels = connected_components(self.successors(vclass), directed=True, connection="strong")
        sizes = np.bincount(labels[usable], minlength=labels.max() + 1)
        best = int(np.argmax(sizes))  # the first of equal sizes: the part of the lowest label
        part: NDArray[np.bool_] = (labels == best) & usable
        return part

    def edge_shape(self, edge: int, junctions: bool = True) -> list[tuple[float, float]]:
        """The road's 2-D shape, with its junctions added, as sumolib's ``Edge.getShape(junctions)``."""
        lanes = self.lanes[edge]
        if len(lanes) % 2 == 1:
            shape3 = list(lanes[len(lanes) // 2].shape)
        else:
            k = min(len(lane.shape) for lane in lanes)
            n = float(len(lanes))
            shape3 = []
            for i in range(k):
                x = y = z = 0.0
                for lane in lanes:
                    x += lane.shape[i][0]
                    y += lane.shape[i][1]
                    z += lane.shape[i][2]
                shape3.append((x / n, y / n, z / n))
        start, end = self.nodes[self.from_node[edge]], self.nodes[self.to_node[edge]]
        if not junctions:
            return [(x, y) for x, y, _ in shape3]
        if start != shape3[0]:
            shape3 = [start, *shape3]
        if end != shape3[-1]:
            shape3.append(end)
        return [(x, y) for x, y, _ in shape3]

    @cached_property
    def boxes(self) -> NDArray[np.float64]:
        """Per road, ``(xmin, ymin, xmax, ymax)`` around every lane and both junctions (for a first cut)."""
        out = np.empty((len(self.ids), 4))
        for i, lanes in enumerate(self.lanes):
            pts = [p for lane in lanes for p in lane.shape]
            pts += [self.nodes[self.from_node[i]], self.nodes[self.to_node[i]]]
            xs, ys = [p[0] for p in pts], [p[1] for p in pts]
            out[i] = (min(xs), min(ys), max(xs), max(ys))
        return out

    @property
    def geo(self) -> bool:
        """Whether the network is geo-referenced (lon/lat can be converted to it)."""
        return bool(self.projection) and self.projection != "!"

    def lonlat_to_xy(self) -> Callable[[float, float], tuple[float, float]]:
        """A function from (lon, lat) to network coordinates (as sumolib's ``convertLonLat2XY``).

        Raises:
            InputError: If the network has no projection.
        """
        if not self.geo:
            raise InputError(
                [Problem(str(self.file), "location", "the network is not geo-referenced: give POIs as x,y")]
            )
        import pyproj

        proj = pyproj.Proj(projparams=self.projection)
        dx, dy = self.net_offset

        def convert(lon: float, lat: float) -> tuple[float, float]:
            x, y = proj(lon, lat)
            return float(x) + dx, float(y) + dy

        return convert


def open_xml(path: Path) -> IO[bytes]:
    """A SUMO XML file's bytes, gunzipped if it is gzip-compressed (SUMO reads both)."""
    fh: IO[bytes] = open(path, "rb")  # noqa: SIM115 (handed to the parser, closed by the caller)
    magic = fh.read(2)
    fh.seek(0)
    if magic == b"\x1f\x8b":
        fh.close()
        return gzip.open(path, "rb")  # type: ignore[return-value]  # a binary file object as well
    return fh


def read_road_model(path: Path) -> RoadModel:
    """Read the normal roads of a SUMO ``.net.xml`` (or ``.net.xml.gz``).

    Raises:
        InputError: If the file is not a SUMO network.
    """
    ids: list[str] = []
    from_node: list[str] = []
    to_node: list[str] = []
    lanes: list[tuple[Lane, ...]] = []
    raw_connections: list[tuple[str, str, int, int, frozenset[str]]] = []
    nodes: dict[str, Point3] = {}
    location: dict[str, str] = {}
    perms: dict[tuple[str | None, str | None], frozenset[str]] = {}
    seen_net = False
    try:
        with open_xml(path) as fh:
            # end events only (half the events of start and end); an edge's lanes are still its
            # children when the edge ends
            for _, el in ET.iterparse(fh):
                tag = el.tag
                if tag == "edge":
                    a = el.attrib
                    if a.get("function") in (None, ""):
                        lane_list = []
                        for lane in el.iter("lane"):
                            la = lane.attrib
                            key = (la.get("allow"), la.get("disallow"))
                            allowed = perms.get(key)
                            if allowed is None:
                                allowed = perms[key] = permissions(*key)
                            lane_list.append(
                                Lane(
                                    float(la["speed"]),
                                    float(la["length"]),
                                    allowed,
                                    _shape(la.get("shape", "")),
                                )
                            )
                        ids.append(a["id"])
                        from_node.append(a["from"])
                        to_node.append(a["to"])
                        lanes.append(tuple(lane_list))
                    el.clear()
                elif tag == "connection":
                    a = el.attrib
                    if not a["from"].startswith(":") and not a["to"].startswith(":"):
                        key = (a.get("allow"), a.get("disallow"))
                        allowed = perms.get(key)
                        if allowed is None:
                            allowed = perms[key] = permissions(*key)
                        raw_connections.append(
                            (a["from"], a["to"], int(a["fromLane"]), int(a["toLane"]), allowed)
                        )
                    el.clear()
                elif tag == "junction":
                    a = el.attrib
                    if not a["id"].startswith(":"):
                        nodes[a["id"]] = (float(a["x"]), float(a["y"]), float(a.get("z", 0.0)))
                    el.clear()
                elif tag == "location":
                    location = dict(el.attrib)
                elif tag == "net":
                    seen_net = True
                elif tag in ("tlLogic", "request", "roundabout", "type"):
                    el.clear()
    except (ET.ParseError, KeyError, ValueError, EOFError, OSError) as exc:
        if isinstance(exc, FileNotFoundError | PermissionError | IsADirectoryError):
            raise
        raise InputError([Problem(str(path), "", f"not a SUMO network: {exc}")]) from None
    if not seen_net or not ids:
        raise InputError([Problem(str(path), "", "not a SUMO network (no <net> with roads)")])
    index = {e: i for i, e in enumerate(ids)}
    connections = tuple(
        Connection(index[f], index[t], fl, tl, allowed)
        for f, t, fl, tl, allowed in raw_connections
        if f in index and t in index and fl < len(lanes[index[f]]) and tl < len(lanes[index[t]])
    )
    offset = tuple(float(v) for v in location.get("netOffset", "0,0").split(","))
    box = tuple(float(v) for v in location.get("convBoundary", "0,0,0,0").split(","))
    return RoadModel(
        path,
        tuple(ids),
        tuple(from_node),
        tuple(to_node),
        tuple(lanes),
        connections,
        nodes,
        (offset[0], offset[1]),
        (box[0], box[1], box[2], box[3]),
        location.get("projParameter", ""),
    )


__all__ = ["VEHICLE_CLASSES", "Connection", "Lane", "RoadModel", "open_xml", "permissions", "read_road_model"]
