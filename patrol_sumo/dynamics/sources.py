"""Where a run's dynamics come from: a scenario's ``[dynamics]`` table, one dataclass per source.

Each source is a frozen dataclass of its parameters (validated like strategy parameters) with a
``build`` method that turns it into a :class:`DynamicsPlan` for one run.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, ClassVar, Literal

import numpy as np
import pandas as pd

from patrol_sumo.dynamics import synthetic
from patrol_sumo.dynamics.profile import Interpolation, SpeedProfile, from_long_frame
from patrol_sumo.dynamics.traffic import random_trips
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.patrol_graph import PatrolGraph


@dataclass(frozen=True)
class BuildContext:
    """What a source needs to build a run's dynamics.

    Attributes:
        graph: The patrol graph.
        duration: The run's horizon (s).
        seed: The run seed (a profile's seed defaults to it).
        net_file: The SUMO network.
        cache_dir: Cache root for generated files.
        vehicle: ``(max speed, accel, decel)`` of the patrol vehicle, to match trip times exactly.
        road: The road-network binding (routes and stops) when patrol edges are routed over roads.
        free_flow_trips: Measured free-flow stop-to-stop trip time per patrol edge on that network.
    """

    graph: PatrolGraph
    duration: float
    seed: int
    net_file: Path | None = None
    cache_dir: Path | None = None
    vehicle: tuple[float, float, float] | None = None
    road: Any = None
    free_flow_trips: dict[tuple[int, int], float] | None = None


@dataclass(frozen=True)
class DynamicsPlan:
    """A run's dynamics.

    Attributes:
        profile: Speed factors to apply as SUMO speed edits, or ``None``.
        route_files: Background traffic for SUMO (``-r``).
        traffic: Whether congestion comes from SUMO traffic (the omniscient belief then reads SUMO's
            current edge travel times).
        truth_window: Averaging time constant for those readings (s).
        road_fit: Per-road speed factors to apply instead of ``profile`` (whose per-patrol-edge
            factors then only describe the truth), on a real road network.
    """

    profile: SpeedProfile | None = None
    route_files: tuple[Path, ...] = ()
    traffic: bool = False
    truth_window: float = 60.0
    road_fit: Any = None


@dataclass(frozen=True)
class DynamicsSource:
    """Base of the sources; ``summary`` is the catalogue line."""

    summary: ClassVar[str] = ""

    def resolve(self, folder: Path, file: str) -> tuple[DynamicsSource, list[Problem]]:
        """Resolve relative paths against the scenario folder and check that they exist."""
        return self, []

    def build(self, ctx: BuildContext) -> DynamicsPlan:
        """The dynamics of one run."""
        raise NotImplementedError


@dataclass(frozen=True)
class NoDynamics(DynamicsSource):
    """No dynamics: every edge at its nominal speed."""

    summary: ClassVar[str] = "every edge at its nominal speed"

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        return DynamicsPlan()


def _undirected(graph: PatrolGraph) -> list[tuple[int, int]]:
    return sorted({(min(u, v), max(u, v)) for u, v in graph.edges})


@dataclass(frozen=True)
class _Synthetic(DynamicsSource):
    seed: int | None = None
    resolution: float = 1.0

    generator: ClassVar[Any]
    kind: ClassVar[str]

    def params(self) -> Any:
        raise NotImplementedError

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        steps = max(int(math.ceil(ctx.duration / self.resolution)), 1)
        pairs = _undirected(ctx.graph)
        seed = ctx.seed if self.seed is None else self.seed
        # one stream per undirected edge, keyed by the edge, so edges are independent
        rows: dict[tuple[int, int], np.ndarray] = {}
        for u, v in pairs:
            rng = np.random.default_rng(np.random.SeedSequence([seed, u, v]))
            rows[(u, v)] = type(self).generator(steps, self.resolution, rng, self.params())
        edges = ctx.graph.edges
        factors = np.array([rows[(min(u, v), max(u, v))] for u, v in edges])
        times = np.arange(steps, dtype=float) * self.resolution
        return DynamicsPlan(SpeedProfile(edges, times, factors, "hold", self.kind))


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
    edges: tuple[tuple[int, ...], ...] = ()
    factor: float = 0.1
    start: float = 0.0
    end: float | None = None
    both_directions: bool = True

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        chosen = {(int(e[0]), int(e[1])) for e in self.edges}
        if self.both_directions:
            chosen |= {(v, u) for u, v in chosen if ctx.graph.has_edge(v, u)}
        missing = sorted(e for e in chosen if not ctx.graph.has_edge(*e))
        if missing:
            raise InputError([Problem("scenario.toml", "dynamics.edges", f"not patrol edges: {missing}")])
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


def _resolve_file(folder: Path, file: str, key: str, value: str) -> tuple[Path, list[Problem]]:
    path = Path(value) if Path(value).is_absolute() else folder / value
    if not path.is_file():
        return path, [Problem(file, key, f"no such file: {value}")]
    return path.resolve(), []


@dataclass(frozen=True)
class ReplaySource(DynamicsSource):
    """Replay a travel-time table: ``from,to,time,travel_time`` rows per directed patrol edge.

    Each edge's factor is ``reference / travel_time(t)`` with the reference its fastest time in the
    table (or the graph's nominal time). ``time`` is seconds from the start of the run, e.g. every
    600 s for 10-minute slots; every edge needs a row at every time.

    Attributes:
        file: The CSV table.
        interpolation: ``"hold"`` (sample-and-hold each slot) or ``"linear"``.
        reference: ``"min"`` (each edge's fastest time) or ``"nominal"`` (the graph's nominal time).
        time_offset: Seconds subtracted from the table's times (to start mid-table).
        update_interval: With linear interpolation, how often speeds are edited (s).
    """

    summary: ClassVar[str] = "replay measured travel times per directed edge (e.g. 10-minute slots)"
    file: str = ""
    interpolation: Interpolation = "hold"
    reference: Literal["min", "nominal"] = "min"
    time_offset: float = 0.0
    update_interval: float = 10.0

    def resolve(self, folder: Path, file: str) -> tuple[DynamicsSource, list[Problem]]:  # noqa: D102
        if not self.file:
            return self, [Problem(file, "dynamics.file", "expected the travel-time CSV")]
        path, problems = _resolve_file(folder, file, "dynamics.file", self.file)
        return replace(self, file=str(path)), problems

    def read(self) -> pd.DataFrame:
        """The table, checked.

        Raises:
            InputError: If a column is missing or a value is not a number.
        """
        try:
            with open(self.file, newline="", encoding="utf-8") as fh:
                header = next(csv.reader(fh), [])
            df = pd.read_csv(self.file)
        except (OSError, ValueError) as exc:
            raise InputError([Problem(self.file, "", f"cannot read: {exc}")]) from None
        need = ["from", "to", "time", "travel_time"]
        missing = [c for c in need if c not in header]
        if missing:
            raise InputError([Problem(self.file, missing[0], f"missing column (expected {', '.join(need)})")])
        for col in need:
            values = pd.to_numeric(df[col], errors="coerce")
            if values.isna().any():
                row = int(values.isna().to_numpy().nonzero()[0][0]) + 2
                raise InputError(
                    [Problem(self.file, col, f"row {row}: expected a number, got {df[col].iloc[row - 2]!r}")]
                )
            df[col] = values
        return df

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        df = self.read()
        df = df.assign(time=df["time"] - self.time_offset)
        df = df[df["time"] >= 0]
        unknown = sorted(
            {(int(u), int(v)) for u, v in zip(df["from"], df["to"], strict=True)} - set(ctx.graph.edges)
        )
        if unknown:
            raise InputError([Problem(self.file, "from,to", f"not patrol edges of the graph: {unknown[:5]}")])
        frame = df.rename(columns={"from": "from_vertex", "to": "to_vertex"})
        times = from_long_frame(frame, "travel_time", self.file, self.interpolation, "replay")
        if self.reference == "min":
            ref = times.factors.min(axis=1, keepdims=True)
        else:
            ref = np.array([[ctx.graph.nominal_time(u, v)] for u, v in times.edges])
        factors = ref / times.factors
        # edges without data keep their nominal speed
        known = dict(zip(times.edges, factors, strict=True))
        edges = ctx.graph.edges
        full = np.array([known.get(e, np.ones(len(times.times))) for e in edges])
        profile = SpeedProfile(edges, times.times, full, self.interpolation, "replay")
        return DynamicsPlan(profile)


@dataclass(frozen=True)
class ProfileFileSource(DynamicsSource):
    """A saved profile (``profile.parquet`` from an earlier run's results), replayed as it is.

    Attributes:
        file: The Parquet file.
    """

    summary: ClassVar[str] = "a saved profile.parquet (reuse one instance across runs)"
    file: str = ""

    def resolve(self, folder: Path, file: str) -> tuple[DynamicsSource, list[Problem]]:  # noqa: D102
        if not self.file:
            return self, [Problem(file, "dynamics.file", "expected a profile.parquet")]
        path, problems = _resolve_file(folder, file, "dynamics.file", self.file)
        return replace(self, file=str(path)), problems

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        profile = SpeedProfile.load(Path(self.file))
        unknown = sorted(set(profile.edges) - set(ctx.graph.edges))
        if unknown:
            raise InputError([Problem(self.file, "", f"profile edges not in the graph: {unknown[:5]}")])
        known = dict(zip(profile.edges, profile.factors, strict=True))
        full = np.array([known.get(e, np.ones(len(profile.times))) for e in ctx.graph.edges])
        return DynamicsPlan(
            SpeedProfile(ctx.graph.edges, profile.times.copy(), full, profile.interpolation, profile.kind)
        )


@dataclass(frozen=True)
class TrafficSource(DynamicsSource):
    """Background traffic: random trips generated by SUMO's randomTrips, or given route files.

    Attributes:
        period: Mean time between background departures (s); smaller is heavier.
        begin: First departure (s).
        end: Last departure (s); default: the run's duration.
        fringe_factor: Weight of fringe edges as trip ends (randomTrips ``--fringe-factor``).
        min_distance: Shortest straight-line trip (m).
        vclass: SUMO vehicle class of the background vehicles.
        seed: randomTrips' seed (default: the scenario seed).
        route_files: SUMO route files to use instead of generating trips.
        truth_window: Time constant (s) over which the omniscient belief averages SUMO's current
            edge travel times.
    """

    summary: ClassVar[str] = "background vehicles from SUMO demand: congestion emerges in SUMO"
    period: float = 2.0
    begin: float = 0.0
    end: float | None = None
    fringe_factor: float = 1.0
    min_distance: float = 0.0
    vclass: str = "passenger"
    seed: int | None = None
    route_files: tuple[str, ...] = ()
    truth_window: float = 60.0

    def resolve(self, folder: Path, file: str) -> tuple[DynamicsSource, list[Problem]]:  # noqa: D102
        paths, problems = [], []
        for i, f in enumerate(self.route_files):
            p, pr = _resolve_file(folder, file, f"dynamics.route_files[{i}]", f)
            paths.append(str(p))
            problems += pr
        if self.period <= 0:
            problems.append(
                Problem(file, "dynamics.period", f"expected a positive number, got {self.period}")
            )
        return replace(self, route_files=tuple(paths)), problems

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        if self.route_files:
            return DynamicsPlan(
                route_files=tuple(Path(p) for p in self.route_files),
                traffic=True,
                truth_window=self.truth_window,
            )
        if ctx.net_file is None:
            raise ValueError("background traffic needs the SUMO network")
        trips = random_trips(
            ctx.net_file,
            begin=self.begin,
            end=self.end if self.end is not None else ctx.duration,
            period=self.period,
            seed=ctx.seed if self.seed is None else self.seed,
            fringe_factor=self.fringe_factor,
            min_distance=self.min_distance,
            vclass=self.vclass,
            cache_dir=ctx.cache_dir,
        )
        return DynamicsPlan(route_files=(trips,), traffic=True, truth_window=self.truth_window)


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
            ramp = v * f * (1 / (2 * a) + 1 / (2 * b))
            f = cruise / np.maximum(durations - ramp, 0.1 * durations)
    known = dict(zip(edges, f, strict=True))
    full = np.array([known.get(e, np.ones(len(times))) for e in ctx.graph.edges])
    return SpeedProfile(
        ctx.graph.edges, times, full, interpolation, str(table.meta.get("source", "travel-times"))
    )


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
    file: str = ""
    interpolation: Interpolation = "hold"
    fit: Literal["auto", "patrol-edges", "roads"] = "auto"

    def resolve(self, folder: Path, file: str) -> tuple[DynamicsSource, list[Problem]]:  # noqa: D102
        if not self.file:
            return self, [Problem(file, "dynamics.file", "expected a travel-time table (.parquet or .csv)")]
        path, problems = _resolve_file(folder, file, "dynamics.file", self.file)
        return replace(self, file=str(path)), problems

    def build(self, ctx: BuildContext) -> DynamicsPlan:  # noqa: D102
        from patrol_sumo.travel.table import TravelTimeTable

        table = TravelTimeTable.load(Path(self.file), list(ctx.graph.edges))
        return _table_plan(table, ctx, self.interpolation, self.file, self.fit)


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
    seed: int = 1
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
        return DynamicsPlan(profile)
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
        rows = rows - v * (1 / (2 * a) + 1 / (2 * b))  # the stop-to-stop ramps
    fitted = fit_road_factors(usage, np.maximum(rows, 1.0), roads, profile.times)
    return DynamicsPlan(profile, road_fit=fitted)


#: Dynamics sources by the name a scenario's ``[dynamics] source`` uses.
DYNAMICS: dict[str, type[DynamicsSource]] = {
    "none": NoDynamics,
    "blockages": BlockagesSource,
    "fast-walk": FastWalkSource,
    "smooth-walk": SmoothWalkSource,
    "closures": ClosuresSource,
    "replay": ReplaySource,
    "file": ProfileFileSource,
    "traffic": TrafficSource,
    "travel-times": TravelTimesSource,
    "synthetic-city": SyntheticCitySource,
}


def source_name(source: DynamicsSource) -> str:
    """The registry name of ``source``."""
    return next(name for name, cls in DYNAMICS.items() if type(source) is cls)
