"""Priors: the nominal or free-flow times, optionally with fixed multiplicative noise (spec §5)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class NoisyPrior:
    """A prior with multiplicative noise ``m_e = 1 + σ Z_e``, one draw per undirected edge.

    Attributes:
        weights: The noisy prior matrix.
        multipliers: The drawn multipliers per undirected edge, before clipping or redraws.
        clipped_fraction: Fraction of edges whose multiplier fell below the floor.
    """

    weights: NDArray[np.float64]
    multipliers: NDArray[np.float64]
    clipped_fraction: float


def noisy_prior(
    prior: NDArray[np.float64],
    sigma: float,
    rng: np.random.Generator,
    floor: float = 0.05,
    redraw: bool = False,
) -> NoisyPrior:
    """Multiply each undirected edge of ``prior`` by ``1 + σZ`` (both directions alike).

    Multipliers below ``floor`` are raised to it, or drawn again with ``redraw`` (negative or zero
    weights would break shortest paths and gains).
    """
    n = len(prior)
    pairs = [(u, v) for u in range(n) for v in range(u, n) if prior[u, v] > 0 or prior[v, u] > 0]
    raw = 1.0 + sigma * rng.standard_normal(len(pairs))
    low = raw < floor
    m = raw.copy()
    if redraw:
        while (bad := m < floor).any():
            m[bad] = 1.0 + sigma * rng.standard_normal(int(bad.sum()))
    else:
        m[low] = floor
    out = prior.copy()
    for (u, v), k in zip(pairs, m, strict=True):
        out[u, v] *= k
        out[v, u] *= k
    return NoisyPrior(out, raw, float(low.mean()) if len(low) else 0.0)
