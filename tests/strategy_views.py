"""Hand-built graphs and decision views for strategy unit tests (no SUMO)."""

from __future__ import annotations

from typing import Any

import numpy as np

from patrol_sumo.comms import Inbox
from patrol_sumo.strategies import AgentContext, DecisionView, IdlenessEstimate, Strategy


def weights_of(n: int, edges: dict[tuple[int, int], float]) -> np.ndarray:
    """A symmetric weight matrix from undirected edges."""
    w = np.zeros((n, n))
    for (u, v), x in edges.items():
        w[u, v] = w[v, u] = x
    w.setflags(write=False)
    return w


def neighbours_of(w: np.ndarray) -> tuple[tuple[int, ...], ...]:
    return tuple(tuple(int(v) for v in np.flatnonzero(row > 0)) for row in w)


def build(cls: type[Strategy], w: np.ndarray, params: Any = None, agent: int = 0, team: int = 4) -> Strategy:
    ctx = AgentContext(agent, team, neighbours_of(w), np.zeros((len(w), 2)), np.random.default_rng(0))
    return cls(params if params is not None else cls.Params(), ctx)


def view(w: np.ndarray, at: int, idle: dict[int, float], t: float = 100.0) -> DecisionView:
    """Agent at ``at`` at time ``t`` with the given idleness (others 0)."""
    est = IdlenessEstimate(len(w))
    est.last_visit[:] = t
    for v, value in idle.items():
        est.set(v, value, t)
    return DecisionView(t, at, at, neighbours_of(w)[at], est, w)


class Team:
    """A team of strategies on one bus, each with its idleness estimate (for comparing receipt paths)."""

    def __init__(
        self, make: Any, team: int, n: int, nbrs: tuple[tuple[int, ...], ...], timeout: float
    ) -> None:
        from patrol_sumo.comms import CommsBus

        contexts = [
            AgentContext(a, team, nbrs, np.zeros((n, 2)), np.random.default_rng(a), timeout)
            for a in range(team)
        ]
        self.bus = CommsBus(team)
        self.strategies = [make(c) for c in contexts]
        self.estimates = [IdlenessEstimate(n) for _ in contexts]


def arrive_in_both(fast: Team, slow: Team, a: int, t: float, v: int, payloads: Any, kind: type) -> bool:
    """Agent ``a`` arrives at ``v`` at ``t`` in both teams, as an agent does: it reads its inbox,
    ``fast`` the whole inbox at once and ``slow`` each message as an inbox of its own, then
    visits ``v`` and broadcasts ``payloads(estimate, t)``. Returns whether ``fast`` was offered a
    digest of ``kind``."""
    offered = False
    for team in (fast, slow):
        inbox, strategy, est = team.bus.collect(a, t), team.strategies[a], team.estimates[a]
        if team is fast:
            offered = inbox.digest(kind) is not None
            strategy.receive(inbox, est)
        else:
            for m in inbox.messages:
                strategy.receive(Inbox.holding([m]), est)
        est.visit(v, t)
        for payload in payloads(est, t):
            team.bus.broadcast(a, t, payload)
    return offered
