"""Patrol graphs over points of interest given by latitude and longitude (no road network needed)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.graph.road_net import _delaunay_pairs, _read_edge_list, read_poi_csv

EARTH_RADIUS = 6_371_008.8  # m (mean)


def project(lon_lat: list[tuple[float, float]]) -> NDArray[np.float64]:
    """Equirectangular metres around the POIs' mean latitude (accurate to ~0.1% over a city)."""
    a = np.radians(np.array(lon_lat))
    lat0 = float(a[:, 1].mean())
    x = EARTH_RADIUS * (a[:, 0] - a[:, 0].mean()) * math.cos(lat0)
    y = EARTH_RADIUS * (a[:, 1] - a[:, 1].mean())
    return np.stack([x, y], axis=1)


def poi_edges(pois: Path, rule: str) -> tuple[list[str], list[tuple[float, float]], list[tuple[int, int]]]:
    """Labels, ``(lat, lon)`` per POI and the directed patrol edges by ``rule``.

    Args:
        pois: CSV with ``lat,lon`` columns (``name`` optional).
        rule: ``"delaunay"`` (Delaunay neighbours in a local metric projection, both directions),
            ``"complete"``, or an edge-list CSV (``from,to`` by id or name).

    Raises:
        InputError: If the POIs have no latitude/longitude.
    """
    labels, coords, geo = read_poi_csv(pois)
    if not geo:
        raise InputError([Problem(str(pois), "", "expected lat,lon columns")])
    xy = project(coords)
    if rule == "delaunay":
        pairs = _delaunay_pairs([tuple(p) for p in xy.tolist()], str(pois))
    elif rule == "complete":
        pairs = {(i, j) for i in range(len(labels)) for j in range(len(labels)) if i != j}
    else:
        pairs = _read_edge_list(Path(rule), labels)
    lat_lon = [(lat, lon) for lon, lat in coords]
    return labels, lat_lon, sorted(pairs)


def poi_patrol_graph(pois: Path, rule: str, detour: float, speed: float, name: str) -> PatrolGraph:
    """An abstract patrol graph over POIs: straight directed roads between Delaunay (or chosen) neighbours.

    Vertex positions are the POIs in a local metric projection; each road is the straight-line
    distance times ``detour`` long (streets are not straight), both directions alike.
    """
    labels, lat_lon, edges = poi_edges(pois, rule)
    xy = project([(lon, lat) for lat, lon in lat_lon])
    undirected = {(min(u, v), max(u, v)) for u, v in edges}
    lengths = {e: detour * float(np.hypot(*(xy[e[1]] - xy[e[0]]))) for e in undirected}
    return PatrolGraph.from_undirected(
        [tuple(p) for p in xy.tolist()],
        sorted(undirected),
        speed=speed,
        lengths=lengths,
        name=name,
        labels=labels,
    )
