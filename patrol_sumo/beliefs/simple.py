"""Simple: the last observation of each edge, own or received (spec §3.2)."""

from __future__ import annotations

from patrol_sumo.beliefs.base import BELIEFS, MatrixBelief, Observation


@BELIEFS.register("simple")
class SimpleBelief(MatrixBelief):
    """Overwrite an edge's belief with each trip time measured on it, own or shared; nothing else changes.

    On an undirected graph an observation sets both directions; on a directed one only the one driven.
    """

    summary = "last measured trip time of each edge (own or shared); nothing else changes"

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        self.overwrite(edge, weight)

    def observe_received(self, received: list[tuple[Observation, float]]) -> None:  # noqa: D102
        self.overwrite_many(received)  # one copy of the matrix per inbox, not one per message
