"""Run one scenario on SUMO and collect the results."""

from __future__ import annotations

import hashlib
import json
import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from patrol_sumo import __version__
from patrol_sumo.agents import Agent, CommsBus
from patrol_sumo.beliefs import BELIEFS, BeliefContext
from patrol_sumo.beliefs.prior import noisy_prior
from patrol_sumo.dynamics import BuildContext, SpeedProfile, source_name
from patrol_sumo.graph.sources import load_graph
from patrol_sumo.graph.sumo_net import RoadStyle, build_sumo_net
from patrol_sumo.monitor import IdlenessMonitor
from patrol_sumo.run.manifest import environment_manifest
from patrol_sumo.run.recorder import WeightRecorder
from patrol_sumo.run.seeds import RunSeeds, draw_starts
from patrol_sumo.run.truth import TrueWeights, edge_matrix
from patrol_sumo.scenario import Catalog, Scenario
from patrol_sumo.strategies import STRATEGIES, StrategyContext
from patrol_sumo.world.layout import JunctionLayout, Layout, RoadLayout
from patrol_sumo.world.sumo_world import SumoOptions, SumoWorld

log = logging.getLogger("patrol_sumo.run")

#: Lane width of networks built from a patrol graph, by vehicle kind (m).
LANE_WIDTH = {"robot": 0.8, "car": 3.2}


def catalog() -> Catalog:
    """Parameter classes of every registered strategy and belief, for scenario validation."""
    return {
        "strategy": {name: cls.Params for name, cls in STRATEGIES},
        "belief": {name: cls.Params for name, cls in BELIEFS},
    }


def run_id(scenario: Scenario) -> str:
    """A stable id: the main factors plus a hash of the resolved configuration.

    Paths inside the scenario folder enter the hash relative to it, so the same scenario gives the
    same id wherever the folder is checked out.
    """
    config = {k: v for k, v in scenario.to_dict().items() if k != "folder"}
    text = json.dumps(config, sort_keys=True, default=str).replace(str(scenario.folder) + "/", "")
    digest = hashlib.sha256(text.encode()).hexdigest()[:8]
    factors = f"{scenario.strategy.name}-{scenario.belief.name}-n{scenario.team.size}-seed{scenario.seed}"
    return f"{factors}-{digest}"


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
        profile: The speed-factor profile the run applied, if any.
        weights: True and believed weights of the recorded edges at each decision (long format:
            time, agent, from_vertex, to_vertex, believed, true); empty if none were recorded.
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


def build_layout(scenario: Scenario, cache_dir: Path | None = None) -> Layout:
    """Load the patrol graph and bind it to a SUMO network (building one if needed)."""
    loaded = load_graph(scenario.graph, scenario.vehicle.max_speed)
    if loaded.road is not None:
        return RoadLayout(loaded.road)
    style = RoadStyle(speed=scenario.vehicle.max_speed, width=LANE_WIDTH.get(scenario.vehicle.kind, 3.2))
    return JunctionLayout(loaded.graph, build_sumo_net(loaded.graph, style, cache_dir))


