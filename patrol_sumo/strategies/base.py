"""The strategy interface, what a strategy sees, and the strategy registry."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Inbox
from patrol_sumo.params import NoParams
from patrol_sumo.registry import Registry
from patrol_sumo.strategies.books import IdlenessEstimate

#: Up to this many neighbours, scores are compared as Python floats (the same comparisons as
#: numpy's, without the cost of its calls).
SCORES_AS_FLOATS_UP_TO = 16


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

    def receive(self, inbox: Inbox, idleness: IdlenessEstimate) -> None:  # noqa: B027 (optional hook)
        """Take in what the agent read from its teammates, oldest first (default: ignore it).

        Called before each decision with every message delivered since the last one. Keep what the
        messages say in the books (:class:`IdlenessEstimate`'s ``hear_visits`` and
        ``pool_tables``, :class:`~patrol_sumo.strategies.books.TargetBook`'s ``hear``), which
        merge a whole inbox at once; or read ``inbox.messages`` (or ``inbox.of(MyPayload)``) in a
        loop.
        """

    def argmax_random_ties(
        self, candidates: tuple[int, ...], scores: NDArray[np.float64] | list[float]
    ) -> int:
        """The candidate with the highest score, ties broken uniformly with the agent's generator."""
        best: list[int] | NDArray[np.intp]
        if len(scores) <= SCORES_AS_FLOATS_UP_TO:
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
