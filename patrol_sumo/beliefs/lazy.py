"""Lazy: the prior for the whole run (spec §3.1)."""

from __future__ import annotations

from patrol_sumo.beliefs.base import BELIEFS, MatrixBelief


@BELIEFS.register("lazy")
class LazyBelief(MatrixBelief):
    """Believe the prior travel times for the whole run; observations are ignored and not sent."""

    summary = "the prior (no-dynamics) travel times for the whole run"
    shares_observations = False

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        return None
