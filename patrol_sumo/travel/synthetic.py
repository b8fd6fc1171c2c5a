"""A synthetic 24-hour city travel-time profile (labelled synthetic wherever it appears).

The city-wide congestion multiplier ``c(t)`` is our own smooth model: a daytime plateau from about
07:00 to 19:00 with Gaussian AM and PM peaks, its default parameters chosen to match public
figures for Bristol (all-day mean about 1.29, AM peak near 08:40, PM peak near 17:20 and the higher
of the two; see ``shared/spec/bristol-traffic-figures.md``). Each edge follows the common shape with
its own congestion scale, a small shift of its peaks and per-slot noise, which sets the mean
correlation between edges (about 0.74 by default). Travel time = free-flow time × multiplier,
never below free flow, so the congestion-free baseline is each edge at its smallest time.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import UTC, datetime

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from patrol_sumo.travel.table import TravelTimeTable


@dataclass(frozen=True)
class CityProfileParams:
    """Shape of the synthetic profile.

    Attributes:
        am_peak: Time of the AM peak (hours after midnight).
        pm_peak: Time of the PM peak (hours).
        am_height: Multiplier minus 1 added at the AM peak.
        pm_height: Multiplier minus 1 added at the PM peak.
        am_width: Standard deviation of the AM peak (hours).
        pm_width: Standard deviation of the PM peak (hours).
        day_level: Multiplier minus 1 on the daytime plateau.
        day_start: Plateau start (hours); it ramps up over about an hour.
        day_end: Plateau end (hours).
        edge_scale_sd: Spread of the per-edge congestion scale (log-normal σ).
        edge_shift_minutes: Spread of the per-edge shift of the curve (normal σ, minutes).
        noise_sd: Per-slot noise on the multiplier minus 1 (relative, normal σ).
        slot_minutes: Slot length (minutes).
    """

    am_peak: float = 8 + 40 / 60
    pm_peak: float = 17 + 20 / 60
    am_height: float = 0.32
    pm_height: float = 0.45
    am_width: float = 0.8
    pm_width: float = 0.9
    day_level: float = 0.40
    day_start: float = 7.0
    day_end: float = 19.5
    edge_scale_sd: float = 0.3
    edge_shift_minutes: float = 20.0
    noise_sd: float = 0.38
    slot_minutes: int = 10


def city_multiplier(hours: NDArray[np.float64], p: CityProfileParams) -> NDArray[np.float64]:
    """The common multiplier ``c(t)`` at times of day in hours."""
    h = np.mod(hours, 24.0)
    ramp_up = 1 / (1 + np.exp(-(h - p.day_start) * 3))
    ramp_down = 1 / (1 + np.exp((h - p.day_end) * 2))
    plateau = p.day_level * ramp_up * ramp_down
    am = p.am_height * np.exp(-0.5 * ((h - p.am_peak) / p.am_width) ** 2)
    pm = p.pm_height * np.exp(-0.5 * ((h - p.pm_peak) / p.pm_width) ** 2)
    return np.asarray(1.0 + plateau + am + pm)


def synthetic_profile(
    edges: list[tuple[int, int]],
    free_flow: dict[tuple[int, int], float],
    distance: dict[tuple[int, int], float],
    seed: int,
    params: CityProfileParams | None = None,
) -> TravelTimeTable:
    """A synthetic 24-h profile over ``edges`` (slot 0 at midnight).

    Args:
        edges: Directed patrol edges.
        free_flow: Free-flow travel time per edge (s).
        distance: Length per edge (m).
        seed: Seed of the per-edge draws.
        params: The shape (defaults calibrated to Bristol's public figures).
    """
    p = params or CityProfileParams()
    rng = np.random.default_rng(np.random.SeedSequence(seed))
    k = 24 * 60 // p.slot_minutes
    hours = np.arange(k) * p.slot_minutes / 60.0
    rows = []
    for u, v in edges:
        scale = float(np.exp(p.edge_scale_sd * rng.standard_normal()))
        shift = p.edge_shift_minutes / 60.0 * rng.standard_normal()
        congestion = city_multiplier(hours - shift, p) - 1.0
        noise = 1.0 + p.noise_sd * rng.standard_normal(k)
        m = np.maximum(1.0 + scale * congestion * noise, 1.0)
        t0 = free_flow[(u, v)]
        for s in range(k):
            rows.append(
                (u, v, s, s * p.slot_minutes * 60.0, f"{hours[s]:05.2f}h", t0 * m[s], t0, distance[(u, v)])
            )
    frame = pd.DataFrame(
        rows,
        columns=[
            "origin",
            "destination",
            "slot",
            "time_s",
            "departure_time",
            "duration_s",
            "static_duration_s",
            "distance_m",
        ],
    )
    frame["departure_time"] = [f"{int(t // 3600):02d}:{int(t % 3600 // 60):02d}" for t in frame["time_s"]]
    meta = {
        "source": "synthetic",
        "synthetic": True,
        "note": "SYNTHETIC profile calibrated to public Bristol figures; not Google data",
        "generator": "patrol_sumo.travel.synthetic",
        "seed": seed,
        "params": p.__dict__,
        "slot_seconds": p.slot_minutes * 60,
        "created_at": datetime.now(UTC).isoformat(),
    }
    return TravelTimeTable(frame, meta)
