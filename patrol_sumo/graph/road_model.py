"""A SUMO network's roads as flat tables: what snapping POIs and routing patrol edges need.

sumolib builds a Python object for every lane and connection of a network, which takes seconds on
a city. This reader keeps the normal edges, their lanes (speed, length, permissions, shape), the
connections between normal edges and the network's projection, read in one pass over its text.
Its definitions are sumolib's, so that snapping and routing give what sumolib would: an
edge's length is its first lane's and its speed its last lane's (``Edge.getLength``,
``Edge.getSpeed``); an edge's shape is its middle lane's (or the mean of its lanes') with the
junctions added (``Edge.getShape(True)``); a connection is usable by a vehicle class when both
lanes and the connection allow it (``Edge.getAllowedOutgoing``).
"""

from __future__ import annotations

import gzip
import html
import re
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
    if not text:
        return ()
    points = text.split()
    dims = points[0].count(",") + 1
    numbers = [float(c) for c in text.replace(",", " ").split()]
    if dims in (2, 3) and len(numbers) == dims * len(points):  # every point alike (SUMO writes them so)
        if dims == 3:
            return tuple(zip(numbers[0::3], numbers[1::3], numbers[2::3], strict=True))
        return tuple((x, y, 0.0) for x, y in zip(numbers[0::2], numbers[1::2], strict=True))
    out = []
    for point in points:
        p = [float(c) for c in point.split(",")]
        out.append((p[0], p[1], p[2] if len(p) > 2 else 0.0))
    return tuple(out)


class Lane:
    """One lane of a road.

    Attributes:
        speed: Speed limit (m/s).
        length: Length (m).
        allowed: The vehicle classes that may use it.
        shape: Its centre line, 3-D points (read from the network's text when first asked for).
    """

    __slots__ = ("_shape", "_text", "allowed", "length", "speed")

    def __init__(self, speed: float, length: float, allowed: frozenset[str], shape: str | tuple[Point3, ...]):
        self.speed, self.length, self.allowed = speed, length, allowed
        self._text = shape if isinstance(shape, str) else ""
        self._shape: tuple[Point3, ...] | None = None if isinstance(shape, str) else shape

    @property
    def shape(self) -> tuple[Point3, ...]:  # noqa: D102
        if self._shape is None:
            self._shape = _shape(self._text)
        return self._shape

    def shape_text(self) -> str:
        """The shape as the network writes it (``"x,y x,y"``)."""
        if self._text or self._shape is None:
            return self._text
        return " ".join(f"{x!r},{y!r},{z!r}" for x, y, z in self._shape)


