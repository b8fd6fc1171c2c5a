"""Synthetic speed-factor series (spec §4): blockages, fast walk, smooth walk, fixed closures.

Each generator makes one series per undirected edge from that edge's own generator, so edges are
independent and an edge's series does not depend on how many other edges there are.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.params import FRACTION, NON_NEGATIVE, POSITIVE, Range


@dataclass(frozen=True)
class BlockagesParams:
    """Blockages: each edge alternates between open (factor 1) and blocked (a low factor).

    Attributes:
        blocked_factor: Factor while blocked.
        blocked_min: Shortest blockage (s).
        blocked_max: Longest blockage (s); durations are uniform in between.
        open_mean: Mean open period (s), exponentially distributed.
        initial_blocked: Probability that an edge starts blocked (with a fresh duration).
    """

    blocked_factor: Annotated[float, Range(gt=0, le=1)] = 0.1
    blocked_min: Annotated[float, POSITIVE] = 200.0
    blocked_max: Annotated[float, POSITIVE] = 600.0
    open_mean: Annotated[float, POSITIVE] = 1600.0
    initial_blocked: Annotated[float, FRACTION] = 0.2

    def __post_init__(self) -> None:
        if self.blocked_max < self.blocked_min:
            low, high = self.blocked_min, self.blocked_max
            raise ValueError(f"blocked_max: {high:g} is below blocked_min ({low:g}): expected at least it")


def blockages(steps: int, dt: float, rng: np.random.Generator, p: BlockagesParams) -> NDArray[np.float64]:
    """An alternating open/blocked renewal process sampled every ``dt`` seconds."""
    s = np.ones(steps)
    t, blocked = 0.0, bool(rng.random() < p.initial_blocked)
    horizon = steps * dt
    while t < horizon:
        length = rng.uniform(p.blocked_min, p.blocked_max) if blocked else rng.exponential(p.open_mean)
        if blocked:
            s[int(np.ceil(t / dt)) : int(np.ceil(min(t + length, horizon) / dt))] = p.blocked_factor
        t += length
        blocked = not blocked
    return s


@dataclass(frozen=True)
class FastWalkParams:
    """Fast walk: per-second noise times a clamped random walk (MAGESim's generator).

    Attributes:
        noise_scale: σ_n of the noise ``1 - |σ_n Z|``.
        walk_scale: σ_w of the walk's step per second.
        blockage_chance: Probability that an edge is slowed for the whole run by a factor ``max(U, 0.1)``.
        floor: Lowest factor.
    """

    noise_scale: Annotated[float, NON_NEGATIVE] = 0.25
    walk_scale: Annotated[float, NON_NEGATIVE] = 0.05
    blockage_chance: Annotated[float, FRACTION] = 0.0
    floor: Annotated[float, Range(gt=0, le=1)] = 0.1


def fast_walk(steps: int, dt: float, rng: np.random.Generator, p: FastWalkParams) -> NDArray[np.float64]:
    """``clip(n(t)·r(t)·b, floor, 1)`` sampled every ``dt`` s (the walk's variance scales with ``dt``)."""
    noise = np.clip(1 - np.abs(p.noise_scale * rng.standard_normal(steps)), 0, 1)
    steps_z = p.walk_scale * np.sqrt(dt) * rng.standard_normal(steps)
    walk = np.empty(steps)
    r = 1.0
    for k in range(steps):
        if k:
            r = min(max(r + steps_z[k], 0.0), 1.0)
        walk[k] = r
    b = max(rng.random(), 0.1) if rng.random() < p.blockage_chance else 1.0
    return np.asarray(np.clip(noise * walk * b, p.floor, 1.0))


@dataclass(frozen=True)
class SmoothWalkParams:
    """Smooth walk: a random walk with momentum, smoothed by a trailing moving average; may exceed 1.

    Attributes:
        momentum: β in ``v(t) = β v(t-1) + σ_a Z``.
        accel_scale: σ_a, per second.
        window: Length of the trailing moving average (s).
        floor: Lowest factor (no upper clip).
    """

    momentum: Annotated[float, Range(ge=0, lt=1)] = 0.99
    accel_scale: Annotated[float, NON_NEGATIVE] = 1e-4
    window: Annotated[float, POSITIVE] = 60.0
    floor: Annotated[float, POSITIVE] = 0.1


def smooth_walk(steps: int, dt: float, rng: np.random.Generator, p: SmoothWalkParams) -> NDArray[np.float64]:
    """Level ``x(t) = x(t-1) + v(t)``, x(0) = 1, averaged over the trailing window, floored."""
    w = max(int(round(p.window / dt)), 1)
    n = steps + w
    z = p.accel_scale * rng.standard_normal(n)
    z[0] = 0.0  # v(0) = 0
    from scipy.signal import lfilter  # here, not at the top: scipy.signal takes ~1 s to import

    v = lfilter([1.0], [1.0, -p.momentum], z)  # v(t) = β v(t-1) + z(t)
    x = 1.0 + np.cumsum(v)
    c = np.cumsum(np.insert(x, 0, 0.0))
    avg = (c[w:] - c[:-w]) / w  # avg[i] = mean of x[i .. i+w-1]
    return np.asarray(np.maximum(avg[1 : steps + 1], p.floor), dtype=float)
