"""DTA-Greedy (patrolling_sim ``DTAGreedy``, spec §2.7): a global goal by a linear utility."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Inbox
from patrol_sumo.params import FINITE, NON_NEGATIVE
from patrol_sumo.strategies.base import STRATEGIES, AgentContext, Decision, DecisionView, Strategy
from patrol_sumo.strategies.books import IdlenessEstimate, TargetBook
from patrol_sumo.strategies.messages import GoingTo, IdleTable
from patrol_sumo.strategies.paths import ShortestPaths


@dataclass(frozen=True)
class DtaGreedyParams:
    """Parameters of DTA-Greedy (defaults from patrolling_sim's ``DTAGreedy.params``).

    Attributes:
        theta_idleness: Weight of the goal's idleness (per s).
        theta_cost: Weight of the believed path time to the goal (per s).
        theta_origin: Weight of the goal's straight-line distance from the agent's start (per m).
        initial_idleness: Idleness every vertex but the start is believed to have at time 0 (s).
    """

    theta_idleness: Annotated[float, FINITE] = 1.0
    theta_cost: Annotated[float, FINITE] = -0.75
    theta_origin: Annotated[float, FINITE] = -5.0
    initial_idleness: Annotated[float, NON_NEGATIVE] = 100.0


def dta_utility(
    idleness: NDArray[np.float64],
    path_cost: NDArray[np.float64],
    from_origin: NDArray[np.float64],
    params: DtaGreedyParams,
) -> NDArray[np.float64]:
    """``U(v) = θ_I·Î_v + θ_c·pathcost(u, v) + θ_o·‖p_v - p_origin‖``."""
    return np.asarray(
        params.theta_idleness * idleness + params.theta_cost * path_cost + params.theta_origin * from_origin
    )


@STRATEGIES.register("dta-greedy")
class DtaGreedyStrategy(Strategy):
    """Choose the goal of highest utility over all vertices and drive there along a shortest path.

    Every goal choice broadcasts the whole idleness table and the goal; receivers pool tables by
    minimum. An agent that hears another agent chose its own goal drops it and re-plans at the next
    vertex (the original re-plans at once; here decisions happen only at vertices), and a new goal
    avoids the goals others announced unless every vertex is taken. The route is walked vertex by
    vertex, each one a visit, as vehicles here stay on the roads.
    """

    Params = DtaGreedyParams
    summary = "DTA-Greedy: global goal by idleness, path time and distance from start; shared tables"

    def __init__(self, params: DtaGreedyParams, context: AgentContext) -> None:
        super().__init__(params, context)
        self.targets = TargetBook(context.team_size, context.agent, context.intention_timeout)
        self.paths = ShortestPaths()
        self.route: list[int] = []
        self.from_origin = np.zeros(context.n)

    def begin(self, idleness: IdlenessEstimate, vertex: int) -> None:  # noqa: D102
        start = idleness.last_visit[vertex]
        idleness.last_visit[:] = start - self.params.initial_idleness
        idleness.visit(vertex, start)
        self.from_origin = np.linalg.norm(self.context.positions - self.context.positions[vertex], axis=1)

    def receive(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:  # noqa: D102
        idleness.pool_tables(inbox, self.context.agent)
        self.targets.hear(inbox, GoingTo, "target")
        if self.route and any(m.payload.target == self.route[-1] for m in inbox.of(GoingTo).messages):
            self.route = []  # someone else took my goal

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        if self.route and self.route[0] in view.neighbours:
            return Decision(self.route.pop(0), [IdleTable.of(view.idleness, view.time)])
        u = view.vertex
        utility = dta_utility(
            view.idleness.at(view.time), self.paths.distances(view.weights, u), self.from_origin, self.params
        )
        taken = self.targets.count(self.context.n, view.time) > 0
        candidates = [v for v in range(self.context.n) if v != u and not taken[v]]
        candidates = candidates or [v for v in range(self.context.n) if v != u]
        goal = candidates[int(np.argmax(utility[candidates]))]
        self.route = self.paths.path(view.weights, u, goal)[1:]
        return Decision(self.route.pop(0), [IdleTable.of(view.idleness, view.time), GoingTo(goal)])
