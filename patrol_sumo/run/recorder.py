"""Records true and believed weights of chosen edges at every decision, for plots."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from patrol_sumo.agents import Agent
from patrol_sumo.run.frames import typed_frame


class WeightRecorder:
    """Keeps ``(time, agent, u, v, believed, true)`` rows for the chosen edges.

    Args:
        edges: The patrol edges to record (none: the recorder does nothing).
        truth: The true weights at a time.
    """

    def __init__(
        self, edges: tuple[tuple[int, int], ...], truth: Callable[[float], NDArray[np.float64]]
    ) -> None:
        self.edges = edges
        self.truth = truth
        self._rows: list[tuple[float, int, int, int, float, float]] = []

    def record(self, agent: Agent, t: float) -> None:
        """Record ``agent``'s belief (the one it just decided with) and the truth at ``t``."""
        if not self.edges:
            return
        believed, true = agent.belief.weights(t), self.truth(t)
        for u, v in self.edges:
            self._rows.append((t, agent.index, u, v, float(believed[u, v]), float(true[u, v])))

    def frame(self) -> pd.DataFrame:
        """The rows as a DataFrame."""
        return typed_frame(
            self._rows,
            {
                "time": "float64",
                "agent": "int32",
                "from_vertex": "int32",
                "to_vertex": "int32",
                "believed": "float64",
                "true": "float64",
            },
        )
