"""The strategy interface, what a strategy sees, and the strategy registry."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Inbox, Message
from patrol_sumo.params import NoParams
from patrol_sumo.registry import Registry


class IdlenessEstimate:
    """An agent's idleness estimates, stored as believed last-visit times.

    ``Î_v(t) = t - last_visit[v]``. All vertices start as last visited at time 0, so every
    estimate starts at 0 (spec §0.1: vertices are not "never visited = ∞").

    Args:
        n: Number of vertices.
        t0: Time of the start.
    """

    def __init__(self, n: int, t0: float = 0.0) -> None:
        self.last_visit: NDArray[np.float64] = np.full(n, t0, dtype=float)

    def at(self, t: float) -> NDArray[np.float64]:
        """The estimates ``Î(t)`` for all vertices (a new array)."""
        return t - self.last_visit

    def visit(self, v: int, t: float) -> None:
        """Record a visit of ``v`` at ``t`` (``Î_v(t) = 0``)."""
        self.last_visit[v] = t

    def set(self, v: int, idleness: float, t: float) -> None:
        """Set ``Î_v(t) = idleness``."""
        self.last_visit[v] = t - idleness


@dataclass(frozen=True)
class AgentContext:
    """What an agent knows from the start.

    Attributes:
        agent: This agent's index.
        team_size: Number of agents (R).
        neighbours: Out-neighbours of every vertex, ascending.
        positions: Vertex positions in metres, ``(n, 2)``.
        rng: This agent's own random generator (seeded from the run seed).
        intention_timeout: How long a teammate's announced intention counts (s; ``inf``: until
            replaced), so that a silent teammate stops blocking vertices.
    """

    agent: int
    team_size: int
    neighbours: tuple[tuple[int, ...], ...]
    positions: NDArray[np.float64]
    rng: np.random.Generator
    intention_timeout: float = float("inf")

    @property
    def n(self) -> int:
        """Number of vertices."""
        return len(self.neighbours)


@dataclass(slots=True)
class DecisionView:
    """What the agent knows when it decides, at a vertex.

    Attributes:
        time: Current time (s).
        vertex: The vertex the agent stands on.
        previous: The vertex it came from (equal to ``vertex`` at the start).
        neighbours: Out-neighbours of ``vertex``, ascending.
        idleness: The agent's idleness estimates (strategies may update them).
        weights: Believed travel times, ``n × n``, 0 where there is no edge. Read-only; a belief
            hands out a new array whenever its values change, so strategies may cache what they
            derive from it (shortest paths, tensors) keyed on the array's identity.
    """

    time: float
    vertex: int
    previous: int
    neighbours: tuple[int, ...]
    idleness: IdlenessEstimate
    weights: NDArray[np.float64]


@dataclass(slots=True)
class Decision:
    """Where to go next and what to tell the others.

    Attributes:
        target: The next vertex.
        messages: Payloads to broadcast.
    """

    target: int
    messages: list[Any] = field(default_factory=list)


class Strategy(ABC):
    """A patrol strategy: decides the next vertex on every arrival.

    Subclasses set :attr:`Params` to a frozen dataclass of their parameters (with defaults and an
    ``Attributes:`` docstring) and register with ``@STRATEGIES.register("name")``.

    Args:
        params: An instance of :attr:`Params`.
        context: What the agent knows from the start.
    """

    Params: ClassVar[type[Any]] = NoParams
    #: One line for the catalogue.
    summary: ClassVar[str] = ""

    def __init__(self, params: Any, context: AgentContext) -> None:
        self.params = params
        self.context = context

    def begin(self, idleness: IdlenessEstimate, vertex: int) -> None:  # noqa: B027 (optional hook)
        """Called once at time 0 with the start vertex, before the first decision."""

    def arrived(self, idleness: IdlenessEstimate, vertex: int, t: float) -> None:  # noqa: B027 (optional hook)
        """Called on every own arrival at ``vertex``, before its idleness estimate is reset."""

    @abstractmethod
    def decide(self, view: DecisionView) -> Decision:
        """Choose the next vertex."""

    def receive(self, message: Message, idleness: IdlenessEstimate) -> None:  # noqa: B027 (optional hook)
        """Handle a message from another agent (default: ignore it)."""

    def receive_inbox(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:
        """Handle everything read at once, oldest first (default: :meth:`receive` for each message).

        Override it to merge an inbox with array operations (see :class:`~patrol_sumo.comms.Inbox`);
        the result must be the same as receiving the messages one by one.
        """
        if type(self).receive is Strategy.receive:
            return
        for message in inbox.messages:
            self.receive(message, idleness)

    def receive_is_overridden_below(self, owner: type[Any]) -> bool:
        """Whether a subclass of ``owner`` redefines :meth:`receive`.

        A ``receive_inbox`` that inlines ``owner.receive`` must then hand the messages to
        :meth:`receive` one by one (``Strategy.receive_inbox``), or the subclass would never see them.
        """
        return type(self).receive is not owner.receive

    def argmax_random_ties(
        self, candidates: tuple[int, ...], scores: NDArray[np.float64] | list[float]
    ) -> int:
        """The candidate with the highest score, ties broken uniformly with the agent's generator."""
        best: list[int] | NDArray[np.intp]
        if len(scores) <= 16:  # a few neighbours: plain floats (the same comparisons) beat numpy calls
            values = scores if isinstance(scores, list) else scores.tolist()
            floor = max(values) - 1e-12
            best = [i for i, s in enumerate(values) if s >= floor]
        else:
            array = np.asarray(scores)
            best = np.flatnonzero(array >= array.max() - 1e-12)
        if len(best) == 1:
            return candidates[int(best[0])]
        # Generator.choice(best) draws exactly this index (integers(0, len, dtype=int64)), at a
        # fifth of the cost
        return candidates[int(best[self.context.rng.integers(0, len(best), dtype=np.int64)])]


def first_maximum(values: list[float]) -> int:
    """``numpy.argmax`` of a few floats: the index of the first maximum, or of the first NaN."""
    total = sum(values)  # NaN if any is (or infinities cancel): then numpy's argmax decides
    return values.index(max(values)) if total == total else int(np.argmax(values))


STRATEGIES: Registry[Strategy] = Registry(
    "strategy", "patrol_sumo.strategies", "patrol_sumo.strategies.builtin"
)
