"""The belief interface and registry."""

from __future__ import annotations

from abc import ABC, abstractmethod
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
    """

    agent: int
    nominal: NDArray[np.float64]
    symmetric: bool
    rng: np.random.Generator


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
        """The believed travel times at time ``t`` (``n × n``, 0 where there is no edge)."""


BELIEFS: Registry[Belief] = Registry("belief", "patrol_sumo.beliefs", "patrol_sumo.beliefs.builtin")
