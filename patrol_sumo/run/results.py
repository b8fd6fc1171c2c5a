"""What a run produced: the :class:`RunResult`, its summary and manifest, and its results folder.

The run loop (:class:`~patrol_sumo.run.simulation.Simulation`) hands over what it measured; this
module turns it into tidy tables and metrics, and writes ``<root>/<scenario>/<run-id>/`` atomically.
"""

from __future__ import annotations

import json
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

import patrol_sumo
from patrol_sumo.agents import CommsBus
from patrol_sumo.atomic import atomic_directory
from patrol_sumo.dynamics import SpeedProfile, source_name
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.monitor import IdlenessMonitor
from patrol_sumo.monitor.idleness import Visit
from patrol_sumo.run.frames import typed_columns
from patrol_sumo.run.manifest import environment_manifest
from patrol_sumo.scenario import Scenario
from patrol_sumo.world.base import WorldStats


@dataclass
class RunResult:
    """What one run produced.

    Attributes:
        scenario: The resolved scenario.
        run_id: Stable id of the run.
        starts: Start vertex per agent.
        summary: Metrics (deterministic for a given scenario and seed).
        visits: One row per visit: time, agent, vertex, from_vertex, trip_time.
        idleness: Idleness time series, long format: time, vertex, idleness.
        manifest: Versions, seed, git commit, start/end time and wall time.
        profile: The speed-factor profile the run applied, if any (manual changes included).
        weights: True and believed weights of the recorded edges at each decision (long format:
            time, agent, from_vertex, to_vertex, believed, true); empty if none were recorded.
        agents: One row per agent: what it did and what SUMO measured of its vehicle.
        pois: The POIs as ``pois.csv`` text when they were spread over the network, else ``None``.
    """

    scenario: Scenario
    run_id: str
    starts: tuple[int, ...]
    summary: dict[str, Any]
    visits: pd.DataFrame
    idleness: pd.DataFrame
    manifest: dict[str, Any] = field(default_factory=dict)
    profile: SpeedProfile | None = None
    weights: pd.DataFrame = field(default_factory=pd.DataFrame)
    agents: pd.DataFrame = field(default_factory=pd.DataFrame)
    pois: str | None = None


def visits_frame(monitor: IdlenessMonitor) -> pd.DataFrame:
    """One row per visit: ``time, agent, vertex, from_vertex, trip_time``."""
    # visits are named tuples: their fields transposed are the columns
    visits = monitor.visits
    by_field = dict(zip(Visit._fields, zip(*visits, strict=True), strict=True)) if visits else {}
    return typed_columns(
        by_field,
        {
            "time": "float64",
            "agent": "int32",
            "vertex": "int32",
            "from_vertex": "int32",
            "trip_time": "float64",
        },
    )


def idleness_frame(monitor: IdlenessMonitor, horizon: float, interval: float) -> pd.DataFrame:
    """Idleness of every vertex every ``interval`` s up to ``horizon``: ``time, vertex, idleness``."""
    times, values = monitor.series(horizon, interval)
    return pd.DataFrame(
        {
            "time": np.repeat(times, monitor.n),
            "vertex": np.tile(np.arange(monitor.n, dtype=np.int32), len(times)),
            "idleness": values.reshape(-1),
        }
    )


@dataclass(frozen=True)
class RunRecord:
    """What the run loop measured, handed to :func:`summarise`.

    Attributes:
        scenario: The scenario.
        run_id: Its id.
        graph: The patrol graph.
        starts: Start vertex per agent.
        horizon: The end of the measured time (s): the duration for a finished run.
        monitor: The ground-truth visits.
        bus: The comms bus (message counts).
        stats: The world's counts.
        profile: The profile applied (manual changes included), if any.
        road_fit: The per-road fit applied, if any.
        noise_clipped: Fraction of noisy prior multipliers raised to the floor, if noise was on.
        downtime: Seconds each agent was off patrol (broken down or lost).
        predictions: ``(believed, measured)`` time of every trip along one edge (the belief when the
            edge was chosen, the trip time measured on arrival).
        lost: Agents that stopped patrolling for good (lost in SUMO, or broken down with no return).
    """

    scenario: Scenario
    run_id: str
    graph: PatrolGraph
    starts: tuple[int, ...]
    horizon: float
    monitor: IdlenessMonitor
    bus: CommsBus
    stats: WorldStats
    profile: SpeedProfile | None
    road_fit: Any
    noise_clipped: float | None
    downtime: tuple[float, ...] = ()
    lost: tuple[int, ...] = ()
    predictions: tuple[tuple[float, float], ...] = ()


