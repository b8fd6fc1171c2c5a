"""What a scenario's dynamics look like to its team: the statistics ``patrol-sumo diagnose`` measures.

Every statistic comes from two records of one pilot run: the true travel time of every patrol edge,
sampled at a fixed interval, and the trips the team drove. They are pure functions of those
arrays, so a recorded run (its ``profile.parquet`` and ``visits.parquet``) gives the same numbers
as a pilot.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
from numpy.typing import NDArray

#: Below this the autocorrelation of an edge's travel time no longer predicts it (1/e).
INFORMATIVE = math.exp(-1.0)


@dataclass(frozen=True)
class Statistics:
    """The statistics of one scenario's dynamics, as its team meets them.

    Attributes:
        mean_edge_correlation: Mean pairwise Pearson correlation of the edges' travel-time series
            (edges whose time never changes left out; ``nan`` with fewer than two that change).
        dynamics_timescale: Median over the changing edges of the lag (s) at which the
            autocorrelation of its travel time first falls below 1/e; an edge whose autocorrelation
            stays above it counts as half the pilot long (a lower bound: ``timescale_censored``).
        revisit_interval: Median over the patrol edges the team drove of the mean time (s) between
            the starts of consecutive trips over the edge, by any agent (an edge driven once counts
            as the longest).
        timescale_to_revisit: ``dynamics_timescale / revisit_interval``: above 1, what one agent
            saw on an edge still holds when the team drives it again.
        rank_stability: Mean Kendall τ between the edges' travel times at t and one revisit
            interval later (1: the order of edges by time never changes).
        route_spread: Coefficient of variation (std / mean) of the patrol edges' free-flow times.
        revisit_autocorrelation: Median over the changing edges of the autocorrelation of the travel
            time at a lag of one revisit interval: how much of what one agent saw still holds when
            the team drives the edge again (a slow drift under fast noise keeps some).
        dynamics_amplitude: Median over the changing edges of the coefficient of variation of the
            travel time over time: how much there is to know at all.
        changing_edges: How many patrol edges' travel times change during the pilot.
        edges: How many patrol edges there are.
        edges_driven: How many of them the team drove at all.
        edges_driven_twice: How many of them the team drove at least twice.
        timescale_censored: Share of the changing edges whose autocorrelation never fell below 1/e.
        pilot_seconds: The pilot's simulated length (s).
        sample_interval: Seconds between the travel-time samples.
    """

    mean_edge_correlation: float
    dynamics_timescale: float
    revisit_interval: float
    timescale_to_revisit: float
    rank_stability: float
    route_spread: float
    revisit_autocorrelation: float
    dynamics_amplitude: float
    changing_edges: int
    edges: int
    edges_driven: int
    edges_driven_twice: int
    timescale_censored: float
    pilot_seconds: float
    sample_interval: float

    def as_dict(self) -> dict[str, float | int | None]:
        """The fields as a JSON-ready dict (``nan`` as ``None``)."""
        return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in asdict(self).items()}


def changing(series: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Which rows change at all (beyond floating-point noise: a constant series' std is not always 0)."""
    if series.size == 0:
        return np.zeros(series.shape[0], dtype=bool)
    return np.asarray(series.std(axis=1) > 1e-9 * np.maximum(1.0, np.abs(series).mean(axis=1)))


