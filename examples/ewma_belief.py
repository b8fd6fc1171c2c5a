"""A plug-in belief: each edge's exponentially weighted mean of the trip times measured on it.

patrol-sumo run scenarios/synthetic/grid --plugin examples/ewma_belief.py --belief ewma --dynamics blockages
.venv/bin/python examples/ewma_belief.py
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

from patrol_sumo.beliefs import BELIEFS, MatrixBelief
from patrol_sumo.params import Range


@dataclass(frozen=True)
class EwmaParams:
    """Parameters of ``ewma`` (scenario key ``belief.params``).

    Attributes:
        alpha: Weight of a new observation (1: the last one only, as ``simple``).
    """

    alpha: Annotated[float, Range(gt=0, le=1)] = 0.5


@BELIEFS.register("ewma")
class EwmaBelief(MatrixBelief):
    """``w <- (1 - alpha) w + alpha x`` for each trip time ``x`` measured on an edge, own or shared."""

    Params = EwmaParams
    summary = "exponentially weighted mean of each edge's measured trip times"

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        u, v = edge
        w = self.weights(t).copy()  # copy on write: strategies cache on the array they were given
        self.write_edge(w, edge, (1 - self.params.alpha) * w[u, v] + self.params.alpha * weight)
        self.set_weights(w)


if __name__ == "__main__":
    from patrol_sumo import Scenario, Simulation

    for belief in ("lazy", "ewma"):
        data = {"graph": {"source": "grid"}, "team": {"size": 4}, "strategy": {"name": "sebs"},
                "belief": {"name": belief}, "dynamics": {"source": "blockages", "seed": 1}}  # fmt: skip
        with Simulation(Scenario.from_dict(data)) as sim:
            print(f"{belief} under blockages: mean idleness {sim.run().summary['mean_idleness']:.2f} s")
