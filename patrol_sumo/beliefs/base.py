"""The belief interface and registry."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.params import NoParams
from patrol_sumo.registry import Registry


@dataclass(frozen=True)
class Observation:
    """A measured trip time (``OBS`` in the spec): what agents share for their beliefs.

    Attributes:
        edge: The traversed edge ``(from, to)``.
        weight: The measured travel time (s).
        time: When it was measured (s).
    """

    edge: tuple[int, int]
    weight: float
    time: float


@dataclass(frozen=True)
class BeliefContext:
    """What a belief starts from.

    Attributes:
        agent: The agent's index.
        prior: The travel times the agent starts from, ``n × n``, 0 where there is no edge (free-flow
            or nominal times, maybe with noise; the lazy belief keeps them).
        symmetric: Whether the graph is undirected (observations then update both directions).
        rng: The agent's own generator for any random draw of the belief.
        truth: The true current travel times at a time, ``n × n`` (only the omniscient belief may
            read it; by default the prior, i.e. no dynamics).
        future: The trip times a vehicle departing at a time would need, ``n × n``, from the known
            future of the dynamics (only the oracle may read it; ``None`` when the future is unknown).
    """

    agent: int
    prior: NDArray[np.float64]
    symmetric: bool
    rng: np.random.Generator
    truth: Callable[[float], NDArray[np.float64]] | None = None
    future: Callable[[float], NDArray[np.float64]] | None = None


class Belief(ABC):
    """An agent's belief of edge travel times, fed by measured and shared trip times.

    Args:
        params: An instance of :attr:`Params`.
        context: The prior and the graph's shape.
    """

    Params: ClassVar[type[Any]] = NoParams
    #: One line for the catalogue.
    summary: ClassVar[str] = ""
    #: Whether agents should broadcast their measured trip times for this belief.
    shares_observations: ClassVar[bool] = True
    #: Whether it reads ``context.future`` (validation then refuses dynamics with no known future).
    needs_future: ClassVar[bool] = False
    #: Whether it reads ``context.truth`` at its decisions (with traffic: every road's time in SUMO).
    reads_truth: ClassVar[bool] = False

    def __init__(self, params: Any, context: BeliefContext) -> None:
        self.params = params
        self.context = context

    @abstractmethod
    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:
        """Take a measured travel time of ``edge`` (own measurement or received)."""

    def observe_measured(
        self, edge: tuple[int, int], weight: float, measured_at: float, t: float, own: bool
    ) -> None:
        """Take an observation measured at ``measured_at``, received at ``t`` (default: observe at ``t``).

        Override it to fuse observations by the time they were measured rather than received.
        """
        self.observe(edge, weight, t, own)

    def observe_received(self, received: list[tuple[Observation, float]]) -> None:
        """Take teammates' observations, each with the time it was delivered, in delivery order.

        The default hands them to :meth:`observe_measured` one by one; a belief may take them as a
        batch instead, with the same result.
        """
        for obs, delivered_at in received:
            self.observe_measured(obs.edge, obs.weight, obs.time, delivered_at, own=False)

    @abstractmethod
    def weights(self, t: float) -> NDArray[np.float64]:
        """The believed travel times at time ``t`` (``n × n``, 0 where there is no edge).

        Read-only, and a new array whenever a value changed (strategies cache on identity).
        """


class MatrixBelief(Belief):
    """A belief held as one matrix, replaced (copy on write) whenever it changes.

    Args:
        params: An instance of :attr:`Params`.
        context: The prior and the graph's shape.
    """

    def __init__(self, params: Any, context: BeliefContext) -> None:
        super().__init__(params, context)
        prior = context.prior
        # the team shares one read-only prior (an n x n matrix per agent is what large teams ran out
        # of); a belief that changes makes its own copy first (copy on write), so nobody else sees it
        self._weights = prior if not prior.flags.writeable else _frozen(prior.copy())
        self.edge_mask = context.prior > 0

    def weights(self, t: float) -> NDArray[np.float64]:  # noqa: D102
        return self._weights

    def set_weights(self, new: NDArray[np.float64]) -> None:
        """Make ``new`` (a fresh array, not one handed out before) the belief; it is frozen."""
        self._weights = _frozen(new)

    def write_edge(self, w: NDArray[np.float64], edge: tuple[int, int], weight: float) -> None:
        """Write ``weight`` for ``edge`` into ``w`` (both directions on an undirected graph).

        ``w`` must be a copy (``self.weights(t).copy()``), then handed to :meth:`set_weights`.
        """
        u, v = edge
        w[u, v] = weight
        if self.context.symmetric and self.edge_mask[v, u]:
            w[v, u] = weight

    def overwrite(self, edge: tuple[int, int], weight: float) -> None:
        """Replace the belief of ``edge`` by ``weight`` (no-op if it already is)."""
        self._overwrite_all(((edge, weight),))

    def overwrite_many(self, received: list[tuple[Observation, float]]) -> None:
        """:meth:`overwrite` with each observation's weight in turn, copying the matrix at most once."""
        self._overwrite_all((obs.edge, obs.weight) for obs, _ in received)

    def _overwrite_all(self, writes: Iterable[tuple[tuple[int, int], float]]) -> None:
        """Write each ``(edge, weight)`` in turn into one copy, made only if some weight changes."""
        w = self._weights
        changed = False
        symmetric, mask = self.context.symmetric, self.edge_mask
        for edge, weight in writes:
            u, v = edge
            if w[u, v] == weight and (not (symmetric and mask[v, u]) or w[v, u] == weight):
                continue
            if not changed:
                w, changed = w.copy(), True
            self.write_edge(w, edge, weight)
        if changed:
            self.set_weights(w)


def _frozen(a: NDArray[np.float64]) -> NDArray[np.float64]:
    a.setflags(write=False)
    return a


BELIEFS: Registry[Belief] = Registry("belief", "patrol_sumo.beliefs", "patrol_sumo.beliefs.builtin")
