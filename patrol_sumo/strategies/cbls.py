"""CBLS: Concurrent Bayesian Learning Strategy (patrolling_sim, spec §2.8)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Inbox
from patrol_sumo.params import NON_NEGATIVE
from patrol_sumo.strategies.base import STRATEGIES, AgentContext, Decision, DecisionView, Strategy
from patrol_sumo.strategies.books import IdlenessEstimate, TargetBook
from patrol_sumo.strategies.messages import Arrive

#: Arc histogram bounds.
ARC_MIN, ARC_MAX = 0.5, 2.0


@dataclass(frozen=True)
class CblsParams:
    """Parameters of CBLS.

    Attributes:
        start_offset: The start vertex counts as visited this many seconds after the start.
        neighbour_weight: Weight of the best free neighbour-of-candidate in a candidate's prior.
    """

    start_offset: Annotated[float, NON_NEGATIVE] = 0.1
    neighbour_weight: Annotated[float, NON_NEGATIVE] = 0.25


def normalised_entropy(p: NDArray[np.float64]) -> float:
    """``-Σ p log2 p / log2 K`` of a distribution over ``K >= 2`` outcomes, capped at 1."""
    q = p[p > 0]
    return min(1.0, float(-(q * np.log2(q)).sum()) / math.log2(len(p)))


@dataclass
class _Choice:
    vertex: int
    candidates: list[int]
    entropy: float


@STRATEGIES.register("cbls")
class CblsStrategy(Strategy):
    """Bayesian choice over free neighbours with an arc histogram learned from the idleness found.

    The prior of a candidate is its running mean idleness at visits, blended with the best free
    neighbour of the candidate; the likelihood is the learned arc histogram. After each decision
    with two or more candidates, the next arrival rewards the arc to the candidate that turned
    out most idle and punishes the least idle one, in proportion to the decision's certainty.
    Shares visits and intentions with SEBS's message.
    """

    Params = CblsParams
    summary = "Concurrent Bayesian Learning: free neighbours, mean-idleness prior, learned arc histogram"

    def __init__(self, params: CblsParams, context: AgentContext) -> None:
        super().__init__(params, context)
        n = context.n
        self.targets = TargetBook(context.team_size, context.agent, context.intention_timeout)
        self.count = np.zeros(n)
        self.mean_idleness = np.zeros(n)
        self.arcs = np.zeros((n, n))
        for u, nbrs in enumerate(context.neighbours):
            self.arcs[u, list(nbrs)] = 1.0
        self.last: _Choice | None = None

    @property
    def arc_weights(self) -> NDArray[np.float64]:
        """The normalised histogram ``h = H / ΣH``."""
        return np.asarray(self.arcs / self.arcs.sum())

    def begin(self, idleness: IdlenessEstimate, vertex: int) -> None:  # noqa: D102
        idleness.visit(vertex, idleness.last_visit[vertex] + self.params.start_offset)
        self.count[vertex] = 1.0

    def _record_visit(self, v: int, idleness_at_visit: float) -> None:
        c = self.count[v]
        self.mean_idleness[v] = (self.mean_idleness[v] * c + idleness_at_visit) / (c + 1)
        self.count[v] = c + 1

    def arrived(self, idleness: IdlenessEstimate, vertex: int, t: float) -> None:  # noqa: D102
        self._record_visit(vertex, float(t - idleness.last_visit[vertex]))

    def receive(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:  # noqa: D102
        for m in inbox.of(Arrive).messages:  # each one a visit at its receipt, in order
            v, t = m.payload.vertex, m.delivered_at
            self._record_visit(v, float(t - idleness.last_visit[v]))
            idleness.visit(v, t)
        self.targets.hear(inbox, Arrive, "next")

    def current_mean(self, idle: NDArray[np.float64]) -> NDArray[np.float64]:
        """``curavg_v = (avgI_v · cnt_v + Î_v) / (cnt_v + 1)``."""
        return np.asarray((self.mean_idleness * self.count + idle) / (self.count + 1))

    def learn(self, idle: NDArray[np.float64]) -> None:
        """Update the arcs of the previous decision from the idleness its candidates have now."""
        last = self.last
        if last is None or len(last.candidates) < 2:
            return
        values = idle[last.candidates]
        hi, lo = values.max(), values.min()
        for v, value in zip(last.candidates, values, strict=True):
            sign = -1.0 if value == lo else (1.0 if value == hi else 0.0)
            self.arcs[last.vertex, v] = np.clip(
                self.arcs[last.vertex, v] + sign * (1.0 - last.entropy), ARC_MIN, ARC_MAX
            )

    def priors(
        self, candidates: list[int], idle: NDArray[np.float64], taken: NDArray[np.bool_]
    ) -> NDArray[np.float64]:
        """Normalised priors of the candidates (uniform if they sum to almost nothing)."""
        cur = self.current_mean(idle)
        out = np.empty(len(candidates))
        w = self.params.neighbour_weight
        for k, v in enumerate(candidates):
            nbrs = self.context.neighbours[v]
            free = [q for q in nbrs if not taken[q]]
            m = max((cur[q] for q in free), default=0.0)
            out[k] = cur[v] if len(nbrs) == 1 or m <= 0.001 else (1 - w) * cur[v] + w * m
        total = out.sum()
        return out / total if total > 0.001 else np.full(len(candidates), 1.0 / len(candidates))

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        u, idle = view.vertex, view.idleness.at(view.time)
        self.learn(idle)
        taken = self.targets.count(self.context.n, view.time) > 0
        candidates = [j for j in view.neighbours if not taken[j]] or list(view.neighbours)
        if len(candidates) == 1:
            self.last = _Choice(u, candidates, 1.0)
            return Decision(candidates[0], [Arrive(u, candidates[0])])
        posterior = self.priors(candidates, idle, taken) * self.arc_weights[u, candidates]
        best = [v for v, p in zip(candidates, posterior, strict=True) if p >= posterior.max() - 1e-12]
        cost = [view.weights[u, v] for v in best]
        target = max((v for v, c in zip(best, cost, strict=True) if c == min(cost)), key=best.index)
        total = posterior.sum()
        p = posterior / total if total > 0 else np.full(len(candidates), 1.0 / len(candidates))
        self.last = _Choice(u, candidates, normalised_entropy(p))
        return Decision(target, [Arrive(u, target)])
