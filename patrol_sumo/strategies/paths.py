"""Shortest paths on an edge-weight matrix, cached per belief matrix (strategies only see matrices)."""

from __future__ import annotations

import heapq
import math

import numpy as np
from numpy.typing import NDArray


def out_edges(
    weights: NDArray[np.float64], edges: NDArray[np.bool_] | None = None
) -> list[list[tuple[int, float]]]:
    """Adjacency lists ``[(v, w_uv), ...]`` of the edges (default: the positive entries of ``weights``)."""
    rows, cols = np.nonzero(weights > 0 if edges is None else edges)
    adj: list[list[tuple[int, float]]] = [[] for _ in range(len(weights))]
    for u, v in zip(rows.tolist(), cols.tolist(), strict=True):
        adj[u].append((v, float(weights[u, v])))
    return adj


def dijkstra(adj: list[list[tuple[int, float]]], source: int) -> tuple[list[float], list[int]]:
    """Distances from ``source`` along out-edges, and each vertex's predecessor (-1 for none).

    Ties between equal-length paths go to the lower vertex id (heap order), so paths are deterministic.
    """
    n = len(adj)
    dist = [math.inf] * n
    pred = [-1] * n
    dist[source] = 0.0
    heap = [(0.0, source)]
    done = [False] * n
    while heap:
        d, u = heapq.heappop(heap)
        if done[u]:
            continue
        done[u] = True
        for v, w in adj[u]:
            nd = d + w
            if nd < dist[v] - 1e-12:
                dist[v], pred[v] = nd, u
                heapq.heappush(heap, (nd, v))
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
        self._adj: list[list[tuple[int, float]]] = []
        self._from: dict[int, tuple[list[float], list[int]]] = {}

    def _sync(self, weights: NDArray[np.float64]) -> None:
        if weights is not self._weights:
            self._weights = weights
            self._adj = out_edges(weights)
            self._from = {}

    def adjacency(self, weights: NDArray[np.float64]) -> list[list[tuple[int, float]]]:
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