def belief_error(predictions: tuple[tuple[float, float], ...]) -> dict[str, float | None]:
    """How far the believed trip times were from the measured ones, relative to the measured.

    ``belief_trip_error`` is the mean of ``|believed - measured| / measured`` over the trips,
    ``belief_trip_bias`` the mean of ``(believed - measured) / measured`` (negative: too optimistic).
    """
    if not predictions:
        return {"belief_trip_error": None, "belief_trip_bias": None}
    b, m = np.array(predictions, dtype=float).T
    rel = (b - m) / m
    return {"belief_trip_error": float(np.abs(rel).mean()), "belief_trip_bias": float(rel.mean())}


def agents_frame(rec: RunRecord, visits: pd.DataFrame) -> pd.DataFrame:
    """One row per agent: start, trips, and its vehicle's distance, waiting, CO2, fuel and insertion wait."""
    n = len(rec.starts)
    stats = rec.stats
    trips = visits[visits["trip_time"] > 0].groupby("agent").size().reindex(range(n), fill_value=0)
    figures = [stats.patrol.get(a) for a in range(n)]

    def column(name: str) -> list[float | None]:
        return [getattr(f, name) if f is not None else None for f in figures]

    return pd.DataFrame(
        {
            "agent": np.arange(n, dtype=np.int32),
            "start": np.array(rec.starts, dtype=np.int32),
            "trips": trips.to_numpy(dtype=np.int64),
            "distance_m": pd.array(column("distance"), dtype="Float64"),
            "waiting_time_s": pd.array(column("waiting_time"), dtype="Float64"),
            "co2_g": pd.array(column("co2"), dtype="Float64"),
            "fuel_g": pd.array(column("fuel"), dtype="Float64"),
            "insertion_wait_s": [stats.insertion_wait.get(a, 0.0) for a in range(n)],
            "downtime_s": list(rec.downtime) if rec.downtime else [0.0] * n,
        }
    )


def _fleet(stats: WorldStats) -> dict[str, Any]:
    """The patrol fleet's and the background traffic's figures (SUMO's)."""
    figures = list(stats.patrol.values())

    def total(name: str) -> float | None:
        return float(sum(getattr(f, name) for f in figures)) if figures else None

    return {
        "traffic_departed": stats.traffic_departed,
        "traffic_arrived": stats.traffic_arrived,
        "traffic_mean_travel_time": (
            stats.traffic_travel_time / stats.traffic_arrived if stats.traffic_arrived else None
        ),
        "traffic_teleports": stats.teleports - stats.patrol_teleports,
        "patrol_distance": total("distance"),
        "patrol_waiting_time": total("waiting_time"),
        "patrol_co2": total("co2"),
        "patrol_fuel": total("fuel"),
        "patrol_insertion_wait": float(sum(stats.insertion_wait.values())),
    }


def summarise(rec: RunRecord, visits: pd.DataFrame) -> dict[str, Any]:
    """The run's metrics (``summary.json``): deterministic for a scenario and seed."""
    sc, graph, profile, road_fit, T = rec.scenario, rec.graph, rec.profile, rec.road_fit, rec.horizon
    idle = rec.monitor.summary(T)
    trip_time = visits["trip_time"]
    trips = trip_time[trip_time > 0]  # a Series (its mean is pandas'), without copying the whole table
    stats, bus = rec.stats, rec.bus
    return {
        "scenario": sc.name,
        "run_id": rec.run_id,
        "strategy": sc.strategy.name,
        "belief": sc.belief.name,
        "agents": len(rec.starts),
        "seed": sc.seed,
        "begin": sc.begin,
        "world": sc.world,
        "starts": list(rec.starts),
        "map": graph.name,
        "vertices": graph.n,
        "edges": len(graph.edges),
        **idle.as_dict(),
        "trips": int(len(trips)),
        "mean_trip_time": float(trips.mean()) if len(trips) else None,
        **belief_error(rec.predictions),
        "dynamics": source_name(sc.dynamics),
        "profile_digest": profile.digest() if profile is not None else None,
        "profile_inverse_mean": profile.inverse_mean(T) if profile is not None else None,
        "profile_blocked_fraction": profile.blocked_fraction(T) if profile is not None else None,
        "road_fit_rms_residual": float(road_fit.residuals.mean()) if road_fit is not None else None,
        "road_fit_max_residual": road_fit.max_residual if road_fit is not None else None,
        "prior": sc.prior.kind,
        "prior_noise": sc.prior.noise,
        "prior_noise_clipped_fraction": rec.noise_clipped,
        "messages_sent": bus.sent,
        "messages_lost": bus.lost,
        "messages_out_of_range": bus.out_of_range,
        "messages_delivered": bus.delivered,
        "teleports": stats.teleports,
        "patrol_teleports": stats.patrol_teleports,
        "collisions": stats.collisions,
        "patrol_reinserted": stats.patrol_reinserted,
        "speed_edits": stats.speed_edits,
        **_fleet(stats),
        **(
            {
                "agents_lost": len(rec.lost),
                "lost_agents": list(rec.lost),
                "agent_downtime": list(rec.downtime),
                "messages_blacked_out": bus.blacked_out,
            }
            if sc.faults or rec.lost
            else {"agents_lost": 0}
        ),
    }


