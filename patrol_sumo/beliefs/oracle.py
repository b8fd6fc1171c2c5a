"""Oracle: the trip time a vehicle departing now will actually need (a bound, not a method)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.beliefs.base import BELIEFS, Belief, BeliefContext


@dataclass(frozen=True)
class OracleParams:
    """The oracle has no parameters."""


@BELIEFS.register("oracle")
class OracleBelief(Belief):
    """Hand the strategy, at each decision, the trip time of every edge for a departure now.

    It integrates the profile's future speed factors over the trip (see
    :class:`~patrol_sumo.run.truth.TripOracle`), so it knows what omniscient does not: how the
    speed changes while the vehicle is on the edge. Only defined where the future is known (a
    generated or replayed profile); with background traffic the scenario is refused.
    """

    Params = OracleParams
    summary = "the trip time a vehicle departing now will need, from the profile's future; a bound"
    shares_observations = False
    needs_future = True  # a traffic run has no known future: validation refuses it

    def __init__(self, params: OracleParams, context: BeliefContext) -> None:
        super().__init__(params, context)
        prior = context.prior.copy()
        prior.setflags(write=False)
        self._future = context.future or (lambda t: prior)

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        return None

    def weights(self, t: float) -> NDArray[np.float64]:  # noqa: D102
        return np.asarray(self._future(t))
