"""The belief interface and registry."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.params import NoParams
from patrol_sumo.registry import Registry


@dataclass(frozen=True)
class BeliefContext:
    """What a belief starts from.

    Attributes:
        agent: The agent's index.
        nominal: Nominal travel times, ``n × n``, 0 where there is no edge (the prior).
        symmetric: Whether the graph is undirected (observations then update both directions).
        rng: The agent's own generator for any random draw of the belief.
        truth: The true current travel times at a time, ``n × n`` (only the omniscient belief may
            read it; by default the prior, i.e. no dynamics).
    """

    agent: int
    nominal: NDArray[np.float64]
    symmetric: bool
    rng: np.random.Generator
    truth: Callable[[float], NDArray[np.float64]] | None = None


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

    def __init__(self, params: Any, context: BeliefContext) -> None:
        self.params = params
        self.context = context

    @abstractmethod
    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:
        """Take a measured travel time of ``edge`` (own measurement or received)."""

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
        self._weights = _frozen(context.nominal.copy())  # a private copy: nothing aliases the prior
        self.edge_mask = context.nominal > 0

    def weights(self, t: float) -> NDArray[np.float64]:  # noqa: D102
        return self._weights

    def _replace(self, new: NDArray[np.float64]) -> None:
        self._weights = _frozen(new)

    def _write(self, w: NDArray[np.float64], edge: tuple[int, int], weight: float) -> None:
        """Write an observation into ``w`` (both directions on an undirected graph)."""
        u, v = edge
        w[u, v] = weight
        if self.context.symmetric and self.edge_mask[v, u]:
            w[v, u] = weight

    def overwrite(self, edge: tuple[int, int], weight: float) -> None:
        """Replace the belief of ``edge`` by ``weight`` (no-op if it already is)."""
        u, v = edge
        w = self._weights
        both = self.context.symmetric and self.edge_mask[v, u]
        if w[u, v] == weight and (not both or w[v, u] == weight):
            return
        w = self._weights.copy()
        self._write(w, edge, weight)
        self._replace(w)


def _frozen(a: NDArray[np.float64]) -> NDArray[np.float64]:
    a.setflags(write=False)
    return a


BELIEFS: Registry[Belief] = Registry("belief", "patrol_sumo.beliefs", "patrol_sumo.beliefs.builtin")
