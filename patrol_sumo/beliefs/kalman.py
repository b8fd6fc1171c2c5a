"""Kalman: each edge's slowdown as a hidden state that drifts back to its prior (our own layer)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.beliefs.base import BELIEFS, Belief, BeliefContext
from patrol_sumo.params import NON_NEGATIVE, POSITIVE, Range


@dataclass(frozen=True)
class KalmanParams:
    """Parameters of the Kalman belief (tuned on generated lattice maps, see the README).

    Attributes:
        tau: Time constant (s) with which an edge's log slowdown forgets its last observation and
            returns to the prior (an Ornstein-Uhlenbeck state).
        sigma: Standard deviation of the log slowdown in the long run (how far edges stray).
        noise: Standard deviation of one trip's log trip-time ratio around the edge's state
            (turns, ramps, queueing: what one trip says beyond the state).
        expected: Hand the strategy the expected trip time ``prior · exp(m + P/2)``; false gives the
            median ``prior · exp(m)``.
        jump: An observation more than this many standard deviations from what the filter expects
            is taken as a change of regime (a road blocked or cleared): the state jumps to it
            instead of moving part of the way (0: never).
    """

    tau: Annotated[float, POSITIVE] = 300.0
    sigma: Annotated[float, POSITIVE] = 1.5
    noise: Annotated[float, NON_NEGATIVE] = 0.1
    expected: bool = True
    jump: Annotated[float, NON_NEGATIVE] = 2.0


@BELIEFS.register("kalman")
class KalmanBelief(Belief):
    """A per-edge Kalman filter on ``x_e = log(trip time / prior)``, fusing observations by their time.

    Between observations ``x_e`` relaxes towards 0 (the prior) with time constant ``tau`` and its
    variance grows towards ``sigma²``, so an edge seen long ago is believed near its prior, with
    the uncertainty that the expected trip time ``prior · E[exp x]`` accounts for. An observation far
    outside what the filter expects (``jump``) resets the state to it: blockages are regime changes,
    not noise. Each observation, own or a teammate's, is fused at the time it was measured; one
    measured earlier than the edge's last update is carried forward to it with the extra uncertainty
    of the gap. On an undirected graph both directions share one state.
    """

    Params = KalmanParams
    summary = "per-edge Kalman filter on the log slowdown, drifting back to the prior; expected trip time"

    def __init__(self, params: KalmanParams, context: BeliefContext) -> None:
        super().__init__(params, context)
        prior = context.prior
        self.prior = prior
        rows, cols = np.nonzero(prior > 0)
        self._index: dict[tuple[int, int], int] = {}
        state_of = []
        for u, v in zip(rows.tolist(), cols.tolist(), strict=True):
            state_of.append(self._index.setdefault(self._pair(u, v), len(self._index)))
        self._rows, self._cols = rows, cols
        self._state_of = np.array(state_of, dtype=np.int64)
        k = len(self._index)
        self.spread2 = self._start_spread()  # the long-run variance of the log slowdown
        self.mean = np.zeros(k)  # log slowdown at time self.time
        self.var = np.full(k, self.spread2)
        self.time = np.zeros(k)
        self._cache: tuple[float, int, NDArray[np.float64]] | None = None
        self._version = 0

    def _start_spread(self) -> float:
        """The long-run variance of the log slowdown before any observation: ``sigma²`` (fixed here)."""
        return float(self.params.sigma) ** 2

    def _measured(self, i: int, z: float, measured_at: float) -> None:
        """Called with each valid observation (state ``i``, log ratio ``z``) before it is fused."""

    def _pair(self, u: int, v: int) -> tuple[int, int]:
        """The state an edge belongs to: one per undirected edge on a symmetric graph."""
        if self.context.symmetric and self.prior[v, u] > 0:
            return (min(u, v), max(u, v))
        return (u, v)

    def _predicted(self, mean: Any, var: Any, keep: Any) -> tuple[Any, Any]:
        """The state ``keep = exp(-Δt / tau)`` later: the mean drifts to 0, the variance to ``spread2``."""
        return mean * keep, var * keep * keep + self.spread2 * (1.0 - keep * keep)

    def observe(self, edge: tuple[int, int], weight: float, t: float, own: bool) -> None:  # noqa: D102
        self.observe_measured(edge, weight, t, t, own)

    def observe_measured(  # noqa: D102
        self, edge: tuple[int, int], weight: float, measured_at: float, t: float, own: bool
    ) -> None:
        i = self._index.get(self._pair(*edge))
        prior = self.prior[edge]
        if i is None or prior <= 0 or weight <= 0:
            return
        p = self.params
        z = math.log(weight / prior)
        self._measured(i, z, measured_at)
        r = p.noise**2
        gap = measured_at - self.time[i]
        keep = math.exp(-abs(gap) / p.tau)
        if gap >= 0:  # predict the state to the measurement, then fuse
            m, var = self._predicted(self.mean[i], self.var[i], keep)
            self.time[i] = measured_at
        else:  # a late observation: what it says about the state now, less sure by the gap
            m, var = self.mean[i], self.var[i]
            z, r = self._predicted(z, r, keep)
        if p.jump > 0 and abs(z - m) > p.jump * math.sqrt(var + r):
            self.mean[i], self.var[i] = z, r  # a new regime: believe the observation
        else:
            gain = var / (var + r) if var + r > 0 else 0.0
            self.mean[i] = m + gain * (z - m)
            self.var[i] = (1.0 - gain) * var
        self._version += 1

    def weights(self, t: float) -> NDArray[np.float64]:  # noqa: D102
        if self._cache is not None and self._cache[0] == t and self._cache[1] == self._version:
            return self._cache[2]
        p = self.params
        keep = np.exp(-np.maximum(t - self.time, 0.0) / p.tau)
        m, var = self._predicted(self.mean, self.var, keep)
        log_factor = m + var / 2 if p.expected else m
        w = np.zeros_like(self.prior)
        w[self._rows, self._cols] = self.prior[self._rows, self._cols] * np.exp(log_factor[self._state_of])
        w.setflags(write=False)
        self._cache = (t, self._version, w)
        return w


@dataclass(frozen=True)
class AdaptiveKalmanParams(KalmanParams):
    """Parameters of the adaptive Kalman belief (tuned on generated maps, see the README).

    Attributes:
        tau: Time constant (s) of the log slowdown's return to the prior, as for ``kalman``.
        sigma: The long-run spread of the log slowdown once edges are seen to change.
        noise: Standard deviation of one trip's log trip-time ratio around the edge's state.
        expected: Hand the strategy the expected trip time ``prior · exp(m + P/2)``; false gives the
            median ``prior · exp(m)``.
        jump: An observation more than this many standard deviations from what the filter expects
            resets the state to it (0: never).
        calm: Below this evidence of change (see the class) the spread is 0.
        moving: From this evidence of change on the spread is ``sigma``; linear in between.
        rate: Weight of each new repeat measurement in the evidence (an exponential average).
        min_gap: Repeat measurements closer than this in ``2 (1 - exp(-gap / tau))`` are left out
            of the evidence (0.1: about 15 s at tau = 300 s; what changes within seconds is noise).
    """

    # tau, sigma, noise, expected and jump: kalman's fields, with its defaults
    calm: Annotated[float, NON_NEGATIVE] = 0.003
    moving: Annotated[float, POSITIVE] = 0.01
    rate: Annotated[float, Range(gt=0, le=1)] = 0.02
    min_gap: Annotated[float, NON_NEGATIVE] = 0.1

    def __post_init__(self) -> None:
        if self.moving <= self.calm:
            raise ValueError(f"moving must be above calm ({self.calm:g}), got {self.moving:g}")


@BELIEFS.register("kalman-adaptive")
class AdaptiveKalmanBelief(KalmanBelief):
    """:class:`KalmanBelief` whose long-run spread follows the evidence that edges change at all.

    ``kalman`` believes an edge nobody has measured lately to be ``exp(sigma²/2)`` times its prior
    (3.1× at sigma = 1.5): right where roads block and slow down, costly where they do not, since
    a greedy strategy then shuns the rarely driven edges. Here the spread starts at 0 and grows
    with the evidence that edges change: each time an edge is measured again (own trip or a
    teammate's), the squared change of its log trip-time ratio, scaled by what an
    Ornstein-Uhlenbeck state with time constant ``tau`` would change over the gap
    (``2 (1 - exp(-gap / tau))``), feeds an exponential average. With no dynamics repeat trips on an
    edge take the same time (0.000–0.004 measured on the grid, DIAG and Bristol), with blockages or
    fast walk 0.9–1.1, with smooth walk 0.02–0.06. The spread is 0 below ``calm``, ``sigma²`` from
    ``moving`` on, linear in between.
    """

    Params = AdaptiveKalmanParams
    summary = "kalman whose spread grows only with evidence that edges change (none: no inflation)"

    def _spread_of(self, evidence: float) -> float:
        p: AdaptiveKalmanParams = self.params
        share = (evidence - p.calm) / (p.moving - p.calm)
        return p.sigma**2 * min(max(share, 0.0), 1.0)

    def __init__(self, params: AdaptiveKalmanParams, context: BeliefContext) -> None:
        super().__init__(params, context)
        self.evidence = 0.0  #: the running average of scaled squared changes (see the class)
        self._last_z = np.full(len(self._index), np.nan)  # per state: the latest measured log ratio
        self._last_at = np.zeros(len(self._index))  # and when it was measured

    def _start_spread(self) -> float:
        """No evidence yet that edges change: spread 0."""
        return self._spread_of(0.0)

    def _measured(self, i: int, z: float, measured_at: float) -> None:
        """A repeat measurement of state ``i``: how much it changed over the gap feeds the evidence."""
        p: AdaptiveKalmanParams = self.params
        before = float(self._last_z[i])
        if not math.isnan(before):
            share = 2.0 * (1.0 - math.exp(-abs(measured_at - self._last_at[i]) / p.tau))
            if share >= p.min_gap:
                self.evidence += p.rate * ((z - before) ** 2 / share - self.evidence)
                self.spread2 = self._spread_of(self.evidence)
        if math.isnan(before) or measured_at >= self._last_at[i]:
            self._last_z[i], self._last_at[i] = z, measured_at
