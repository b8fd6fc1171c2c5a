"""The patrol graph: vertices with positions in metres, directed edges with nominal travel times."""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Iterable, Sequence
from functools import cached_property

import networkx as nx
import numpy as np
from numpy.typing import NDArray


class PatrolGraph:
    """A directed patrol graph over vertices ``0 .. n-1``.

    Vertex attributes: ``pos`` (x, y) in metres and an optional ``label``. Edge attributes:
    ``length`` in metres and ``nominal_time`` in seconds (the travel time with no dynamics, which
    is every belief's prior). Undirected maps are stored with both directions.

    Args:
        digraph: The graph; vertices must be the integers ``0 .. n-1``.
        name: A short name for messages and results.

    Raises:
        ValueError: If vertices are not contiguous integers or an attribute is missing or invalid.
    """

    def __init__(self, digraph: nx.DiGraph, name: str = "patrol-graph") -> None:
        n = digraph.number_of_nodes()
        if sorted(digraph.nodes) != list(range(n)):
            raise ValueError("patrol graph vertices must be the integers 0..n-1")
        for v, data in digraph.nodes(data=True):
            if "pos" not in data:
                raise ValueError(f"vertex {v} has no position")
        for u, v, data in digraph.edges(data=True):
            if u == v:
                raise ValueError(f"self-loop at vertex {u}")
            for key in ("length", "nominal_time"):
                value = data.get(key)
                if value is None or not math.isfinite(value) or value <= 0:
                    raise ValueError(f"edge ({u}, {v}) needs a positive finite {key}, got {value!r}")
        self._g = digraph
        self.name = name

    # --- construction helpers -------------------------------------------------------------
    @classmethod
    def from_undirected(
        cls,
        positions: Sequence[tuple[float, float]],
        edges: Iterable[tuple[int, int]],
        *,
        speed: float,
        lengths: dict[tuple[int, int], float] | None = None,
        name: str = "patrol-graph",
        labels: Sequence[str] | None = None,
    ) -> PatrolGraph:
        """Build a symmetric graph; edge length is Euclidean unless ``lengths`` gives it.

        Args:
            positions: Vertex positions in metres, indexed by vertex id.
            edges: Undirected edges as vertex pairs.
            speed: Nominal speed (m/s) turning lengths into nominal travel times.
            lengths: Optional length per undirected edge ``(min(u,v), max(u,v))``.
            name: Graph name.
            labels: Optional vertex labels.
        """
        g = nx.DiGraph()
        for v, (x, y) in enumerate(positions):
            g.add_node(v, pos=(float(x), float(y)), label=labels[v] if labels else str(v))
        for u, v in edges:
            key = (min(u, v), max(u, v))
            if lengths is not None and key in lengths:
                length = lengths[key]
            else:
                (x1, y1), (x2, y2) = positions[u], positions[v]
                length = math.hypot(x2 - x1, y2 - y1)
            for a, b in ((u, v), (v, u)):
                g.add_edge(a, b, length=float(length), nominal_time=float(length) / speed)
        return cls(g, name=name)

    # --- queries ---------------------------------------------------------------------------
    @property
    def graph(self) -> nx.DiGraph:
        """The underlying networkx graph (treat as read-only)."""
        return self._g

    @property
    def n(self) -> int:
        """Number of vertices."""
        return int(self._g.number_of_nodes())

    @property
    def vertices(self) -> range:
        """Vertex ids ``0 .. n-1``."""
        return range(self.n)

    @cached_property
    def edges(self) -> tuple[tuple[int, int], ...]:
        """Directed edges, sorted."""
        return tuple(sorted((int(u), int(v)) for u, v in self._g.edges))

    @cached_property
    def _neighbours(self) -> tuple[tuple[int, ...], ...]:
        return tuple(tuple(sorted(int(x) for x in self._g.successors(v))) for v in self.vertices)

    def neighbours(self, v: int) -> tuple[int, ...]:
        """Out-neighbours of ``v`` in ascending id (the order that decides strategy ties)."""
        return self._neighbours[v]

    def position(self, v: int) -> tuple[float, float]:
        """Position of ``v`` in metres."""
        x, y = self._g.nodes[v]["pos"]
        return float(x), float(y)

    def label(self, v: int) -> str:
        """Human-readable label of ``v``."""
        return str(self._g.nodes[v].get("label", v))

    def length(self, u: int, v: int) -> float:
        """Length of edge (u, v) in metres."""
        return float(self._g.edges[u, v]["length"])

    def nominal_time(self, u: int, v: int) -> float:
        """Nominal (no-dynamics) travel time of edge (u, v) in seconds."""
        return float(self._g.edges[u, v]["nominal_time"])

    @cached_property
    def edge_lengths(self) -> NDArray[np.float64]:
        """Every edge's length in metres, in :attr:`edges` order (read-only)."""
        return _read_only(np.array([self.length(u, v) for u, v in self.edges], dtype=float))

    @cached_property
    def edge_nominal_times(self) -> NDArray[np.float64]:
        """Every edge's nominal travel time in seconds, in :attr:`edges` order (read-only)."""
        return _read_only(np.array([self.nominal_time(u, v) for u, v in self.edges], dtype=float))

    def has_edge(self, u: int, v: int) -> bool:
        """Whether the directed edge (u, v) exists."""
        return bool(self._g.has_edge(u, v))

    @cached_property
    def positions(self) -> NDArray[np.float64]:
        """Vertex positions as an ``(n, 2)`` array."""
        return np.array([self.position(v) for v in self.vertices], dtype=float)

    def nominal_matrix(self) -> NDArray[np.float64]:
        """Nominal travel times as an ``n × n`` matrix, 0 where there is no edge (a fresh copy)."""
        m = np.zeros((self.n, self.n))
        for u, v in self.edges:
            m[u, v] = self.nominal_time(u, v)
        return m

    @property
    def is_symmetric(self) -> bool:
        """Whether every edge exists in both directions with the same length."""
        return all(
            self._g.has_edge(v, u) and math.isclose(self.length(u, v), self.length(v, u))
            for u, v in self.edges
        )

    def undirected_edges(self) -> list[tuple[int, int]]:
        """Edges ``(u, v)`` with ``u < v`` for which both directions exist."""
        return [(u, v) for u, v in self.edges if u < v and self._g.has_edge(v, u)]

    def is_strongly_connected(self) -> bool:
        """Whether every vertex can reach every other."""
        return self.n > 0 and bool(nx.is_strongly_connected(self._g))

    def shortest_path(self, u: int, v: int) -> list[int]:
        """Vertex path from ``u`` to ``v`` with the least nominal time."""
        return [int(x) for x in nx.shortest_path(self._g, u, v, weight="nominal_time")]

    def with_speed(self, speed: float) -> PatrolGraph:
        """A copy whose nominal times are ``length / speed``."""
        g = self._g.copy()
        for _, _, data in g.edges(data=True):
            data["nominal_time"] = data["length"] / speed
        return PatrolGraph(g, name=self.name)

    def same_as(self, other: PatrolGraph, tol: float = 1e-9) -> bool:
        """Structural equality: same vertices, positions, edges and lengths within ``tol``."""
        if self.n != other.n or self.edges != other.edges:
            return False
        for v in self.vertices:
            if not np.allclose(self.position(v), other.position(v), atol=tol, rtol=0):
                return False
        return all(
            math.isclose(self.length(u, v), other.length(u, v), abs_tol=tol)
            and math.isclose(self.nominal_time(u, v), other.nominal_time(u, v), abs_tol=tol)
            for u, v in self.edges
        )

    def content_hash(self) -> str:
        """A hash of positions, edges and lengths (for caching built networks)."""
        doc = {
            "pos": [[round(c, 6) for c in self.position(v)] for v in self.vertices],
            "edges": [[u, v, round(self.length(u, v), 6)] for u, v in self.edges],
        }
        return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()

    def __repr__(self) -> str:
        return f"PatrolGraph({self.name!r}, n={self.n}, edges={len(self.edges)})"


def _read_only(a: NDArray[np.float64]) -> NDArray[np.float64]:
    a.setflags(write=False)
    return a