def run_scenario(
    scenario: Scenario,
    *,
    backend: str = "libsumo",
    gui: bool = False,
    progress: Callable[[float], None] | None = None,
    cache_dir: Path | None = None,
    sumo_log: Path | None = None,
) -> RunResult:
    """Run ``scenario`` on SUMO.

    Args:
        scenario: The validated scenario.
        backend: ``"libsumo"`` or ``"traci"`` (``gui`` forces traci).
        gui: Show sumo-gui.
        progress: Called with the simulation time as the run advances.
        cache_dir: Where built networks are cached.
        sumo_log: File for SUMO's own messages.

    Returns:
        The run's results.
    """
    started = datetime.now(UTC)
    wall0 = time.perf_counter()
    layout = build_layout(scenario, cache_dir)
    graph = layout.graph
    seeds = RunSeeds(scenario.seed)
    starts = scenario.team.starts or draw_starts(seeds.starts(), graph.n, scenario.team.size)
    n = len(starts)

    free_flow_trips = None
    if isinstance(layout, RoadLayout) and getattr(scenario.dynamics, "fit", None) in ("auto", "roads"):
        from patrol_sumo.run.calibration import measure_free_flow

        free_flow_trips = measure_free_flow(layout, scenario.vehicle, scenario.sumo.step_length, cache_dir)
    plan = scenario.dynamics.build(
        BuildContext(
            graph,
            scenario.duration,
            scenario.seed,
            layout.net_file,
            cache_dir,
            (scenario.vehicle.max_speed, scenario.vehicle.accel, scenario.vehicle.decel),
            layout.road if isinstance(layout, RoadLayout) else None,
            free_flow_trips,
        )
    )
    profile = plan.profile
    road_fit = plan.road_fit

    extra: list[str] = []
    if scenario.sumo.additional:
        extra += ["-a", ",".join(str(p) for p in scenario.sumo.additional)]
    route_files = [*scenario.sumo.route_files, *plan.route_files]
    if route_files:
        extra += ["-r", ",".join(str(p) for p in route_files)]
    options = SumoOptions(
        step_length=scenario.sumo.step_length,
        seed=seeds.sumo(),
        backend="traci" if gui else backend,
        gui=gui,
        time_to_teleport=scenario.sumo.time_to_teleport,
        extra_args=(*extra, *scenario.sumo.extra_args),
        log_file=sumo_log,
        speed_headroom=max(
            1.0,
            float(road_fit.factors.max()) if road_fit is not None else 1.0,
            float(profile.factors.max()) if profile is not None else 1.0,
        ),
    )
    world = SumoWorld(layout, scenario.vehicle, options)

    step = scenario.sumo.step_length
    free_flow = edge_matrix(graph, layout.free_flow_times(scenario.vehicle, step))
    prior = free_flow if scenario.prior.kind == "free-flow" else graph.nominal_matrix()
    noise_clipped = None
    if scenario.prior.noise > 0:
        p = scenario.prior
        noisy = noisy_prior(prior, p.noise, seeds.prior(), p.noise_floor, p.noise_redraw)
        prior, noise_clipped = noisy.weights, noisy.clipped_fraction
        log.info("noisy prior: sigma %.3g, %.1f%% of edges raised to the floor", p.noise, 100 * noise_clipped)
    prior.setflags(write=False)
    truth = TrueWeights(
        layout, scenario.vehicle, step, free_flow, profile, world if plan.traffic else None, plan.truth_window
    )

    comms = scenario.comms
    bus = CommsBus(
        n,
        latency=comms.latency,
        range_m=comms.range,
        loss=comms.loss,
        rng=seeds.comms(),
        positions=world.agent_positions,
    )
    neighbours = tuple(graph.neighbours(v) for v in graph.vertices)
    strategy_cls, belief_cls = STRATEGIES.get(scenario.strategy.name), BELIEFS.get(scenario.belief.name)
    agents = []
    for i, (rng, belief_rng) in enumerate(zip(seeds.agents(n), seeds.beliefs(n), strict=True)):
        ctx = StrategyContext(agent=i, team_size=n, neighbours=neighbours, positions=graph.positions, rng=rng)
        belief = belief_cls(
            scenario.belief.params, BeliefContext(i, prior, graph.is_symmetric, belief_rng, truth.at)
        )
        agents.append(Agent(ctx, strategy_cls(scenario.strategy.params, ctx), belief, bus))
    recorder = WeightRecorder(scenario.output.record_edges, truth.at)

    monitor = IdlenessMonitor(graph.n)
    T = scenario.duration
    log.info(
        "run %s: %s/%s, %d agents on %s (%d vertices), %.0f s",
        scenario.name,
        scenario.strategy.name,
        scenario.belief.name,
        n,
        graph.name,
        graph.n,
        T,
    )
    next_edit = 0.0 if profile is not None else math.inf
    with world:
        world.start(starts)
        for agent, v in zip(agents, starts, strict=True):
            monitor.visit(v, 0.0, agent.index)
            world.dispatch(agent.index, agent.begin(v, 0.0))
            recorder.record(agent, 0.0)
        while world.time < T:
            if profile is not None and world.time >= next_edit - 1e-9:
                # factors of second t hold for the step from t to t + 1
                if road_fit is not None:
                    world.apply_road_factors(road_fit.roads, road_fit.factors[:, profile.slot(world.time)])
                else:
                    world.apply_speed_factors(profile.at(world.time))
                next_edit = profile.next_change(world.time, step)
            arrivals = world.advance(until=min(T, next_edit))
            for a in arrivals:
                monitor.visit(a.vertex, a.time, a.agent, a.from_vertex, a.trip_time)
                world.dispatch(a.agent, agents[a.agent].arrive(a.vertex, a.from_vertex, a.time, a.trip_time))
                recorder.record(agents[a.agent], a.time)
            if progress is not None:
                progress(world.time)
        stats = world.stats
        sumo_cmd = world.command()

    idle = monitor.summary(T)
    visits = pd.DataFrame(
        [(v.time, v.agent, v.vertex, v.from_vertex, v.trip_time) for v in monitor.visits],
        columns=["time", "agent", "vertex", "from_vertex", "trip_time"],
    ).astype(
        {
            "time": "float64",
            "agent": "int32",
            "vertex": "int32",
            "from_vertex": "int32",
            "trip_time": "float64",
        }
    )
    trips = visits[visits["trip_time"] > 0]["trip_time"]
    times, values = monitor.series(T, scenario.output.idleness_interval)
    idleness = pd.DataFrame(
        {
            "time": np.repeat(times, graph.n),
            "vertex": np.tile(np.arange(graph.n, dtype=np.int32), len(times)),
            "idleness": values.reshape(-1),
        }
    )
    rid = run_id(scenario)
    summary: dict[str, Any] = {
        "scenario": scenario.name,
        "run_id": rid,
        "strategy": scenario.strategy.name,
        "belief": scenario.belief.name,
        "agents": n,
        "seed": scenario.seed,
        "starts": list(starts),
        "map": graph.name,
        "vertices": graph.n,
        "edges": len(graph.edges),
        **idle.as_dict(),
        "trips": int(len(trips)),
        "mean_trip_time": float(trips.mean()) if len(trips) else None,
        "dynamics": source_name(scenario.dynamics),
        "profile_digest": profile.digest() if profile is not None else None,
        "profile_inverse_mean": profile.inverse_mean(T) if profile is not None else None,
        "profile_blocked_fraction": profile.blocked_fraction(T) if profile is not None else None,
        "road_fit_rms_residual": float(road_fit.residuals.mean()) if road_fit is not None else None,
        "road_fit_max_residual": road_fit.max_residual if road_fit is not None else None,
        "prior": scenario.prior.kind,
        "prior_noise": scenario.prior.noise,
        "prior_noise_clipped_fraction": noise_clipped,
        "messages_sent": bus.sent,
        "messages_lost": bus.lost,
        "messages_out_of_range": bus.out_of_range,
        "messages_delivered": bus.delivered,
        "teleports": stats.teleports,
        "patrol_teleports": stats.patrol_teleports,
        "collisions": stats.collisions,
        "patrol_reinserted": stats.patrol_reinserted,
        "speed_edits": stats.speed_edits,
    }
    wall = time.perf_counter() - wall0
    manifest = environment_manifest() | {
        "seed": scenario.seed,
        "sumo_seed": options.seed,
        "backend": options.backend,
        "sumo_command": sumo_cmd,
        "started_at": started.isoformat(),
        "finished_at": datetime.now(UTC).isoformat(),
        "wall_time_s": wall,
        "sim_steps": stats.steps,
        "package_version": __version__,
    }
    log.info(
        "run %s done: mean idleness %.2f s, %d trips, %.1f s wall", rid, idle.mean_idleness, len(trips), wall
    )
    return RunResult(
        scenario, rid, tuple(starts), summary, visits, idleness, manifest, profile, recorder.frame()
    )
