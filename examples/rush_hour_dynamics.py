"""A plug-in dynamics source: every road slowed for part of each period (a daily rush hour, scaled).

patrol-sumo run scenarios/synthetic/grid --plugin examples/rush_hour_dynamics.py --dynamics rush-hour
.venv/bin/python examples/rush_hour_dynamics.py
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated, ClassVar

import numpy as np

from patrol_sumo.dynamics import DYNAMICS, BuildContext, DynamicsPlan, DynamicsSource, SpeedProfile
from patrol_sumo.params import POSITIVE, Range


@DYNAMICS.register("rush-hour")
@dataclass(frozen=True)
class RushHourSource(DynamicsSource):
    """Every patrol edge at ``factor`` from ``start`` to ``start + length`` of each ``period``, else 1.

    Attributes:
        period: Length of one cycle (s).
        start: When the slow part starts within a cycle (s).
        length: How long it lasts (s).
        factor: Speed factor during it.
    """

    summary: ClassVar[str] = "every edge slowed to `factor` for `length` s of each `period`"
    period: Annotated[float, POSITIVE] = 1000.0
    start: Annotated[float, Range(ge=0)] = 400.0
    length: Annotated[float, POSITIVE] = 200.0
    factor: Annotated[float, Range(gt=0, le=1)] = 0.3

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        cycles = np.arange(0.0, ctx.duration, self.period)
        times = np.unique(np.concatenate([[0.0], cycles + self.start, cycles + self.start + self.length]))
        times = times[times < ctx.duration]
        slow = ((times - self.start) % self.period) < self.length
        factors = np.tile(np.where(slow, self.factor, 1.0), (len(ctx.graph.edges), 1))
        return DynamicsPlan(SpeedProfile(ctx.graph.edges, times, factors, "hold", "rush-hour"))


if __name__ == "__main__":
    from patrol_sumo import Scenario, Simulation

    data = {"graph": {"source": "grid"}, "team": {"size": 4}, "strategy": {"name": "sebs"},
            "dynamics": {"source": "rush-hour", "factor": 0.2}}  # fmt: skip
    with Simulation(Scenario.from_dict(data)) as sim:
        s = sim.run().summary
        print(f"rush hour: E[1/s] {s['profile_inverse_mean']:.2f}, mean idleness {s['mean_idleness']:.2f} s")
