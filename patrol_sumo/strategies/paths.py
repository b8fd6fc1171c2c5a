"""Shortest paths on an edge-weight matrix, cached per belief matrix (strategies only see matrices)."""

from __future__ import annotations

import heapq
import math
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray


class Adjacency(NamedTuple):
    """Out-edges of every vertex in compressed rows: vertex ``u``'s edges are ``indptr[u]:indptr[u+1]``.

    Attributes:
        indptr: Where each vertex's edges start (``n + 1`` entries).
        targets: Each edge's head, by tail then head.
        weights: Each edge's weight, in the same order.
    """

    indptr: list[int]
    targets: list[int]
    weights: list[float]


def out_edges(weights: NDArray[np.float64], edges: NDArray[np.bool_] | None = None) -> Adjacency:
    """The edges (default: the positive entries of ``weights``) with their weights, by tail then head."""
    mask = weights > 0 if edges is None else edges
    return _structure(mask).weighted(weights)


class _Structure:
    """The edge set's compressed rows, kept while the edge set stays the same (only weights change)."""

    def __init__(self, mask: NDArray[np.bool_]) -> None:
        self.mask = mask.copy()
        self.flat = np.flatnonzero(mask)
        rows, cols = np.divmod(self.flat, mask.shape[1])
        self.indptr = [0, *np.cumsum(np.bincount(rows, minlength=len(mask))).tolist()]
        self.targets = cols.tolist()

    def weighted(self, weights: NDArray[np.float64]) -> Adjacency:
        return Adjacency(self.indptr, self.targets, weights.take(self.flat).tolist())


def _structure(mask: NDArray[np.bool_], cached: _Structure | None = None) -> _Structure:
    if cached is not None and cached.mask.shape == mask.shape and np.array_equal(cached.mask, mask):
        return cached
    return _Structure(mask)


def dijkstra(adj: Adjacency, source: int) -> tuple[list[float], list[int]]:
    """Distances from ``source`` along out-edges, and each vertex's predecessor (-1 for none).

    Ties between equal-length paths go to the lower vertex id (heap order), so paths are deterministic.
    """
    indptr, targets, weights = adj
    n = len(indptr) - 1
    dist = [math.inf] * n
    pred = [-1] * n
    dist[source] = 0.0
    heap = [(0.0, source)]
    done = [False] * n
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        d, u = pop(heap)
        if done[u]:
            continue
        done[u] = True
        for i in range(indptr[u], indptr[u + 1]):
            v = targets[i]
            nd = d + weights[i]
            if nd < dist[v] - 1e-12:
                dist[v], pred[v] = nd, u
                push(heap, (nd, v))
    return dist, pred


def path_to(pred: list[int], source: int, target: int) -> list[int]:
    """The vertices from ``source`` to ``target`` (both included) from a predecessor list."""
    out = [target]
    while out[-1] != source:
        p = pred[out[-1]]
        if p < 0:
            raise ValueError(f"vertex {target} is not reachable from {source}")
        out.append(p)
    return out[::-1]


class ShortestPaths:
    """Single-source shortest paths on the current belief matrix, memoised until the matrix changes.

    Beliefs hand out a new array whenever their values change, so the cache is keyed on identity;
    the cache keeps a reference to the array, so its id cannot be reused while cached.
    """

    def __init__(self) -> None:
        self._weights: NDArray[np.float64] | None = None
        self._structure: _Structure | None = None
        self._adj = Adjacency([0], [], [])
        self._from: dict[int, tuple[list[float], list[int]]] = {}

    def _sync(self, weights: NDArray[np.float64]) -> None:
        if weights is not self._weights:
            self._weights = weights
            # beliefs change weights far more often than which entries are edges
            self._structure = _structure(weights > 0, self._structure)
            self._adj = self._structure.weighted(weights)
            self._from = {}

    def adjacency(self, weights: NDArray[np.float64]) -> Adjacency:
        """The adjacency lists of ``weights``."""
        self._sync(weights)
        return self._adj

    def tree(self, weights: NDArray[np.float64], source: int) -> tuple[list[float], list[int]]:
        """Distances and predecessors from ``source``."""
        self._sync(weights)
        if source not in self._from:
            self._from[source] = dijkstra(self._adj, source)
        return self._from[source]

    def distances(self, weights: NDArray[np.float64], source: int) -> NDArray[np.float64]:
        """Shortest travel times from ``source`` to every vertex (inf where unreachable)."""
        return np.asarray(self.tree(weights, source)[0])

    def path(self, weights: NDArray[np.float64], source: int, target: int) -> list[int]:
        """A shortest path from ``source`` to ``target``, both included."""
        return path_to(self.tree(weights, source)[1], source, target)
