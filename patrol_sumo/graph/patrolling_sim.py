"""Reader for ROS patrolling_sim ``.graph`` files (spec §8)."""

from __future__ import annotations

from pathlib import Path

import networkx as nx

from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.graph.patrol_graph import PatrolGraph

DIRECTIONS = frozenset({"N", "NE", "E", "SE", "S", "SW", "W", "NW"})
WEIGHTS = ("euclidean", "cost")


def read_patrolling_sim_graph(path: Path, *, weights: str = "euclidean", speed: float = 1.0) -> PatrolGraph:
    """Parse a patrolling_sim ``.graph`` file into a :class:`PatrolGraph`.

    Coordinates become metres as patrolling_sim does (``px * resolution + offset``). Edge lengths
    are the Euclidean distance between the vertices (MAGESim-faithful) or ``COST * resolution``
    (patrolling_sim-faithful), chosen by ``weights``.

    Args:
        path: The ``.graph`` file.
        weights: ``"euclidean"`` or ``"cost"``.
        speed: Nominal speed in m/s.

    Raises:
        InputError: Naming the file and what was expected, if the file is malformed.
    """
    if weights not in WEIGHTS:
        raise ValueError(f"weights must be one of {WEIGHTS}")
    name = str(path)
    tokens = read_text(path, name).split()
    pos = 0

    def take(what: str, kind: type[int] | type[float] | type[str] = int) -> int | float | str:
        nonlocal pos
        if pos >= len(tokens):
            raise InputError([Problem(name, "", f"file ends early: expected {what}")])
        tok = tokens[pos]
        pos += 1
        try:
            return kind(tok)
        except ValueError:
            raise InputError([Problem(name, "", f"token {pos} is {tok!r}: expected {what}")]) from None

    n = int(take("the vertex count"))
    take("the image width (px)")
    take("the image height (px)")
    resolution = float(take("the resolution (m/px)", float))
    off_x = float(take("OFFSET_X (m)", float))
    off_y = float(take("OFFSET_Y (m)", float))
    if n < 1 or resolution <= 0:
        raise InputError([Problem(name, "", "expected a positive vertex count and resolution")])
    g = nx.DiGraph()
    costs: dict[tuple[int, int], float] = {}
    for expected in range(n):
        vid = int(take(f"the id of vertex {expected}"))
        if vid != expected:
            raise InputError([Problem(name, "", f"vertex ids must be 0..{n - 1} in order; got {vid}")])
        x_px = float(take(f"x of vertex {vid}", float))
        y_px = float(take(f"y of vertex {vid}", float))
        k = int(take(f"the neighbour count of vertex {vid}"))
        g.add_node(vid, pos=(x_px * resolution + off_x, y_px * resolution + off_y), label=str(vid))
        for _ in range(k):
            nb = int(take(f"a neighbour id of vertex {vid}"))
            label = str(take(f"a direction label of vertex {vid}", str))
            cost = int(take(f"an edge cost of vertex {vid}"))
            if label not in DIRECTIONS:
                raise InputError(
                    [Problem(name, "", f"vertex {vid}: direction {label!r} is not one of N..NW")]
                )
            if not 0 <= nb < n or nb == vid:
                raise InputError([Problem(name, "", f"vertex {vid}: neighbour {nb} is not a vertex")])
            costs[(vid, nb)] = cost * resolution
    if pos != len(tokens):
        raise InputError([Problem(name, "", f"{len(tokens) - pos} unexpected tokens after the last vertex")])
    for (u, v), cost_m in costs.items():
        if weights == "cost":
            length = cost_m
        else:
            (x1, y1), (x2, y2) = g.nodes[u]["pos"], g.nodes[v]["pos"]
            length = ((x2 - x1) ** 2 + (y2 - y1) ** 2) ** 0.5
        g.add_edge(u, v, length=length, nominal_time=length / speed)
    try:
        return PatrolGraph(g, name=path.stem)
    except ValueError as exc:
        raise InputError([Problem(name, "", str(exc))]) from None
