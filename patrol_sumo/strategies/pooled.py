"""Strategies that pool idleness tables and avoid others' targets (MNS family, spec §2.3 step 5)."""

from __future__ import annotations

from abc import abstractmethod

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Inbox, Message
from patrol_sumo.strategies.base import AgentContext, Decision, DecisionView, IdlenessEstimate, Strategy
from patrol_sumo.strategies.messages import GoingTo, IdleTable, TargetBook, pool_idleness
from patrol_sumo.strategies.paths import ShortestPaths

#: Subtracted from a vertex's priority once per other agent heading there.
TARGET_PENALTY = 9999.0
#: Priority MAGESim gives every vertex that is not a neighbour (see :func:`coordinate`).
NOT_A_NEIGHBOUR = -99999.0


def normalised_features(idleness: NDArray[np.float64], distances: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(ι, δ)`` per vertex: idleness and shortest-path distance, each divided by its maximum.

    A zero maximum gives all-zero features; unreachable vertices count as the farthest reachable one.
    """
    return with_idleness(idleness, normalised_distances(distances))


def with_idleness(idleness: NDArray[np.float64], delta: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(ι, δ)`` from the idleness and the already normalised distances ``δ``."""
    out = np.empty((len(delta), 2))
    out[:, 1] = delta
    imax = float(idleness.max())
    if imax > 0:
        np.divide(idleness, imax, out=out[:, 0])
    else:
        out[:, 0] = 0.0
    return out


def normalised_distances(distances: NDArray[np.float64]) -> NDArray[np.float64]:
    """``δ`` of :func:`normalised_features`: distances over their maximum, unreachable as the farthest."""
    d = np.asarray(distances, dtype=float)
    finite = np.isfinite(d)
    if not finite.all():
        d = d.copy()
        d[~finite] = d[finite].max() if finite.any() else 0.0
    dmax = float(d.max())
    return d / dmax if dmax > 0 else np.zeros(len(d))


def coordinate(
    priority: NDArray[np.float64], neighbours: tuple[int, ...], targeted: NDArray[np.int64]
) -> int:
    """Penalise others' targets, keep only neighbours, take the first maximum by vertex id.

    MAGESim sets non-neighbours to :data:`NOT_A_NEIGHBOUR` and takes the argmax over all vertices.
    That is the same choice as the argmax over the neighbours alone whenever a neighbour scores
    above it, which holds unless ten or more teammates target every neighbour; then MAGESim would
    pick a vertex that is not a neighbour (or the agent's own), so the choice stays among the
    neighbours here (large teams, e.g. 5,000 agents on 200 vertices, reach that case).
    """
    return choose_neighbour(priority, neighbours, targeted[list(neighbours)])


def choose_neighbour(
    priority: NDArray[np.float64], neighbours: tuple[int, ...], targeted: NDArray[np.int64]
) -> int:
    """:func:`coordinate` with ``targeted`` counted at the neighbours only (``neighbours[k]``'s at k)."""
    y = priority[list(neighbours)] - TARGET_PENALTY * targeted
    return neighbours[int(y.argmax())]  # the method: np.argmax's dispatch costs more than the argmax


class PooledTableStrategy(Strategy):
    """Base: share the whole idleness table and the next target on every decision.

    Receivers pool tables by minimum and remember each sender's target; the decision is the
    neighbour of highest priority after the coordination penalties. Subclasses give the priority.
    """

    def __init__(self, params: object, context: AgentContext) -> None:
        super().__init__(params, context)
        self.targets = TargetBook(context.team_size, context.agent, context.intention_timeout)
        self.paths = ShortestPaths()
        self._delta_of: tuple[NDArray[np.float64] | None, dict[int, NDArray[np.float64]]] = (None, {})

    def receive(self, message: Message, idleness: IdlenessEstimate) -> None:  # noqa: D102
        p = message.payload
        if isinstance(p, IdleTable):
            pool_idleness(idleness, message)
        elif isinstance(p, GoingTo):
            self.targets.announce(message.sender, p.target, message.sent_at)

    def receive_inbox(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:  # noqa: D102
        if self.receive_is_overridden_below(PooledTableStrategy):
            super().receive_inbox(inbox, idleness)
            return
        # as receive() per message: pooling by maximum of last visits is one maximum over all tables
        tables = []
        targets, times = self.targets.targets, self.targets.times
        for m in inbox.messages:  # never this agent's own: the bus does not deliver those
            p = m.payload
            kind = type(p)
            if kind is IdleTable:
                tables.append(p.last_visits(m.sent_at))
            elif kind is GoingTo:
                targets[m.sender] = p.target
                times[m.sender] = m.sent_at
            else:
                self.receive(m, idleness)
        if tables:
            pooled = tables[0] if len(tables) == 1 else np.maximum.reduce(tables)
            np.maximum(idleness.last_visit, pooled, out=idleness.last_visit)

    @abstractmethod
    def priorities(self, view: DecisionView) -> NDArray[np.float64]:
        """Priority of every vertex (higher is better)."""

    def features(self, view: DecisionView) -> NDArray[np.float64]:
        """``(ι, δ)`` of every vertex from the agent's idleness and believed distances."""
        # δ depends only on the belief matrix and the vertex: kept per vertex until the matrix changes
        if view.weights is not self._delta_of[0]:
            self._delta_of = (view.weights, {})
        delta = self._delta_of[1].get(view.vertex)
        if delta is None:
            d = self.paths.distances(view.weights, view.vertex)
            delta = self._delta_of[1][view.vertex] = normalised_distances(d)
        return with_idleness(view.idleness.at(view.time), delta)

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        y = self.priorities(view)
        target = choose_neighbour(y, view.neighbours, self.targets.count_at(view.neighbours, view.time))
        return Decision(target, [IdleTable.of(view.idleness, view.time), GoingTo(target)])
