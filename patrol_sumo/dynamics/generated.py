"""Generated dynamics: none, the synthetic profiles (blockages, fast walk, smooth walk) and closures."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Annotated, Any, ClassVar

import numpy as np

from patrol_sumo.dynamics import synthetic
from patrol_sumo.dynamics.base import DYNAMICS, BuildContext, DynamicsPlan, DynamicsSource
from patrol_sumo.dynamics.profile import SpeedProfile
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.params import NON_NEGATIVE, POSITIVE, Described


@DYNAMICS.register("none")
@dataclass(frozen=True)
class NoDynamics(DynamicsSource):
    """No dynamics: every edge at its nominal speed."""

    summary: ClassVar[str] = "every edge at its nominal speed"

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        return DynamicsPlan()


@dataclass(frozen=True)
class _Synthetic(DynamicsSource):
    seed: Annotated[int, NON_NEGATIVE] | None = None
    resolution: Annotated[float, POSITIVE] = 1.0

    generator: ClassVar[Any]
    kind: ClassVar[str]

    def params(self) -> Any:
        raise NotImplementedError

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        steps = max(int(math.ceil(ctx.duration / self.resolution)), 1)
        seed = ctx.seed if self.seed is None else self.seed
        return DynamicsPlan(_synthetic_profile(self, seed, steps, ctx.graph.edges))


@functools.lru_cache(maxsize=8)
def _synthetic_profile(
    source: _Synthetic, seed: int, steps: int, edges: tuple[tuple[int, int], ...]
) -> SpeedProfile:
    """One profile instance, drawn once per process: a sweep's runs that share it reuse it (read-only)."""
    pairs = sorted({(min(u, v), max(u, v)) for u, v in edges})
    # one stream per undirected edge, keyed by the edge, so edges are independent
    rows: dict[tuple[int, int], np.ndarray] = {}
    for u, v in pairs:
        rng = np.random.default_rng(np.random.SeedSequence([seed, u, v]))
        rows[(u, v)] = type(source).generator(steps, source.resolution, rng, source.params())
    factors = np.array([rows[(min(u, v), max(u, v))] for u, v in edges])
    times = np.arange(steps, dtype=float) * source.resolution
    return SpeedProfile(edges, times, factors, "hold", source.kind)


@DYNAMICS.register("blockages")
@dataclass(frozen=True)
class BlockagesSource(_Synthetic, synthetic.BlockagesParams):
    """Blockages: long periods at factor 0.1, independent per edge (both directions alike).

    Attributes:
        seed: The profile instance (default: the scenario seed); fix it to match runs across start sets.
        resolution: Sample interval of the profile (s).
        blocked_factor: Factor while blocked.
        blocked_min: Shortest blockage (s).
        blocked_max: Longest blockage (s); durations are uniform in between.
        open_mean: Mean open period (s), exponentially distributed.
        initial_blocked: Probability that an edge starts blocked.
    """

    summary: ClassVar[str] = "long periods at factor 0.1 per edge (E[1/s] ≈ 2.9, blocked ≈ 20%)"
    generator = staticmethod(synthetic.blockages)
    kind = "blockages"

    def params(self) -> Any:  # noqa: D102
        return self


@DYNAMICS.register("fast-walk")
@dataclass(frozen=True)
class FastWalkSource(_Synthetic, synthetic.FastWalkParams):
    """Fast walk: a fast-moving noisy random walk in [0.1, 1] per edge.

    Attributes:
        seed: The profile instance (default: the scenario seed).
        resolution: Sample interval of the profile (s).
        noise_scale: σ_n of the per-sample noise ``1 - |σ_n Z|``.
        walk_scale: σ_w of the walk's step per second.
        blockage_chance: Probability that an edge is slowed for the whole run by ``max(U, 0.1)``.
        floor: Lowest factor.
    """

    summary: ClassVar[str] = "fast noisy random walk in [0.1, 1] per edge (E[1/s] ≈ 3.9)"
    generator = staticmethod(synthetic.fast_walk)
    kind = "fast-walk"

    def params(self) -> Any:  # noqa: D102
        return self


@DYNAMICS.register("smooth-walk")
@dataclass(frozen=True)
class SmoothWalkSource(_Synthetic, synthetic.SmoothWalkParams):
    """Smooth walk: a slow random walk with momentum and a moving average; may exceed 1.

    Attributes:
        seed: The profile instance (default: the scenario seed).
        resolution: Sample interval of the profile (s).
        momentum: β of the velocity ``v(t) = β v(t-1) + σ_a Z``.
        accel_scale: σ_a per second.
        window: Trailing moving-average window (s).
        floor: Lowest factor (no upper clip).
    """

    summary: ClassVar[str] = "slow random walk with momentum, smoothed, may exceed 1 (E[1/s] ≈ 1.2)"
    generator = staticmethod(synthetic.smooth_walk)
    kind = "smooth-walk"

    def params(self) -> Any:  # noqa: D102
        return self


@DYNAMICS.register("closures")
@dataclass(frozen=True)
class ClosuresSource(DynamicsSource):
    """Closures: chosen edges at a fixed factor during one time window, every other edge at 1.

    Attributes:
        edges: Patrol edges ``[[u, v], ...]``.
        factor: Their factor during the window.
        start: Window start (s).
        end: Window end (s); unset: to the end of the run.
        both_directions: Also slow ``(v, u)`` where it exists.
    """

    summary: ClassVar[str] = "chosen edges at a fixed factor for a time window (road works, closures)"
    edges: Annotated[tuple[tuple[int, int], ...], Described("a list of [u, v] patrol edges")] = ()
    factor: Annotated[float, POSITIVE] = 0.1
    start: Annotated[float, NON_NEGATIVE] = 0.0
    end: Annotated[float, POSITIVE] | None = None
    both_directions: bool = True

    def check(self, ctx: BuildContext) -> None:
        """The closed pairs must be patrol edges (before SUMO starts)."""
        self._closed(ctx)

    def _closed(self, ctx: BuildContext) -> set[tuple[int, int]]:
        chosen = {(int(e[0]), int(e[1])) for e in self.edges}
        if self.both_directions:
            chosen |= {(v, u) for u, v in chosen if ctx.graph.has_edge(v, u)}
        missing = sorted(e for e in chosen if not ctx.graph.has_edge(*e))
        if missing:
            shown = ", ".join(f"[{u}, {v}]" for u, v in missing[:5]) + (" …" if len(missing) > 5 else "")
            what = (
                f"{shown}: not patrol edges (an edge joins two neighbours, e.g. {list(ctx.graph.edges[0])})"
            )
            raise InputError([Problem("", "dynamics.edges", what)])  # the scenario's file: validation says it
        return chosen

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        chosen = self._closed(ctx)
        end = math.inf if self.end is None else self.end
        times = sorted({0.0, *(t for t in (self.start, end) if 0 < t < ctx.duration)})
        t = np.array(times)
        inside = (t >= self.start) & (t < end)
        edges = ctx.graph.edges
        factors = np.ones((len(edges), len(t)))
        for i, e in enumerate(edges):
            if e in chosen:
                factors[i, inside] = self.factor
        return DynamicsPlan(SpeedProfile(edges, t, factors, "hold", "closures"))