def patrol_warnings(summary: Mapping[str, Any]) -> list[str]:
    """What a run's summary shows the patrol failed to do, one line each (none for a baseline run).

    Args:
        summary: A run's summary (``summary.json``).
    """
    if not summary["agents"]:
        return []
    n, duration = summary["vertices"], summary["duration"]
    if not summary["trips"]:
        return [
            f"no trip finished in {duration:g} s: no POI was visited but the {summary['agents']} starts; "
            "run longer, or check the patrol edges' times (patrol-sumo validate estimates them)"
        ]
    unvisited = summary["unvisited_vertices"]
    if unvisited:
        return [
            f"{unvisited} of {n} POIs were never visited in {duration:g} s (their idleness is the whole "
            "run): more agents, a longer run or fewer POIs"
        ]
    return []


def run_plugins(scenario: Scenario) -> list[str]:
    """The plug-ins that define the run's strategy, belief and dynamics source (files or modules)."""
    from patrol_sumo.beliefs import BELIEFS
    from patrol_sumo.plugins import plugin_of
    from patrol_sumo.strategies import STRATEGIES

    classes: list[type] = [type(scenario.dynamics)]
    for registry, name in ((STRATEGIES, scenario.strategy.name), (BELIEFS, scenario.belief.name)):
        try:
            classes.append(registry.get(name))
        except KeyError:  # a baseline's unused names
            continue
    return list(dict.fromkeys(p for p in map(plugin_of, classes) if p is not None))


def run_manifest(
    scenario: Scenario, stats: WorldStats, run_info: dict[str, Any], wall_time: float
) -> dict[str, Any]:
    """Versions, seeds, the SUMO command, start and end times, wall time, plug-ins (``manifest.json``)."""
    return (
        environment_manifest()
        | {"seed": scenario.seed}
        | run_info
        | {"wall_time_s": wall_time, "sim_steps": stats.steps, "package_version": patrol_sumo.__version__}
        | {"plugins": run_plugins(scenario)}
    )


def _json(data: Any) -> str:
    return json.dumps(data, indent=2, sort_keys=True, default=str) + "\n"


#: Parquet files of recently written profiles by digest: a sweep's runs share a few instances.
_PROFILE_FILES: OrderedDict[str, bytes] = OrderedDict()


def _profile_file(profile: SpeedProfile) -> bytes:
    """``profile.parquet``'s bytes, encoded once per profile instance (content digest) per process."""
    digest = profile.digest()
    data = _PROFILE_FILES.get(digest)
    if data is None:
        data = _PROFILE_FILES[digest] = profile.to_parquet_bytes()
        while len(_PROFILE_FILES) > 16:
            _PROFILE_FILES.popitem(last=False)
    else:
        _PROFILE_FILES.move_to_end(digest)
    return data


def write_run(result: RunResult, root: Path, *, plot: bool = False) -> Path:
    """Write ``config.json``, ``manifest.json``, ``summary.json``, ``visits.parquet``, ``idleness.parquet``.

    The folder is filled beside its final place and renamed into it, so a reader never sees a
    half-written run; an earlier run with the same id is replaced whole.

    Args:
        result: The run.
        root: Results root (``results``).
        plot: Also write ``idleness.png``.

    Returns:
        The run folder.
    """
    final = root / result.scenario.name / result.run_id
    from patrol_sumo.plugins import recorded_from

    manifest = dict(result.manifest)
    if manifest.get("plugins"):  # relative to the run folder
        manifest["plugins"] = recorded_from(manifest["plugins"], final)
    with atomic_directory(final) as tmp:
        (tmp / "config.json").write_text(_json(result.scenario.to_dict()), encoding="utf-8")
        (tmp / "manifest.json").write_text(_json(manifest), encoding="utf-8")
        (tmp / "summary.json").write_text(_json(result.summary), encoding="utf-8")
        result.visits.to_parquet(tmp / "visits.parquet", index=False)
        result.idleness.to_parquet(tmp / "idleness.parquet", index=False)
        if result.profile is not None:
            (tmp / "profile.parquet").write_bytes(_profile_file(result.profile))
        if len(result.weights):
            result.weights.to_parquet(tmp / "weights.parquet", index=False)
        if len(result.agents):
            result.agents.to_parquet(tmp / "agents.parquet", index=False)
        if result.pois is not None:
            (tmp / "pois.csv").write_text(result.pois, encoding="utf-8")
        if plot and len(result.weights):
            from patrol_sumo.report.plots import plot_weights

            plot_weights(
                result.weights, tmp / "weights.png", title=f"{result.scenario.name} · {result.run_id}"
            )
        if plot:
            from patrol_sumo.report.plots import plot_idleness

            plot_idleness(
                result.idleness, tmp / "idleness.png", title=f"{result.scenario.name} · {result.run_id}"
            )
    return final
