"""Omniscient: the true current travel time of every edge (spec §3.6)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.beliefs.base import BELIEFS, Belief, BeliefContext


@BELIEFS.register("omniscient")
class OmniscientBelief(Belief):
    """Know the true current travel time of every edge at every decision (an upper bound, not a method).

    The truth is the profile's instantaneous speed (free-flow time at the current factor), or the
    simulator's current edge travel times when congestion comes from traffic.
    """

    summary = "the true current travel time of every edge (from the profile or SUMO); a bound"
    shares_observations = False

    def __init__(self, params: Any, context: BeliefContext) -> None:
        super().__init__(params, context)
        prior = context.prior.copy()
        prior.setflags(write=False)
        self._truth = context.truth or (lambda t: prior)

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        return None

    def weights(self, t: float) -> NDArray[np.float64]:  # noqa: D102
        return np.asarray(self._truth(t))