def autocorrelation(series: NDArray[np.float64]) -> NDArray[np.float64]:
    """Each row's biased autocorrelation (mean removed) at lags 0 .. half its length.

    Rows must change (see :func:`changing`); the zero-padded FFT gives the linear, not the circular,
    correlation.
    """
    x = series - series.mean(axis=1, keepdims=True)
    n = x.shape[1]
    size = 1 << (2 * n - 1).bit_length()
    spectrum = np.fft.rfft(x, size, axis=1)
    acf = np.fft.irfft(spectrum * np.conj(spectrum), size, axis=1)[:, : n // 2 + 1]
    return np.asarray(acf / acf[:, :1])


def edge_timescales(
    series: NDArray[np.float64], interval: float
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Per edge (row), the first lag (s) where the autocorrelation falls below 1/e, and whether it never did.

    The autocorrelation is computed for lags up to half the series; an edge that stays above 1/e
    gets half the series' length. Constant rows are left out of the result.
    """
    x = series[changing(series)]
    if x.size == 0:
        return np.empty(0), np.empty(0, dtype=bool)
    below = autocorrelation(x) < INFORMATIVE
    never = np.asarray(~below.any(axis=1), dtype=bool)
    first = np.where(never, x.shape[1] // 2, below.argmax(axis=1))
    return np.asarray(first * interval, dtype=float), never


def _driven(trips: pd.DataFrame, edges: list[tuple[int, int]]) -> pd.DataFrame:
    """The trips over patrol edges: ``edge`` (index into ``edges``) and ``start`` (s)."""
    driven = trips[(trips["trip_time"] > 0) & (trips["from_vertex"] != trips["vertex"])]
    index = {e: i for i, e in enumerate(edges)}
    keys = [
        index.get((int(u), int(v)), -1) for u, v in zip(driven["from_vertex"], driven["vertex"], strict=True)
    ]
    frame = pd.DataFrame({"edge": keys, "start": (driven["time"] - driven["trip_time"]).to_numpy()})
    return frame[frame["edge"] >= 0]


def trip_counts(trips: pd.DataFrame, edges: list[tuple[int, int]]) -> NDArray[np.int64]:
    """How many trips the team drove over each patrol edge."""
    return np.bincount(_driven(trips, edges)["edge"].to_numpy(dtype=int), minlength=len(edges))


def revisit_intervals(trips: pd.DataFrame, edges: list[tuple[int, int]]) -> NDArray[np.float64]:
    """Per patrol edge, the mean time (s) between consecutive trip starts over it (``nan`` below 2 trips).

    Args:
        trips: One row per trip with ``from_vertex``, ``vertex`` (where it ended), ``time`` (the
            arrival) and ``trip_time``, as a run's ``visits.parquet`` has them; rows without a trip
            (a start, ``trip_time`` 0) are ignored.
        edges: The patrol edges, in the order of the result.
    """
    out = np.full(len(edges), np.nan)
    for e, g in _driven(trips, edges).groupby("edge"):
        s = np.sort(g["start"].to_numpy())
        if len(s) >= 2:
            out[int(e)] = float(np.diff(s).mean())
    return out


def rank_stability(series: NDArray[np.float64], lag_samples: int, pairs: int = 200) -> float:
    """Mean Kendall τ between the columns of ``series`` ``lag_samples`` apart (at most ``pairs`` pairs).

    ``nan`` where the pilot is shorter than the lag or every edge's time stays equal.
    """
    from scipy.stats import kendalltau

    n = series.shape[1]
    if lag_samples < 1 or n <= lag_samples:
        return math.nan
    starts = np.unique(np.linspace(0, n - 1 - lag_samples, min(pairs, n - lag_samples)).astype(int))
    taus = []
    for i in starts:
        tau = kendalltau(series[:, i], series[:, i + lag_samples]).statistic
        if not math.isnan(tau):
            taus.append(tau)
    return float(np.mean(taus)) if taus else math.nan


def measure(
    series: NDArray[np.float64],
    interval: float,
    free_flow: NDArray[np.float64],
    trips: pd.DataFrame,
    edges: list[tuple[int, int]],
) -> Statistics:
    """The statistics of a pilot.

    Args:
        series: True travel time (s) of each patrol edge (rows, in ``edges`` order) at each sample.
        interval: Seconds between samples.
        free_flow: Each edge's free-flow (nominal) time.
        trips: The team's trips (see :func:`revisit_intervals`).
        edges: The patrol edges.
    """
    from patrol_sumo.travel.table import mean_pairwise_correlation

    pilot = series.shape[1] * interval
    timescales, never = edge_timescales(series, interval)
    timescale = float(np.median(timescales)) if timescales.size else math.nan
    gaps = revisit_intervals(trips, edges)
    used = trip_counts(trips, edges) > 0
    driven_twice = int(np.isfinite(gaps).sum())
    # over the edges the team drove (one it never drove is not part of its patrol), an edge driven
    # once is revisited less often than any driven twice: the median counts it as the longest, so
    # it is defined once half the driven edges were driven twice
    censored = np.where(np.isfinite(gaps), gaps, np.inf)[used]
    revisit = float(np.median(censored)) if censored.size else math.inf
    revisit = revisit if math.isfinite(revisit) else math.nan
    lag = max(1, round(revisit / interval)) if math.isfinite(revisit) else 0
    moving = series[changing(series)]
    at_revisit = math.nan
    if moving.size and 0 < lag < moving.shape[1] // 2 + 1:
        at_revisit = float(np.median(autocorrelation(moving)[:, lag]))
    amplitude = float(np.median(moving.std(axis=1) / moving.mean(axis=1))) if moving.size else 0.0
    spread = float(free_flow.std() / free_flow.mean()) if free_flow.size and free_flow.mean() > 0 else 0.0
    return Statistics(
        mean_edge_correlation=mean_pairwise_correlation(series[changing(series)]),
        dynamics_timescale=timescale,
        revisit_interval=revisit,
        timescale_to_revisit=timescale / revisit if revisit and math.isfinite(revisit) else math.nan,
        rank_stability=rank_stability(series, lag),
        revisit_autocorrelation=at_revisit,
        dynamics_amplitude=amplitude,
        route_spread=spread,
        changing_edges=int(timescales.size),
        edges=len(edges),
        edges_driven=int(used.sum()),
        edges_driven_twice=driven_twice,
        timescale_censored=float(never.mean()) if never.size else 0.0,
        pilot_seconds=pilot,
        sample_interval=interval,
    )
