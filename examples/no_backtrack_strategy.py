"""A plug-in strategy: the most idle neighbour, with the vertex just left discounted.

patrol-sumo run scenarios/synthetic/grid --plugin examples/no_backtrack_strategy.py --strategy no-backtrack
.venv/bin/python examples/no_backtrack_strategy.py        # the same from Python
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

import numpy as np

from patrol_sumo.params import FRACTION
from patrol_sumo.strategies import STRATEGIES, Decision, DecisionView, Strategy


@dataclass(frozen=True)
class NoBacktrackParams:
    """Parameters of ``no-backtrack`` (scenario key ``strategy.params``).

    Attributes:
        backtrack: Weight of the vertex just left (0: never go back unless it is the only way).
    """

    backtrack: Annotated[float, FRACTION] = 0.25


@STRATEGIES.register("no-backtrack")
class NoBacktrackStrategy(Strategy):
    """Go to the neighbour whose own idleness estimate is highest; the previous vertex counts less."""

    Params = NoBacktrackParams
    summary = "most idle neighbour by own visits, the vertex just left weighted by `backtrack`"

    def decide(self, view: DecisionView) -> Decision:  # noqa: D102
        idle = view.idleness.at(view.time)[list(view.neighbours)]
        weight = np.where(np.array(view.neighbours) == view.previous, self.params.backtrack, 1.0)
        return Decision(self.argmax_random_ties(view.neighbours, idle * weight))


if __name__ == "__main__":
    from patrol_sumo import Scenario, Simulation

    scenario = Scenario.from_dict(
        {"graph": {"source": "grid"}, "team": {"size": 4}, "strategy": {"name": "no-backtrack"}}
    )
    with Simulation(scenario) as sim:
        print(f"no-backtrack on the grid: mean idleness {sim.run().summary['mean_idleness']:.2f} s")
