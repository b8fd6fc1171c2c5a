"""Omniscient: the true current travel time of every edge (spec §3.6)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.beliefs.base import BELIEFS, Belief, BeliefContext


@dataclass(frozen=True)
class OmniscientParams:
    """Parameters of the omniscient belief.

    Attributes:
        scale_free: Divide the truth by its mean ratio to the prior over the edges, so that what
            slows every edge alike (a city-wide rush hour) does not show, only which edges are
            slower than the others (a diagnostic: it isolates strategies that react to the overall
            scale of the times).
    """

    scale_free: bool = False


@BELIEFS.register("omniscient")
class OmniscientBelief(Belief):
    """Know the true current travel time of every edge at every decision (an upper bound, not a method).

    The truth is the profile's instantaneous speed (free-flow time at the current factor), or the
    simulator's current edge travel times when congestion comes from traffic.
    """

    Params = OmniscientParams
    summary = "the true current travel time of every edge (from the profile or SUMO); a bound"
    shares_observations = False
    reads_truth = True

    def __init__(self, params: OmniscientParams, context: BeliefContext) -> None:
        super().__init__(params, context)
        prior = context.prior.copy()
        prior.setflags(write=False)
        self._truth = context.truth or (lambda t: prior)
        self._mask = prior > 0
        self._scaled: tuple[object, NDArray[np.float64]] | None = None

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        return None

    def weights(self, t: float) -> NDArray[np.float64]:  # noqa: D102
        truth = np.asarray(self._truth(t))
        if not self.params.scale_free:
            return truth
        if self._scaled is None or self._scaled[0] is not truth:  # the same array while the truth holds
            prior = self.context.prior
            scale = float((truth[self._mask] / prior[self._mask]).mean())
            w = truth / scale
            w.setflags(write=False)
            self._scaled = (truth, w)
        return self._scaled[1]
