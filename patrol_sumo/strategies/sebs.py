"""SEBS: State Exchange Bayesian Strategy (Portugal & Rocha 2013), MAGESim semantics (spec §2.1)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Literal

import numpy as np

from patrol_sumo.comms import Inbox
from patrol_sumo.params import POSITIVE, Range
from patrol_sumo.strategies.base import (
    STRATEGIES,
    AgentContext,
    Decision,
    DecisionView,
    Strategy,
    first_maximum,
)
from patrol_sumo.strategies.books import IdlenessEstimate, TargetBook
from patrol_sumo.strategies.messages import Arrive

Variant = Literal["magesim", "patrolling_sim"]


@dataclass(frozen=True)
class SebsParams:
    """Parameters of SEBS.

    Attributes:
        g1: Posterior floor G1 (value at zero gain).
        g2: Gain G2 at which the posterior saturates at 1.
        variant: ``"magesim"`` (F applied for every intention count, first maximum wins, a received
            visit counts from its send time) or ``"patrolling_sim"`` (F(0) = 1, random ties, a received
            visit counts from its receipt).
    """

    g1: Annotated[float, Range(gt=0, lt=1)] = 0.1
    g2: Annotated[float, POSITIVE] = 100.0
    variant: Variant = "magesim"


def sebs_posterior(gain: float, g1: float = 0.1, g2: float = 100.0) -> float:
    """The prior-like term ``P = G1^(1 - g/G2)``, saturating at 1 for ``g >= G2``."""
    if gain >= g2:
        return 1.0
    return g1 * math.exp((gain / g2) * math.log(1.0 / g1))


def intention_factor(count: int, team_size: int, variant: Variant = "magesim") -> float:
    """``F(c) = 2^(R-c) / (2^R - 1)``; the patrolling_sim variant has ``F(0) = 1``."""
    if count == 0 and variant == "patrolling_sim":
        return 1.0
    if team_size < 1000:
        return float(2.0 ** (team_size - count) / (2.0**team_size - 1.0))
    # 2**R overflows a float from R = 1024: the same value as 2**-c / (1 - 2**-R), which is 2**-c here
    return float(2.0 ** (-count) / (1.0 - 2.0 ** (-team_size)))


@STRATEGIES.register("sebs")
class SebsStrategy(Strategy):
    """SEBS: score neighbours by idleness gain per believed edge time, discounted by intentions.

    The discount counts the other agents that announced the neighbour as their next vertex; the
    agent broadcasts ``ARRIVE_SEBS`` on every decision, dead ends included.
    """

    Params = SebsParams
    summary = "State Exchange Bayesian Strategy: idleness gain per believed edge time, shared intentions"

    def __init__(self, params: SebsParams, context: AgentContext) -> None:
        super().__init__(params, context)
        # the last announced next vertex of each teammate (-1 unknown), forgotten after the timeout
        self.intent = TargetBook(context.team_size, context.agent, context.intention_timeout)
        self._factors: dict[int, float] = {}  # F(c) by intention count, computed on first use

    def receive(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:  # noqa: D102
        # MAGESim writes 1 s on receipt to undo its one-tick latency: the visit happened at the send time
        at = "sent_at" if self.params.variant == "magesim" else "delivered_at"
        idleness.hear_visits(inbox, Arrive, "vertex", at)
        self.intent.hear(inbox, Arrive, "next")

    def scores(self, view: DecisionView) -> list[float]:
        """``S_j = P(g_j) · F(c_j)`` for each neighbour j of the current vertex."""
        t, nbrs = view.time, view.neighbours
        # the neighbours' entries read one by one as Python floats (item()): the same IEEE operations
        # as on numpy's scalars at half the cost; a fancy index of a few entries costs more than it saves
        last, weight = view.idleness.last_visit.item, view.weights[view.vertex].item
        # this agent's own entry is always -1, so it never counts itself
        counts = self.intent.counts_at(nbrs, t)
        p, factors = self.params, self._factors
        out = []
        for k, j in enumerate(nbrs):
            w, idle = weight(j), t - last(j)
            # numpy's x / 0 (inf or nan, as a float64 scalar gives) where Python would raise
            gain = idle / w if w != 0 else float(np.float64(idle) / np.float64(w))
            c = counts[k]
            f = factors.get(c)
            if f is None:
                f = factors[c] = intention_factor(c, self.context.team_size, p.variant)
            out.append(sebs_posterior(gain, p.g1, p.g2) * f)
        return out

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        nbrs = view.neighbours
        if len(nbrs) == 1:
            target = nbrs[0]
        elif self.params.variant == "magesim":
            target = nbrs[first_maximum(self.scores(view))]  # first maximum in neighbour order
        else:
            target = self.argmax_random_ties(nbrs, self.scores(view))
        return Decision(target, [Arrive(view.vertex, target)])


#: patrolling_sim's G2 for GBS on the grid map, by team size, in pixel-cost units.
GBS_G2_GRID = {1: 20.54, 2: 17.70, 4: 11.15, 6: 10.71, 8: 10.29, 12: 9.13}


def gbs_table_g2(team_size: int, cost_unit: float) -> float:
    """G2 from the grid table for the largest listed team size not above ``team_size``, in our units.

    patrolling_sim divides idleness by the edge cost in pixels, we by the travel time in seconds;
    at 1 m/s that is a factor of ``1 / cost_unit`` (metres per pixel).
    """
    listed = max((r for r in GBS_G2_GRID if r <= team_size), default=1)
    return GBS_G2_GRID[listed] / cost_unit


@dataclass(frozen=True)
class GbsParams:
    """Parameters of GBS.

    Attributes:
        g1: Posterior floor G1.
        g2: Saturation gain G2; unset takes patrolling_sim's grid table for the team size.
        cost_unit: Metres per edge-cost unit of the G2 table (0.075: the grid map's resolution).
    """

    g1: Annotated[float, Range(gt=0, lt=1)] = 0.1
    g2: Annotated[float, POSITIVE] | None = None
    cost_unit: Annotated[float, POSITIVE] = 0.075


@STRATEGIES.register("gbs")
class GbsStrategy(Strategy):
    """GBS: SEBS's posterior on own idleness per believed edge time, without messages or intentions."""

    Params = GbsParams
    summary = "Greedy Bayesian Strategy: SEBS posterior on own visits only, no communication, random ties"

    def __init__(self, params: GbsParams, context: AgentContext) -> None:
        super().__init__(params, context)
        self.g2 = params.g2 if params.g2 is not None else gbs_table_g2(context.team_size, params.cost_unit)

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        idle = view.idleness.at(view.time)
        scores = np.array(
            [
                sebs_posterior(idle[j] / view.weights[view.vertex, j], self.params.g1, self.g2)
                for j in view.neighbours
            ]
        )
        return Decision(self.argmax_random_ties(view.neighbours, scores))
