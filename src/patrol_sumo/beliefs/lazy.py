"""Lazy: the prior for the whole run (spec §3.1)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.beliefs.base import BELIEFS, Belief, BeliefContext


@BELIEFS.register("lazy")
class LazyBelief(Belief):
    """Believe the nominal travel times for the whole run; observations are ignored and not sent."""

    summary = "the nominal (no-dynamics) travel times for the whole run"
    shares_observations = False

    def __init__(self, params: Any, context: BeliefContext) -> None:
        super().__init__(params, context)
        self._weights = context.nominal.copy()  # a private copy: nothing can alias the world's matrix
        self._weights.setflags(write=False)

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        return None

    def weights(self, t: float) -> NDArray[np.float64]:  # noqa: D102
        return self._weights