@dataclass(frozen=True)
class LanePoints:
    """Every lane's shape in one table: the points of lane ``k`` are ``xy[start[k]:start[k] + count[k]]``.

    Attributes:
        xy: The points, ``(n, 2)``, lane after lane, in road order (a road's lanes from lane 0).
        start: Each lane's first row.
        count: Each lane's number of points.
        road: Each lane's road row.
        first: Each road's first lane (its lane 0), by road row.
    """

    xy: NDArray[np.float64]
    start: NDArray[np.int64]
    count: NDArray[np.int64]
    road: NDArray[np.int64]
    first: NDArray[np.int64]

    @classmethod
    def of(cls, lanes: tuple[tuple[Lane, ...], ...]) -> LanePoints:
        """The table of ``lanes``' shapes, their texts parsed by numpy in one go."""
        flat = [lane for road in lanes for lane in road]
        texts = [lane.shape_text() for lane in flat]
        points = np.array([t.count(" ") + 1 if t else 0 for t in texts], dtype=np.int64)
        commas = np.array([t.count(",") for t in texts], dtype=np.int64)
        dims = np.where(points > 0, commas // np.maximum(points, 1) + 1, 2)
        regular = (commas == (dims - 1) * points) & ((dims == 2) | (dims == 3))
        for k in np.flatnonzero(~regular):  # points of mixed dimensions: one lane at a time
            parsed = _shape(texts[k])
            texts[k] = " ".join(f"{x!r},{y!r}" for x, y, _ in parsed)
            points[k], dims[k] = len(parsed), 2
        numbers = np.array(" ".join(texts).replace(",", " ").split(), dtype=float)
        first_number = np.concatenate([[0], np.cumsum(points * dims)[:-1]])
        lane = np.repeat(np.arange(len(flat)), points)
        start = np.concatenate([[0], np.cumsum(points)[:-1]])
        index = first_number[lane] + dims[lane] * (np.arange(len(lane)) - start[lane])
        xy = np.stack([numbers[index], numbers[index + 1]], axis=1) if len(lane) else np.zeros((0, 2))
        sizes = np.array([len(road) for road in lanes], dtype=np.int64)
        road = np.repeat(np.arange(len(lanes)), sizes)
        return cls(xy, start.astype(np.int64), points, road, np.concatenate([[0], np.cumsum(sizes)[:-1]]))


@dataclass(frozen=True)
class Connections:
    """The lane-to-lane links between normal roads, one entry each, as arrays.

    Attributes:
        from_edge: Row of the road each leaves.
        to_edge: Row of the road each enters.
        from_lane: Lane index each leaves from.
        to_lane: Lane index each enters.
        allowed: The classes each link itself admits.
    """

    from_edge: NDArray[np.int64]
    to_edge: NDArray[np.int64]
    from_lane: NDArray[np.int64]
    to_lane: NDArray[np.int64]
    allowed: tuple[frozenset[str], ...]

    def __len__(self) -> int:
        return len(self.from_edge)


@dataclass(frozen=True, eq=False)
class RoadModel:
    """The normal roads of a SUMO network, in file order, with their lanes and connections.

    Attributes:
        file: The network file.
        ids: Road ids.
        from_node: The junction each road leaves.
        to_node: The junction each road enters.
        lanes: Each road's lanes, lane 0 first (the rightmost).
        connections: The links between normal roads (pedestrian crossings and internal lanes left out).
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
    connections: Connections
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

            c = self.connections
            starts = np.cumsum([0] + [len(lanes) for lanes in self.lanes])  # each road's first lane
            admits: dict[frozenset[str], bool] = {}  # a network has a few distinct permission sets

            def admitted(allowed: frozenset[str]) -> bool:
                known = admits.get(allowed)
                if known is None:
                    known = admits[allowed] = vclass in allowed
                return known

            lane_ok = np.array([admitted(lane.allowed) for lanes in self.lanes for lane in lanes], dtype=bool)
            usable = (
                np.array([admitted(a) for a in c.allowed], dtype=bool)
                & lane_ok[starts[c.from_edge] + c.from_lane]
                & lane_ok[starts[c.to_edge] + c.to_lane]
            )
            n = len(self.ids)
            links = np.unique(c.from_edge[usable] * n + c.to_edge[usable])  # each pair once, as one number
            rows, cols = links // n, links % n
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
            shapes = [lane.shape for lane in lanes]
            k = min(len(shape) for shape in shapes)
            n = float(len(lanes))
            shape3 = []
            for i in range(k):
                x = y = z = 0.0
                for shape in shapes:
                    x += shape[i][0]
                    y += shape[i][1]
                    z += shape[i][2]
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
    def lane_points(self) -> LanePoints:
        """Every lane's shape as one table of 2-D points (read from the network's text at once)."""
        return LanePoints.of(self.lanes)

    @cached_property
    def boxes(self) -> NDArray[np.float64]:
        """Per road, ``(xmin, ymin, xmax, ymax)`` around every lane and both junctions (for a first cut)."""
        pts = self.lane_points
        ends = np.array([self.nodes[n][:2] for n in (*self.from_node, *self.to_node)]).reshape(2, -1, 2)
        out = np.concatenate([ends.min(axis=0), ends.max(axis=0)], axis=1)
        shaped = np.flatnonzero(pts.count > 0)  # lanes with a shape, each a run of points
        if len(shaped):
            road = pts.road[shaped]
            for axis, (lo, hi) in enumerate(((0, 2), (1, 3))):
                values = pts.xy[:, axis]
                np.minimum.at(out[:, lo], road, np.minimum.reduceat(values, pts.start[shaped]))
                np.maximum.at(out[:, hi], road, np.maximum.reduceat(values, pts.start[shaped]))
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
    reader = _NetReader()
    try:
        with open_xml(path) as fh:
            reader.read(_decoded(fh.read()))
    except (KeyError, ValueError, IndexError, EOFError, OSError, UnicodeDecodeError) as exc:
        if isinstance(exc, FileNotFoundError | PermissionError | IsADirectoryError):
            raise
        raise InputError([Problem(str(path), "", f"not a SUMO network: {exc}")]) from None
    ids, lanes = reader.ids, reader.lanes
    if not reader.seen_net or not ids:
        raise InputError([Problem(str(path), "", "not a SUMO network (no <net> with roads)")])
    if not reader.closed:
        raise InputError(
            [Problem(str(path), "", "not a whole SUMO network: it ends before </net> (cut short?)")]
        )
    index = {e: i for i, e in enumerate(ids)}
    # the links between normal roads of the network (one naming a road or a lane it lacks is left out)
    raw = reader.connections
    frm, to = (np.array([index.get(e, -1) for e in column], dtype=np.int64) for column in raw[:2])
    frm_lane, to_lane = (np.array(column, dtype=np.int64) for column in raw[2:4])
    sizes = np.array([len(road) for road in lanes], dtype=np.int64)
    known = (frm >= 0) & (to >= 0)
    known[known] &= (frm_lane[known] < sizes[frm[known]]) & (to_lane[known] < sizes[to[known]])
    kept = np.flatnonzero(known)
    connections = Connections(
        frm[kept], to[kept], frm_lane[kept], to_lane[kept], tuple(raw[4][k] for k in kept)
    )
    location = reader.location
    offset = tuple(float(v) for v in location.get("netOffset", "0,0").split(","))
    box = tuple(float(v) for v in location.get("convBoundary", "0,0,0,0").split(","))
    return RoadModel(
        path,
        tuple(ids),
        tuple(reader.from_node),
        tuple(reader.to_node),
        tuple(tuple(ls) for ls in lanes),
        connections,
        reader.nodes,
        (offset[0], offset[1]),
        (box[0], box[1], box[2], box[3]),
        location.get("projParameter", ""),
    )


def _decoded(data: bytes) -> str:
    """A network's text, in the encoding its XML declaration names (UTF-8 unless it says otherwise)."""
    declared = re.match(rb"\s*<\?xml[^>]*encoding\s*=\s*[\"']([\w.:-]+)[\"']", data[:200])
    return data.decode(declared.group(1).decode("ascii") if declared else "utf-8")


