"""What a team can cover of a patrol graph in a run, from the patrol edges' times alone (no run needed).

A team of ``k`` that visits every vertex walks ``k`` connected routes that together span the
graph, so their total time is at least the weight of the shortest spanning forest of ``k`` trees
(the shortest spanning tree less its ``k - 1`` heaviest edges) and the slowest agent's at least a
``k``-th of that: no team visits every vertex sooner. Splitting a walk around the shortest
spanning tree (twice its weight) into ``k`` shares gives a team that does, about that long once
each agent is at its share's start. Times are the edges' nominal times (length / speed), so
both figures are optimistic: a SUMO trip adds acceleration, junctions and traffic.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from patrol_sumo.graph.patrol_graph import PatrolGraph


@dataclass(frozen=True)
class Coverage:
    """How far a team of agents can cover a patrol graph, at nominal speed.

    Attributes:
        team: The number of agents.
        quickest_trip: The quickest patrol edge's time (s), and the edge.
        slowest_reach: The vertex whose quickest patrol edge in is the slowest one, and that time (s).
        at_best: No team of ``team`` visits every vertex in less (s).
        by_tour: About how long a team of ``team`` sharing a tour of the spanning tree takes to
            visit every vertex (s).
    """

    team: int
    quickest_trip: tuple[float, tuple[int, int]]
    slowest_reach: tuple[float, int]
    at_best: float
    by_tour: float

    def warnings(self, duration: float, graph: PatrolGraph) -> list[str]:
        """What the team cannot do in a run of ``duration`` seconds, one line each (none if it can)."""
        if self.team == 0:
            return []
        quickest, (u, v) = self.quickest_trip
        if quickest >= duration:
            return [
                f"no trip can finish in {duration:g} s: the quickest patrol edge "
                f"({graph.label(u)} -> {graph.label(v)}) takes at least {quickest:.0f} s at nominal speed"
            ]
        slowest, w = self.slowest_reach
        if slowest >= duration:
            return [
                f"POI {graph.label(w)} cannot be visited in {duration:g} s but by a start: every patrol "
                f"edge into it takes at least {slowest:.0f} s at nominal speed"
            ]
        team = f"{self.team} agent{'s' if self.team > 1 else ''}"
        if self.at_best >= duration:
            return [
                f"{team} cannot visit all {graph.n} POIs in {duration:g} s: it takes "
                f"{'it' if self.team == 1 else 'them'} at least {self.at_best:.0f} s at nominal speed "
                "(more agents, or a longer run)"
            ]
        if self.by_tour >= duration:
            return [
                f"{team} may not visit all {graph.n} POIs in {duration:g} s: covering them takes "
                f"{self.at_best:.0f} s at best and about {self.by_tour:.0f} s sharing a tour, at nominal "
                "speed (more in traffic)"
            ]
        return []


def coverage(graph: PatrolGraph, team: int) -> Coverage:
    """The coverage bounds of ``graph`` for a team of ``team`` agents, from its edges' nominal times."""
    import networkx as nx  # already loaded with the patrol graph (scipy would cost a run 0.1 s more)

    times = np.asarray(graph.edge_nominal_times, dtype=float)
    edges = np.asarray(graph.edges, dtype=np.int64).reshape(-1, 2)
    k = int(np.argmin(times))
    quickest = (float(times[k]), (int(edges[k, 0]), int(edges[k, 1])))
    into = np.full(graph.n, np.inf)
    np.minimum.at(into, edges[:, 1], times)
    w = int(np.argmax(into))
    # the tree is undirected: an edge costs its quicker direction
    undirected = nx.Graph()
    for (x, y), t in zip(graph.edges, times.tolist(), strict=True):
        if not undirected.has_edge(x, y) or t < undirected[x][y]["time"]:
            undirected.add_edge(x, y, time=t)
    forest_edges = nx.minimum_spanning_edges(undirected, weight="time", data=True)
    tree = np.sort(np.asarray([data["time"] for _, _, data in forest_edges], dtype=float))
    share = max(team, 1)
    forest = float(tree[: max(len(tree) - (share - 1), 0)].sum())
    return Coverage(team, quickest, (float(into[w]), w), forest / share, 2.0 * float(tree.sum()) / share)


__all__ = ["Coverage", "coverage"]
