"""Every random draw of a run comes from generators spawned from the run seed."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RunSeeds:
    """Independent streams derived from one seed with :class:`numpy.random.SeedSequence`.

    Args:
        seed: The run seed.
    """

    seed: int

    def _child(self, index: int) -> np.random.SeedSequence:
        # Fixed child positions keep each stream stable when another stream's use changes.
        return np.random.SeedSequence(self.seed).spawn(6)[index]

    def starts(self) -> np.random.Generator:
        """Generator for drawing start vertices."""
        return np.random.default_rng(self._child(0))

    def agents(self, n: int) -> list[np.random.Generator]:
        """One generator per agent."""
        return [np.random.default_rng(s) for s in self._child(1).spawn(n)]

    def sumo(self) -> int:
        """SUMO's ``--seed`` (a non-negative 31-bit integer)."""
        return int(self._child(2).generate_state(1)[0] % (2**31 - 1))

    def beliefs(self, n: int) -> list[np.random.Generator]:
        """One generator per agent's belief."""
        return [np.random.default_rng(s) for s in self._child(3).spawn(n)]

    def comms(self) -> np.random.Generator:
        """Generator for message loss."""
        return np.random.default_rng(self._child(4))

    def prior(self) -> np.random.Generator:
        """Generator for the team's noisy prior."""
        return np.random.default_rng(self._child(5))


def draw_starts(rng: np.random.Generator, n_vertices: int, team_size: int) -> tuple[int, ...]:
    """Distinct start vertices if the team fits on the graph, else with repetition."""
    replace = team_size > n_vertices
    return tuple(int(v) for v in rng.choice(n_vertices, size=team_size, replace=replace))
