"""The pilot a diagnosis measures: the scenario's team and strategy, lazy, with the truth recorded.

Where the dynamics are a profile (a synthetic one, a table, a replay), the truth is the profile
itself, each edge's free-flow time over its speed factor; where congestion comes from SUMO's own
traffic, it is what SUMO measures, sampled during the pilot. The pilot's trips give the revisit
interval either way. A recorded run (its ``profile.parquet`` and ``visits.parquet``) is read the
same way, so a sweep's lazy runs need no new pilot.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from patrol_sumo.diagnosis.statistics import Statistics, measure
from patrol_sumo.dynamics import SpeedProfile

log = logging.getLogger("patrol_sumo.diagnosis")


@dataclass(frozen=True)
class PilotRecord:
    """What a pilot recorded, in patrol-edge order.

    Attributes:
        series: True travel time (s) of each patrol edge (rows) at each sample.
        interval: Seconds between samples.
        free_flow: Each edge's free-flow (nominal) time (s).
        trips: The team's trips (``visits.parquet``'s columns).
        edges: The patrol edges.
        wall_seconds: How long the pilot took (s; 0 for a recorded run).
        pilot_seconds: The pilot's simulated length (s; the truth of a profile may cover more).
    """

    series: NDArray[np.float64]
    interval: float
    free_flow: NDArray[np.float64]
    trips: pd.DataFrame
    edges: list[tuple[int, int]]
    wall_seconds: float = 0.0
    pilot_seconds: float | None = None

    def statistics(self) -> Statistics:
        """The statistics of this record."""
        s = measure(self.series, self.interval, self.free_flow, self.trips, self.edges)
        return s if self.pilot_seconds is None else replace(s, pilot_seconds=self.pilot_seconds)


def sample_interval(duration: float) -> float:
    """Seconds between truth samples: 1 s, or more for a long pilot (at most 4,000 samples)."""
    return max(1.0, duration / 4000.0)


def profile_series(
    profile: SpeedProfile,
    edges: list[tuple[int, int]],
    free_flow: NDArray[np.float64],
    times: NDArray[np.float64],
) -> NDArray[np.float64]:
    """Each edge's free-flow time over its factor at ``times`` (an edge the profile leaves out: free flow)."""
    rows = profile.index
    factors = np.ones((len(edges), len(times)))
    slots = np.clip(np.searchsorted(profile.times, times + 1e-9, side="right") - 1, 0, None)
    for i, e in enumerate(edges):
        k = rows.get(e)
        if k is None:
            continue
        if profile.interpolation == "hold":
            factors[i] = profile.factors[k, slots]
        else:
            factors[i] = np.interp(times, profile.times, profile.factors[k])
    return free_flow[:, None] / factors


def run_pilot(
    scenario: Any,
    duration: float | None = None,
    backend: str = "auto",
    progress: Callable[[float], None] | None = None,
) -> PilotRecord:
    """Run the pilot of ``scenario`` (lazy already) for ``duration`` (default: its own) and record it.

    A profile is known ahead: its truth covers the scenario's whole duration, however short the
    pilot (or the pilot's, if longer). SUMO's traffic is not (a traffic source, or the demand of the
    user's own SUMO files): its truth is what the pilot saw, sampled every half truth window.
    """
    import time

    from patrol_sumo.run.setup import build_plan, other_vehicles
    from patrol_sumo.run.simulation import Simulation

    t0 = time.perf_counter()
    pilot = scenario.replace(duration=float(duration)) if duration else scenario
    known = pilot if pilot.duration > scenario.duration else scenario  # the longer of the two
    plan = build_plan(known)  # before the pilot's SUMO opens (a road fit measures in SUMO)
    # congestion from SUMO's own vehicles (a traffic source, or the demand of the user's files)
    measured = scenario.world != "graph" and other_vehicles(scenario, plan)
    interval = sample_interval(known.duration)
    if measured:  # each reading asks SUMO for every road of every patrol edge: the truth is
        # averaged over truth_window, so half of it between readings loses nothing
        interval = max(sample_interval(pilot.duration), plan.truth_window / 2)
    samples: list[NDArray[np.float64]] = []
    with Simulation(pilot, backend=backend, progress=progress) as sim:
        edges = list(sim.graph.edges)
        u, v = np.array(edges, dtype=int).reshape(-1, 2).T
        if measured:  # SUMO's times change with every car: sample them as the pilot goes
            t, smoothed = 0.0, None
            while t < pilot.duration:
                sim.run_until(t)
                if plan.traffic:  # what the omniscient belief reads (averaged over truth_window)
                    samples.append(np.array(sim.true_weights[u, v]))
                else:  # the user's own demand, which no belief reads as truth: the same average
                    now = np.array(sim.world.current_edge_times())
                    keep = math.exp(-interval / plan.truth_window) if smoothed is not None else 0.0
                    smoothed = now if smoothed is None else keep * smoothed + (1 - keep) * now
                    samples.append(smoothed)
                t += interval
        result = sim.run()
    free_flow = np.array(sim.graph.edge_nominal_times)
    times = np.arange(0.0, known.duration, interval)
    if measured:
        series = np.array(samples).T
    elif plan.profile is not None:
        series = profile_series(plan.profile, edges, free_flow, times)
    else:
        series = np.repeat(free_flow[:, None], len(times), axis=1)
    return PilotRecord(
        series, interval, free_flow, result.visits, edges, time.perf_counter() - t0, pilot.duration
    )


def recorded_run(run_dir: Path, scenario: Any = None) -> PilotRecord | None:
    """The record of a finished run from its folder, or ``None`` where its truth was not recorded.

    A run on a profile has it in ``profile.parquet``; a run with no dynamics and no vehicles of
    the user's has a constant truth; a run whose congestion was SUMO's traffic recorded no truth
    (it needs a pilot).

    Args:
        run_dir: The run's folder.
        scenario: Its scenario, where the caller has read it already (default: read from the folder).
    """
    from patrol_sumo.dynamics import DynamicsPlan
    from patrol_sumo.run.setup import other_vehicles
    from patrol_sumo.scenario.config import load_run_scenario

    scenario = scenario or load_run_scenario(run_dir)
    graph = scenario.patrol_graph().graph
    edges = list(graph.edges)
    free_flow = np.array(graph.edge_nominal_times)
    trips = pd.read_parquet(run_dir / "visits.parquet")
    interval = sample_interval(scenario.duration)
    times = np.arange(0.0, scenario.duration, interval)
    profile_file = run_dir / "profile.parquet"
    if profile_file.is_file():
        series = profile_series(SpeedProfile.load(profile_file), edges, free_flow, times)
    elif _dynamics_name(scenario) == "none" and not other_vehicles(scenario, DynamicsPlan()):
        series = np.repeat(free_flow[:, None], len(times), axis=1)
    else:
        return None
    return PilotRecord(series, interval, free_flow, trips, edges, 0.0, scenario.duration)


def _dynamics_name(scenario: Any) -> str:
    from patrol_sumo.dynamics import source_name

    return str(source_name(scenario.dynamics))
