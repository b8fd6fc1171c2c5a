"""An agent: idleness estimate + belief + strategy, deciding on every arrival."""

from __future__ import annotations

import numpy as np

from patrol_sumo.agents.contract import bad_decision, bad_weights, describe, raised, trusted
from patrol_sumo.beliefs.base import Belief, Observation
from patrol_sumo.comms import CommsBus
from patrol_sumo.errors import PluginError
from patrol_sumo.strategies.base import AgentContext, Decision, DecisionView, Strategy
from patrol_sumo.strategies.books import IdlenessEstimate

#: Marks a belief of patrol-sumo's own, whose weights are not checked (its tests hold them).
_TRUSTED = object()


class Agent:
    """One patrol agent.

    Args:
        context: What it knows from the start (index, team size, topology, own generator).
        strategy: Its strategy.
        belief: Its belief of edge travel times.
        bus: The comms bus it sends on and reads from.
    """

    def __init__(self, context: AgentContext, strategy: Strategy, belief: Belief, bus: CommsBus) -> None:
        self.context = context
        self.index = context.agent
        self.strategy = strategy
        self.belief = belief
        self.bus = bus
        self.idleness = IdlenessEstimate(context.n)
        self.vertex = -1
        #: ``(believed, measured)`` trip time of each own trip along an edge, believed when it was chosen
        self.predictions: list[tuple[float, float]] = []
        self._believed: tuple[int, int, float] | None = None
        # the patrol edges, to check the weights a plug-in belief hands over (once per array)
        n = context.n
        self._edges = np.array(
            [u * n + v for u, out in enumerate(context.neighbours) for v in out], dtype=np.int64
        )
        self._checked: object = None if not trusted(belief) else _TRUSTED

    def begin(self, vertex: int, t: float) -> int:
        """Stand at ``vertex`` at the start and return the first target.

        Raises:
            PluginError: If the strategy or belief breaks its contract, or raises.
        """
        try:
            self._read_inbox(t)
            self.vertex = vertex
            self.idleness.visit(vertex, t)
            self.strategy.begin(self.idleness, vertex)
            return self._decide(t, vertex, vertex)
        except PluginError:
            raise
        except Exception as exc:
            raise self._raised(exc, t, vertex) from exc

    def arrive(self, vertex: int, from_vertex: int, t: float, trip_time: float, measured: bool = True) -> int:
        """Handle an arrival and return the next target.

        Order as in the reference model (spec §0.1): read the inbox, record the visit, share and
        learn from the measured trip time, then decide. An interrupted trip (``measured=False``: a
        breakdown on the way) teaches the belief nothing.

        Raises:
            PluginError: If the strategy or belief breaks its contract, or raises.
        """
        try:
            return self._arrive(vertex, from_vertex, t, trip_time, measured)
        except PluginError:
            raise
        except Exception as exc:
            raise self._raised(exc, t, vertex) from exc

    def _raised(self, exc: Exception, t: float, vertex: int) -> Exception:
        """``exc`` as the plug-in error of the strategy or belief it came from (itself if neither)."""
        found = raised(exc, {"strategy": self.strategy, "belief": self.belief}, t, self.index, vertex)
        return found if found is not None else exc

    def _arrive(self, vertex: int, from_vertex: int, t: float, trip_time: float, measured: bool) -> int:
        self._read_inbox(t)
        self.vertex = vertex
        self.strategy.arrived(self.idleness, vertex, t)
        self.idleness.visit(vertex, t)
        if from_vertex != vertex and measured:
            edge = (from_vertex, vertex)
            if self._believed is not None and self._believed[:2] == edge:
                self.predictions.append((self._believed[2], trip_time))
            if self.belief.shares_observations:
                self.bus.broadcast(self.index, t, Observation(edge, trip_time, t))
            self.belief.observe(edge, trip_time, t, own=True)
        return self._decide(t, vertex, from_vertex)

    def _read_inbox(self, t: float) -> None:
        inbox = self.bus.collect(self.index, t)
        if not len(inbox):
            return
        # beliefs and strategies keep separate state, so each may take its messages on its own
        rest = inbox
        if inbox.may_hold(Observation):  # never, where the belief shares nothing (lazy, omniscient)
            observed, rest = inbox.split(Observation)
            if len(observed):
                self.belief.observe_received([(m.payload, m.delivered_at) for m in observed.messages])
        self.strategy.receive(rest, self.idleness)

    def _decide(self, t: float, vertex: int, previous: int) -> int:
        weights = self.belief.weights(t)
        if weights is not self._checked and self._checked is not _TRUSTED:  # a plug-in's new array
            wrong = bad_weights(weights, self._edges, self.context.n)
            if wrong is not None:
                raise PluginError(describe("belief", self.belief), t, self.index, vertex, wrong)
            self._checked = weights
        neighbours = self.context.neighbours[vertex]
        view = DecisionView(
            time=t,
            vertex=vertex,
            previous=previous,
            neighbours=neighbours,
            idleness=self.idleness,
            weights=weights,
        )
        decision = self.strategy.decide(view)
        if type(decision) is not Decision or decision.target not in neighbours:
            wrong = bad_decision(decision, neighbours, vertex)
            if wrong is not None:
                raise PluginError(describe("strategy", self.strategy), t, self.index, vertex, wrong)
        for payload in decision.messages:
            self.bus.broadcast(self.index, t, payload)
        believed = float(view.weights.item(vertex, decision.target))
        self._believed = (vertex, decision.target, believed) if believed > 0 else None
        return decision.target
