"""The heuristic conscientious strategies of patrolling_sim: HCR and HPCC (spec §2.5).

Both use only the agent's own visits and send nothing. Edge costs are the agent's believed travel
times (patrolling_sim uses the map's integer costs, which are proportional on its maps).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.strategies.base import STRATEGIES, AgentContext, Decision, DecisionView, Strategy
from patrol_sumo.strategies.books import IdlenessEstimate
from patrol_sumo.strategies.conscientious import ConscientiousReactiveParams
from patrol_sumo.strategies.paths import ShortestPaths, dijkstra, out_edges, path_to


def hcr_scores(distances: NDArray[np.float64], idleness: NDArray[np.float64]) -> NDArray[np.float64]:
    """``H_j = (dmax - d_j)/dmax + Î_j/Imax`` over candidates (each term 0 when its maximum is 0)."""
    dmax, imax = float(distances.max()), float(idleness.max())
    near = (dmax - distances) / dmax if dmax > 0 else np.zeros_like(distances)
    idle = idleness / imax if imax > 0 else np.zeros_like(idleness)
    return np.asarray(near + idle)


def hpcc_edge_costs(weights: NDArray[np.float64], idleness: NDArray[np.float64]) -> NDArray[np.float64]:
    """Routing costs ``c'_pq = (Imax - Î_q)/Imax + (c_pq - cmin)/(cmax - cmin)`` on every edge.

    They favour passing idle vertices and short edges; a term is 0 when its range is 0. Entries off
    the graph stay 0.
    """
    edge = weights > 0
    c = weights[edge]
    cmin, cmax = float(c.min()), float(c.max())
    imax = float(idleness.max())
    to_idle = (imax - idleness) / imax if imax > 0 else np.zeros_like(idleness)
    span = (weights - cmin) / (cmax - cmin) if cmax > cmin else np.zeros_like(weights)
    return np.where(edge, to_idle[np.newaxis, :] + span, 0.0)


class _OwnVisits(Strategy):
    Params = ConscientiousReactiveParams

    def begin(self, idleness: IdlenessEstimate, vertex: int) -> None:
        idleness.visit(vertex, idleness.last_visit[vertex] + self.params.start_offset)


@STRATEGIES.register("hcr")
class HeuristicConscientiousReactiveStrategy(_OwnVisits):
    """HCR: trade own idleness against closeness over the neighbours; random ties."""

    summary = "heuristic conscientious reactive: own idleness plus closeness over neighbours, random ties"

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        nbrs = view.neighbours
        d = np.array([view.weights[view.vertex, j] for j in nbrs])
        idle = view.idleness.at(view.time)[list(nbrs)]
        return Decision(self.argmax_random_ties(nbrs, hcr_scores(d, idle)))


@STRATEGIES.register("hpcc")
class HeuristicPathfinderStrategy(_OwnVisits):
    """HPCC: pick a goal over all vertices by idleness and closeness, route through idle vertices.

    The route follows :func:`hpcc_edge_costs`; it is walked vertex by vertex (each a visit) and
    re-planned only when finished.
    """

    summary = "heuristic pathfinder conscientious cognitive: global goal, route through idle vertices"

    def __init__(self, params: ConscientiousReactiveParams, context: AgentContext) -> None:
        super().__init__(params, context)
        self.paths = ShortestPaths()
        self.route: list[int] = []  # vertices still to visit, the goal last

    def plan(self, view: DecisionView) -> list[int]:
        """A new route from the current vertex (excluded) to the chosen goal."""
        u, idle = view.vertex, view.idleness.at(view.time)
        dist = self.paths.distances(view.weights, u)
        others = tuple(v for v in range(self.context.n) if v != u)  # H_u = 0: never the goal
        goal = self.argmax_random_ties(others, hcr_scores(dist, idle)[list(others)])
        costs = hpcc_edge_costs(view.weights, idle)  # may be 0 on an edge, so pass the edge set
        _, pred = dijkstra(out_edges(costs, view.weights > 0), u)
        return path_to(pred, u, goal)[1:]

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        if not self.route or self.route[0] not in view.neighbours:
            self.route = self.plan(view)
        return Decision(self.route.pop(0))
