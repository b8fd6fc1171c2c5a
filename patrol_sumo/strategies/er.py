"""ER: Expected Reactive (Yan & Zhang 2016), as MAGESim implements it (spec §2.2)."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from typing import ClassVar

from patrol_sumo.comms import Inbox
from patrol_sumo.strategies.base import (
    STRATEGIES,
    AgentContext,
    Decision,
    DecisionView,
    Strategy,
    first_maximum,
)
from patrol_sumo.strategies.books import IdlenessEstimate, TargetBook


@dataclass(frozen=True)
class Visited:
    """``VISITED(x)``: receivers reset their idleness of ``vertex``.

    Attributes:
        vertex: The sender's new target (code-faithful) or the vertex it just reached.
    """

    vertex: int

    columns: ClassVar[tuple[str, ...]] = ("vertex",)


@dataclass(frozen=True)
class Eta:
    """``ETA(x, τ)``: the sender expects to reach ``vertex`` at ``time``.

    Attributes:
        vertex: The sender's target.
        time: Its announced arrival time (s).
    """

    vertex: int
    time: float


@dataclass(frozen=True)
class ErParams:
    """Parameters of ER.

    Attributes:
        er_reset_on_commit: ``VISITED`` names the vertex the sender commits to, so receivers treat it
            as visited at commitment (MAGESim); false sends the vertex the sender just reached.
        er_abs_utility: Utility ``|t_next - t_exp| / d`` (MAGESim); false uses the signed
            ``(t_next - t_exp) / d``, the expected idleness at my arrival per second of travel.
    """

    er_reset_on_commit: bool = True
    er_abs_utility: bool = True


def er_utility(t: float, d: float, expected: float, absolute: bool = True) -> float:
    """``U = |t + d - t_exp| / d`` (or the signed version)."""
    gap = t + d - expected
    return (abs(gap) if absolute else gap) / d


@STRATEGIES.register("er")
class ExpectedReactiveStrategy(Strategy):
    """Go where the expected idleness at arrival is largest per second of travel.

    The expected last visit of a neighbour is the earliest arrival another agent announced for it
    (``ETA``), else the believed last visit. Every decision broadcasts ``VISITED`` then ``ETA``.
    """

    Params = ErParams
    summary = "Expected Reactive: expected idleness at arrival from announced arrival times (ETA)"

    def __init__(self, params: ErParams, context: AgentContext) -> None:
        super().__init__(params, context)
        # announced future arrival times of other agents, per vertex; sorted, equal times merged
        self.queue: list[list[float]] = [[] for _ in range(context.n)]
        # recorded, unused by decisions
        self.intent = TargetBook(context.team_size, context.agent, context.intention_timeout)

    def receive(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:  # noqa: D102
        # written without SEBS's latency correction: a VISITED vertex counts as visited on receipt
        idleness.hear_visits(inbox, Visited, "vertex", "delivered_at")
        queue, announced = self.queue, inbox.of(Eta)
        for m in announced.messages:
            p = m.payload
            q, time = queue[p.vertex], p.time
            if not q or q[-1] < time:  # later than any announced yet: most are
                q.append(time)
                continue
            i = bisect.bisect_left(q, time)
            if q[i] != time:
                q.insert(i, time)
        self.intent.hear(announced, Eta, "vertex")

    def utilities(self, view: DecisionView) -> list[float]:
        """``U_j`` for each neighbour (after pruning announcements older than now)."""
        t = view.time
        weight = view.weights[view.vertex].item  # item(j): entry j as a Python float
        last = view.idleness.last_visit.item
        absolute = self.params.er_abs_utility
        queue = self.queue
        out = []
        for j in view.neighbours:
            q = queue[j]
            # only a neighbour's queue is read, so only those are pruned (the others are, when read)
            if q and q[0] < t:
                del q[: bisect.bisect_left(q, t)]
            expected = q[0] if q else last(j)
            out.append(er_utility(t, weight(j), expected, absolute))
        return out

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        nbrs = view.neighbours
        target = nbrs[0] if len(nbrs) == 1 else nbrs[first_maximum(self.utilities(view))]
        reset = target if self.params.er_reset_on_commit else view.vertex
        eta = view.time + math.ceil(view.weights.item(view.vertex, target) - 1e-9)
        return Decision(target, [Visited(reset), Eta(target, eta)])
