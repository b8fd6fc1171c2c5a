"""A SUMO road network from OSM-derived GeoJSON linestrings (e.g. an arterial extract), via netconvert.

Linestrings are split wherever they share a vertex with another one (OSM junctions), every piece
becomes a road in both directions (the extract has no oneway tags) with its ``maxspeed`` or a
default, and netconvert projects lon/lat to UTM. For a full OSM extract use netconvert's
``--osm-files`` directly and the ``sumo_net`` graph source.
"""

from __future__ import annotations

import json
import logging
import math
import re
from collections import Counter
from pathlib import Path
from xml.sax.saxutils import quoteattr

from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.graph.sumo_net import netconvert_cached

log = logging.getLogger("patrol_sumo.graph.geojson")

MPH = 0.44704
NETCONVERT = ("--proj.utm", "true", "--no-turnarounds.geometry", "false", "--keep-edges.components", "1",
              "--remove-edges.isolated", "true", "--no-warnings", "true")  # fmt: skip


def _speed(maxspeed: object, default: float) -> float:
    if not isinstance(maxspeed, str):
        return default
    m = re.match(r"\s*(\d+(?:\.\d+)?)\s*(mph|km/h)?", maxspeed)
    if not m:
        return default
    value = float(m.group(1))
    return value * MPH if (m.group(2) or "mph") == "mph" else value / 3.6


def geojson_plain_xml(
    path: Path,
    bbox: tuple[float, float, float, float],
    kinds: tuple[str, ...] = ("road",),
    default_mph: float = 30.0,
) -> tuple[str, str]:
    """Plain ``.nod.xml`` and ``.edg.xml`` text for the linestrings of ``kinds`` inside ``bbox`` (lon/lat).

    Raises:
        InputError: If the file is not GeoJSON linestrings or nothing falls in the box.
    """
    try:
        doc = json.loads(read_text(path))
        feats = doc["features"]
    except (OSError, ValueError, KeyError) as exc:
        raise InputError([Problem(str(path), "", f"expected GeoJSON features: {exc}")]) from None
    lon0, lat0, lon1, lat1 = bbox
    lines = []
    for f in feats:
        props = f.get("properties") or {}
        geom = f.get("geometry") or {}
        if props.get("highway") not in kinds or geom.get("type") != "LineString":
            continue
        pts = [(round(float(x), 7), round(float(y), 7)) for x, y in geom["coordinates"]]
        if any(lon0 <= x <= lon1 and lat0 <= y <= lat1 for x, y in pts):
            lines.append((pts, _speed(props.get("maxspeed"), default_mph * MPH)))
    if not lines:
        raise InputError([Problem(str(path), "", f"no {'/'.join(kinds)} linestrings in the box {bbox}")])
    count = Counter(p for pts, _ in lines for p in set(pts))
    ends = {pts[0] for pts, _ in lines} | {pts[-1] for pts, _ in lines}
    nodes: dict[tuple[float, float], str] = {}
    edges = []
    for pts, speed in lines:
        cut = [i for i, p in enumerate(pts) if i in (0, len(pts) - 1) or count[p] > 1 or p in ends]
        for a, b in zip(cut, cut[1:], strict=False):
            piece = pts[a : b + 1]
            if piece[0] == piece[-1]:
                continue
            for p in (piece[0], piece[-1]):
                nodes.setdefault(p, f"n{len(nodes)}")
            edges.append((piece, speed))
    nod = ["<nodes>"] + [f'  <node id="{i}" x="{x}" y="{y}"/>' for (x, y), i in nodes.items()] + ["</nodes>"]
    edg = ["<edges>"]
    seen: set[tuple[str, str]] = set()
    for k, (piece, speed) in enumerate(edges):
        u, v = nodes[piece[0]], nodes[piece[-1]]
        for d, (src, dst, shape) in enumerate(((u, v, piece), (v, u, piece[::-1]))):
            if (src, dst) in seen:
                continue
            seen.add((src, dst))
            s = quoteattr(" ".join(f"{x},{y}" for x, y in shape))
            eid = f"r{k}{'ab'[d]}"
            edg.append(
                f'  <edge id="{eid}" from="{src}" to="{dst}" numLanes="1" speed="{speed:.2f}" shape={s}/>'
            )
    edg.append("</edges>")
    return "\n".join(nod) + "\n", "\n".join(edg) + "\n"


def poi_box(pois: Path, margin: float) -> tuple[float, float, float, float]:
    """``(lon0, lat0, lon1, lat1)``: the POIs' bounding box grown by ``margin`` metres on every side."""
    from patrol_sumo.graph.road_net import read_poi_csv

    _, lon_lat, _ = read_poi_csv(pois)
    lons, lats = [p[0] for p in lon_lat], [p[1] for p in lon_lat]
    dlat = margin / 111_320.0
    dlon = dlat / max(math.cos(math.radians(sum(lats) / len(lats))), 0.1)
    return (min(lons) - dlon, min(lats) - dlat, max(lons) + dlon, max(lats) + dlat)


def build_geojson_net(
    path: Path, bbox: tuple[float, float, float, float], cache_dir: Path | None = None
) -> Path:
    """The SUMO network of ``path``'s roads in ``bbox``, built once and cached by content.

    Raises:
        SimulationError: If netconvert fails.
    """
    nod, edg = geojson_plain_xml(path, bbox)
    return netconvert_cached(nod, edg, NETCONVERT, "roads.net.xml", f"roads of {path.name}", cache_dir)
