"""Travel-time tables replayed as speed edits: a fetched or given table, or the SYNTHETIC city profile.

Speeds are set each slot so that a stop-to-stop trip along each patrol edge takes the table's
duration; on a real road network, per-road factors are fitted over the routes instead.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, ClassVar, Literal

import numpy as np

from patrol_sumo.dynamics.base import DYNAMICS, BuildContext, DynamicsPlan, DynamicsSource
from patrol_sumo.dynamics.profile import Interpolation, SpeedProfile
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.kinematics import ramp_time
from patrol_sumo.params import NON_NEGATIVE


def table_profile(table: Any, ctx: BuildContext, interpolation: Interpolation, file: str) -> SpeedProfile:
    """Speed factors that make SUMO's stop-to-stop trips take a travel-time table's durations.

    The factor of an edge in a slot is its nominal cruise time over (duration − the acceleration
    and braking time at the slowed speed), so a vehicle that drives a whole trip within one slot
    takes the table's duration. Edges the table lacks keep their nominal speed.

    Raises:
        InputError: If the table misses a patrol edge or a slot.
    """
    table.validate(file, list(ctx.graph.edges))
    edges, durations = table.matrix("duration_s")
    times = np.sort(table.frame["time_s"].unique()).astype(float)
    cruise = np.array([[ctx.graph.nominal_time(u, v)] for u, v in edges])
    f = cruise / durations
    if ctx.vehicle is not None:
        v, a, b = ctx.vehicle
        for _ in range(3):  # the ramps shrink with the speed: a few fixed-point steps
            ramp = ramp_time(v * f, a, b)
            f = cruise / np.maximum(durations - ramp, 0.1 * durations)
    known = dict(zip(edges, f, strict=True))
    full = np.array([known.get(e, np.ones(len(times))) for e in ctx.graph.edges])
    return SpeedProfile(
        ctx.graph.edges, times, full, interpolation, str(table.meta.get("source", "travel-times"))
    )


@DYNAMICS.register("travel-times")
@dataclass(frozen=True)
class TravelTimesSource(DynamicsSource):
    """A travel-time profile table (``patrol-sumo fetch-routes`` output, or your own) replayed in SUMO.

    Speeds are set each slot so that SUMO's trip along each patrol edge takes the table's duration.

    Attributes:
        file: The table (``.parquet`` or ``.csv``: origin, destination, slot, time_s, duration_s, ...).
        interpolation: ``"hold"`` (each slot's speed until the next) or ``"linear"``.
        fit: ``"patrol-edges"``: one road per patrol edge (the abstract network); ``"roads"``: fit
            per-road factors by NNLS over the routes of a real road network; ``"auto"`` picks by graph.
    """

    summary: ClassVar[str] = "replay a travel-time table (e.g. Google Routes, 10-minute slots) as speed edits"
    clock_times: ClassVar[bool] = True  # slots are times of day
    file: Path
    interpolation: Interpolation = "hold"
    fit: Literal["auto", "patrol-edges", "roads"] = "auto"

    def check(self, ctx: BuildContext) -> None:
        """Read the table and check it covers every patrol edge in every slot."""
        from patrol_sumo.travel.table import TravelTimeTable

        TravelTimeTable.load(self.file, list(ctx.graph.edges))

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        from patrol_sumo.travel.table import TravelTimeTable

        table = TravelTimeTable.load(self.file, list(ctx.graph.edges))
        return _table_plan(table, ctx, self.interpolation, str(self.file), self.fit)


@DYNAMICS.register("synthetic-city")
@dataclass(frozen=True)
class SyntheticCitySource(DynamicsSource):
    """A SYNTHETIC 24-h city profile (AM/PM peaks, correlated edges) from the graph's free-flow times.

    Calibrated to public Bristol figures (all-day mean multiplier ≈ 1.29, inter-edge correlation
    ≈ 0.74); never Google data.

    Attributes:
        seed: The profile instance.
        interpolation: ``"hold"`` or ``"linear"`` between the 10-minute slots.
        fit: As for ``travel-times``.
    """

    summary: ClassVar[str] = (
        "SYNTHETIC 24-h city travel times with AM/PM peaks (calibrated to Bristol figures)"
    )
    clock_times: ClassVar[bool] = True  # the day starts at midnight
    seed: Annotated[int, NON_NEGATIVE] = 1
    interpolation: Interpolation = "hold"
    fit: Literal["auto", "patrol-edges", "roads"] = "auto"

    def table(self, graph: PatrolGraph) -> Any:
        """The synthetic travel-time table for ``graph`` (free flow = nominal times)."""
        from patrol_sumo.travel.synthetic import synthetic_profile

        edges = list(graph.edges)
        return synthetic_profile(
            edges,
            {e: graph.nominal_time(*e) for e in edges},
            {e: graph.length(*e) for e in edges},
            self.seed,
        )

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        return _table_plan(self.table(ctx.graph), ctx, self.interpolation, "synthetic", self.fit)


def _table_plan(
    table: Any, ctx: BuildContext, interpolation: Interpolation, file: str, fit: str
) -> DynamicsPlan:
    profile = table_profile(table, ctx, interpolation, file)
    if fit == "patrol-edges" or (fit == "auto" and ctx.road is None):
        return DynamicsPlan(profile, table=table)
    if ctx.road is None:
        raise InputError(
            [Problem(file, "dynamics.fit", "'roads' needs a road-network graph (sumo_net or geojson)")]
        )
    from patrol_sumo.dynamics.road_fit import fit_road_factors, route_usage

    roads, usage = route_usage(ctx.road, ctx.vehicle[0] if ctx.vehicle is not None else float("inf"))
    edges, durations = table.matrix("duration_s")
    index = {e: i for i, e in enumerate(edges)}
    rows = np.array([durations[index[e]] for e in ctx.road.graph.edges])
    cruise = usage.sum(axis=1)
    if ctx.free_flow_trips is not None:
        # what a trip costs beyond its roads' length / speed, measured (junctions, turns, ramps)
        overhead = np.array([ctx.free_flow_trips[e] for e in ctx.road.graph.edges]) - cruise
        rows = rows - np.maximum(overhead, 0.0)[:, None]
    elif ctx.vehicle is not None:
        v, a, b = ctx.vehicle
        rows = rows - ramp_time(v, a, b)  # the stop-to-stop ramps
    fitted = fit_road_factors(usage, np.maximum(rows, 1.0), roads, profile.times)
    return DynamicsPlan(profile, road_fit=fitted, table=table)
