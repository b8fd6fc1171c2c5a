"""Strategies that pool idleness tables and avoid others' targets (MNS family, spec §2.3 step 5)."""

from __future__ import annotations

from abc import abstractmethod

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Message
from patrol_sumo.strategies.base import AgentContext, Decision, DecisionView, IdlenessEstimate, Strategy
from patrol_sumo.strategies.messages import GoingTo, IdleTable, TargetBook, pool_idleness
from patrol_sumo.strategies.paths import ShortestPaths

#: Subtracted from a vertex's priority once per other agent heading there.
TARGET_PENALTY = 9999.0
#: Priority given to every vertex that is not a neighbour.
NOT_A_NEIGHBOUR = -99999.0


def normalised_features(idleness: NDArray[np.float64], distances: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(ι, δ)`` per vertex: idleness and shortest-path distance, each divided by its maximum.

    A zero maximum gives all-zero features; unreachable vertices count as the farthest reachable one.
    """
    d = np.asarray(distances, dtype=float).copy()
    finite = np.isfinite(d)
    d[~finite] = d[finite].max() if finite.any() else 0.0
    imax, dmax = float(idleness.max()), float(d.max())
    iota = idleness / imax if imax > 0 else np.zeros_like(idleness)
    delta = d / dmax if dmax > 0 else np.zeros_like(d)
    return np.stack([iota, delta], axis=1)


def coordinate(
    priority: NDArray[np.float64], neighbours: tuple[int, ...], targeted: NDArray[np.int64]
) -> int:
    """Penalise others' targets, keep only neighbours, take the first maximum by vertex id."""
    y = priority - TARGET_PENALTY * targeted
    masked = np.full_like(y, NOT_A_NEIGHBOUR)
    idx = list(neighbours)
    masked[idx] = y[idx]
    return int(np.argmax(masked))


class PooledTableStrategy(Strategy):
    """Base: share the whole idleness table and the next target on every decision.

    Receivers pool tables by minimum and remember each sender's target; the decision is the
    neighbour of highest priority after the coordination penalties. Subclasses give the priority.
    """

    def __init__(self, params: object, context: AgentContext) -> None:
        super().__init__(params, context)
        self.targets = TargetBook(context.team_size, context.agent, context.intention_timeout)
        self.paths = ShortestPaths()

    def receive(self, message: Message, idleness: IdlenessEstimate) -> None:  # noqa: D102
        p = message.payload
        if isinstance(p, IdleTable):
            pool_idleness(idleness, message)
        elif isinstance(p, GoingTo):
            self.targets.announce(message.sender, p.target, message.sent_at)

    @abstractmethod
    def priorities(self, view: DecisionView) -> NDArray[np.float64]:
        """Priority of every vertex (higher is better)."""

    def features(self, view: DecisionView) -> NDArray[np.float64]:
        """``(ι, δ)`` of every vertex from the agent's idleness and believed distances."""
        return normalised_features(
            view.idleness.at(view.time), self.paths.distances(view.weights, view.vertex)
        )

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        y = self.priorities(view)
        target = coordinate(y, view.neighbours, self.targets.count(self.context.n, view.time))
        return Decision(target, [IdleTable.of(view.idleness, view.time), GoingTo(target)])
