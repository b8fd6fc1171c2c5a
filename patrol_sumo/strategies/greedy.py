"""Greedy idleness baselines (spec §2.7): G-avoid and G-ratio."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Inbox
from patrol_sumo.strategies.base import STRATEGIES, AgentContext, Decision, DecisionView, Strategy
from patrol_sumo.strategies.books import IdlenessEstimate, TargetBook
from patrol_sumo.strategies.messages import Arrive
from patrol_sumo.strategies.pooled import PooledTableStrategy


@STRATEGIES.register("g-avoid")
class GreedyAvoidStrategy(PooledTableStrategy):
    """G-avoid: the most idle neighbour by pooled tables, avoiding others' targets (MNS coordination)."""

    summary = "greedy-avoidant: most idle neighbour by pooled tables, avoids others' targets (MAGESim)"

    def priorities(self, view: DecisionView) -> NDArray[np.float64]:  # noqa: D102
        return view.idleness.at(view.time)


@STRATEGIES.register("g-ratio")
class GreedyRatioStrategy(Strategy):
    """G-ratio: the neighbour with the most idleness per second of believed travel.

    Shares visits and intentions with SEBS-style ``ARRIVE`` messages and skips neighbours that
    another agent heads for, unless every neighbour is targeted. Ties: first in neighbour order.
    """

    summary = "greedy ratio: idleness / believed edge time, shared visits, skips others' targets"

    def __init__(self, params: object, context: AgentContext) -> None:
        super().__init__(params, context)
        self.targets = TargetBook(context.team_size, context.agent, context.intention_timeout)

    def receive(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:  # noqa: D102
        idleness.hear_visits(inbox, Arrive, "vertex", "sent_at")
        self.targets.hear(inbox, Arrive, "next")

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        idle = view.idleness.at(view.time)
        targeted = self.targets.count(self.context.n, view.time)
        nbrs = [j for j in view.neighbours if targeted[j] == 0] or list(view.neighbours)
        ratios = [idle[j] / view.weights[view.vertex, j] for j in nbrs]
        target = nbrs[int(np.argmax(ratios))]
        return Decision(target, [Arrive(view.vertex, target)])