#: The start tags a network's roads are read from, but junction-internal ones (whose first
#: attribute, as netconvert writes it, is an id or an origin starting with ":"), and one attribute.
_TAG = re.compile(
    r"""<(lane|connection|edge|junction|location|net)(?=[\s/>])(?!\s+(?:id|from)=["']:)([^>]*)>"""
)
_ATTR = re.compile(r"""([^\s=/]+)\s*=\s*(?:"([^"]*)"|'([^']*)')""")
_ATTR_DOUBLE = re.compile(r'([^\s=/]+)\s*=\s*"([^"]*)"')  # netconvert quotes every value so
#: A connection's first four attributes as netconvert writes them.
_LINK = re.compile(r'\s*from="([^"]*)"\s+to="([^"]*)"\s+fromLane="(\d+)"\s+toLane="(\d+)"')
#: A lane's attributes as netconvert writes them: its permission (one of the two, or neither), speed,
#: length, then what a reader of roads needs not (width, acceleration, …) up to its shape.
_LANE = re.compile(
    r'\s*id="[^"]*"\s+index="\d+"(?:\s+(allow|disallow)="([^"]*)")?\s+speed="([^"]*)"\s+length="([^"]*)"'
    r'(?:\s+(?:width|endOffset|acceleration|friction|type)="[^"]*")*\s+shape="([^"]*)"'
)
#: A road's first three attributes as netconvert writes them.
_ROAD = re.compile(r'\s*id="([^"]*)"\s+from="([^"]*)"\s+to="([^"]*)"')
#: What the start tags may not be read inside of: comments and character data (opening, closing).
_SKIPPED = (("<!--", "-->"), ("<![CDATA[", "]]>"))


def _attributes(body: str) -> dict[str, str]:
    """A start tag's attributes, entities resolved (``&amp;`` and the like)."""
    if "'" in body:
        found = {name: a if a or not b else b for name, a, b in _ATTR.findall(body)}
    else:
        found = dict(_ATTR_DOUBLE.findall(body))
    if "&" in body:
        found = {k: html.unescape(v) for k, v in found.items()}
    return found


