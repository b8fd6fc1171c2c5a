"""CR: conscientious reactive (Machado et al. 2002; patrolling_sim; spec §2.4)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

from patrol_sumo.params import NON_NEGATIVE
from patrol_sumo.strategies.base import STRATEGIES, Decision, DecisionView, Strategy
from patrol_sumo.strategies.books import IdlenessEstimate


@dataclass(frozen=True)
class ConscientiousReactiveParams:
    """Parameters of CR.

    Attributes:
        start_offset: The start vertex counts as visited this many seconds after the start, so the
            agent does not return to it first (patrolling_sim uses 0.1 s).
    """

    start_offset: Annotated[float, NON_NEGATIVE] = 0.1


@STRATEGIES.register("cr")
class ConscientiousReactiveStrategy(Strategy):
    """Go to the neighbour with the highest own idleness estimate; random ties.

    Uses only the agent's own visits: it neither sends nor reads messages.
    """

    Params = ConscientiousReactiveParams
    summary = "conscientious reactive: most idle neighbour by own visits, random ties"

    def begin(self, idleness: IdlenessEstimate, vertex: int) -> None:  # noqa: D102
        idleness.visit(vertex, idleness.last_visit[vertex] + self.params.start_offset)

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        nbrs = view.neighbours
        t, last = view.time, view.idleness.last_visit.item
        return Decision(self.argmax_random_ties(nbrs, [t - last(j) for j in nbrs]))  # Î(t) there
