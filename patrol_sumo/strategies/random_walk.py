"""Random: a uniformly random neighbour (spec §2.6)."""

from __future__ import annotations

from patrol_sumo.strategies.base import STRATEGIES, Decision, DecisionView, Strategy


@STRATEGIES.register("random")
class RandomStrategy(Strategy):
    """Go to a uniformly random neighbour, drawn from the agent's own seeded generator."""

    summary = "uniformly random neighbour (no communication)"

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        nbrs = view.neighbours
        return Decision(nbrs[int(self.context.rng.integers(len(nbrs)))])