class _NetReader:
    """One pass over a network's text: its normal roads, their lanes, connections and junctions.

    A network is tens of megabytes of XML, mostly junction-internal lanes, their connections and
    junction logic; a regular expression finds the start tags the roads need, outside comments
    and character data, passing over the internal ones (their id, or a connection's origin,
    starts with ``:``) without a Python step, at about twice the speed of a full XML parser. A
    lane belongs to the road whose start tag came last (a network nests lanes in their road;
    the internal roads' lanes are passed over with them), and a lane's shape stays text until
    it is asked for.
    """

    def __init__(self) -> None:
        self.ids: list[str] = []
        self.from_node: list[str] = []
        self.to_node: list[str] = []
        self.lanes: list[list[Lane]] = []
        #: The links between roads read: their origin, destination, lanes and permissions, by column.
        self.connections: tuple[list[str], list[str], list[int], list[int], list[frozenset[str]]] = (
            [],
            [],
            [],
            [],
            [],
        )
        self.nodes: dict[str, Point3] = {}
        self.location: dict[str, str] = {}
        self.seen_net = False
        self.closed = False  # the text goes on to </net>
        self._perms: dict[tuple[str | None, str | None], frozenset[str]] = {}
        self._in_road = False  # the last road begun is a normal one: the lanes that follow are its own

    def read(self, text: str) -> None:
        pos = 0
        ahead = {opening: text.find(opening) for opening, _ in _SKIPPED}  # the next of each kind
        while pos < len(text):
            for opening, _ in _SKIPPED:
                if 0 <= ahead[opening] < pos:  # inside what was just passed over: look further on
                    ahead[opening] = text.find(opening, pos)
            found = [(at, opening, closing) for opening, closing in _SKIPPED if (at := ahead[opening]) >= 0]
            if not found:
                self._scan(text, pos, len(text))
                break
            at, opening, closing = min(found)
            self._scan(text, pos, at)
            after = text.find(closing, at + len(opening))
            if after < 0:
                raise ValueError("a comment or character data section is not closed")
            pos = after + len(closing)
            ahead[opening] = text.find(opening, pos)
        self.closed = text.rfind("</net>") > 0

    def _allowed(self, a: dict[str, str]) -> frozenset[str]:
        return self._allowed_by((a.get("allow"), a.get("disallow")))

    def _allowed_by(self, key: tuple[str | None, str | None]) -> frozenset[str]:
        allowed = self._perms.get(key)
        if allowed is None:
            allowed = self._perms[key] = permissions(*key)
        return allowed

    def _scan(self, text: str, start: int, end: int) -> None:
        in_road = self._in_road
        lanes = self.lanes
        link_from, link_to, link_from_lane, link_to_lane, link_allowed = self.connections
        for m in _TAG.finditer(text, start, end):
            tag, body = m.groups()
            if tag == "lane":
                if in_road:
                    plain = _LANE.match(body) if "&" not in body else None  # netconvert's order: no dict
                    if plain is not None:
                        which, allowing, speed, length, shape = plain.groups()
                        allowed = self._allowed_by((allowing, None) if which == "allow" else (None, allowing))
                    else:
                        a = _attributes(body)
                        speed, length, shape, allowed = (
                            a["speed"],
                            a["length"],
                            a.get("shape", ""),
                            self._allowed(a),
                        )
                    lanes[-1].append(Lane(float(speed), float(length), allowed, shape))
            elif tag == "connection":
                plain = _LINK.match(body)  # netconvert's order, no permissions of its own: no dict to build
                if plain is not None and "allow=" not in body and "&" not in body:
                    frm, to, frm_lane, to_lane = plain.groups()
                    allowed = VEHICLE_CLASSES
                else:
                    a = _attributes(body)
                    frm, to, frm_lane, to_lane = a["from"], a["to"], a["fromLane"], a["toLane"]
                    allowed = self._allowed(a)
                if frm[:1] != ":" and to[:1] != ":":
                    link_from.append(frm)
                    link_to.append(to)
                    link_from_lane.append(int(frm_lane))
                    link_to_lane.append(int(to_lane))
                    link_allowed.append(allowed)
            elif tag == "edge":
                plain = _ROAD.match(body) if "&" not in body and "function=" not in body else None
                if plain is not None:  # a normal road in netconvert's order
                    road, frm, to = plain.groups()
                    in_road = True
                else:
                    a = _attributes(body)
                    in_road = a.get("function") in (None, "") and a["id"][:1] != ":"
                    road, frm, to = (a["id"], a["from"], a["to"]) if in_road else ("", "", "")
                if in_road:
                    self.ids.append(road)
                    self.from_node.append(frm)
                    self.to_node.append(to)
                    lanes.append([])
            elif tag == "junction":
                a = _attributes(body)
                if a["id"][:1] != ":":
                    self.nodes[a["id"]] = (float(a["x"]), float(a["y"]), float(a.get("z", 0.0)))
            elif tag == "location":
                self.location = _attributes(body)
            else:
                self.seen_net = True
        self._in_road = in_road


__all__ = [
    "VEHICLE_CLASSES",
    "Connections",
    "Lane",
    "LanePoints",
    "RoadModel",
    "open_xml",
    "permissions",
    "read_road_model",
]
