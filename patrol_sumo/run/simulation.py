"""The run loop as an object a user can step: :class:`Simulation`.

Building a simulation has no side effects; entering it (``with Simulation(scenario) as sim:``)
builds the network and the dynamics, starts the world and places the agents at t = 0. Each
:meth:`Simulation.step` then advances to the next arrivals (or by ``dt``); every arrival is
recorded by the ground-truth monitor and handed to its agent, whose next target goes to the world.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from types import TracebackType
from typing import Any, Self

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.agents import CommsBus
from patrol_sumo.beliefs import BELIEFS
from patrol_sumo.clock import format_clock
from patrol_sumo.dynamics import SpeedProfile
from patrol_sumo.dynamics.profile import with_changes
from patrol_sumo.errors import InputError, PluginError, SimulationError
from patrol_sumo.monitor import IdlenessMonitor
from patrol_sumo.run.recorder import WeightRecorder
from patrol_sumo.run.results import (
    RunRecord,
    RunResult,
    agents_frame,
    idleness_frame,
    run_manifest,
    summarise,
    visits_frame,
)
from patrol_sumo.run.seeds import RunSeeds, draw_starts
from patrol_sumo.run.setup import (
    build_layout,
    build_plan,
    make_agents,
    run_id,
    starting_prior,
    sumo_options,
    sumo_start_error,
)
from patrol_sumo.run.truth import TripOracle, TrueWeights, edge_matrix
from patrol_sumo.scenario import Scenario
from patrol_sumo.strategies import AgentContext, Strategy
from patrol_sumo.world.base import Arrival, World
from patrol_sumo.world.connection import SumoStartError
from patrol_sumo.world.graph_world import GraphLayout, GraphWorld
from patrol_sumo.world.gui import GuiOptions
from patrol_sumo.world.layout import Layout, RoadLayout
from patrol_sumo.world.sumo_world import SumoOptions, SumoWorld

log = logging.getLogger("patrol_sumo.run")

#: Builds the world of a run from its layout, vehicle and SUMO options (tests pass a fake).
WorldFactory = Callable[[Layout, Any, SumoOptions], World]


@dataclass(frozen=True)
class AgentView:
    """What one agent is doing and believes now, read-only.

    The agent's own knowledge is named as such (``estimated_idleness``, ``believed_weights``);
    the truth is the simulation's (:attr:`Simulation.true_idleness`, :attr:`Simulation.true_weights`).

    Attributes:
        index: Agent index.
        vertex: The vertex it last reached (or started at).
        target: Where it is heading (``vertex`` before its first decision).
        position: Where its vehicle is, ``(x, y)`` in metres on the network.
        trip_elapsed: Seconds since it left ``vertex`` for ``target`` (0 before it leaves).
        estimated_idleness: Its own estimate of every vertex's idleness now (s).
        believed_weights: Its believed edge travel times, ``n × n`` (s); NaN where there is no edge.
    """

    index: int
    vertex: int
    target: int
    position: tuple[float, float]
    trip_elapsed: float
    estimated_idleness: NDArray[np.float64]
    believed_weights: NDArray[np.float64]


class Simulation:
    """One run of a scenario, stepped from Python; a context manager.

    Example::

        with Simulation(scenario) as sim:
            sim.run_until(300.0)
            sim.set_edge_factor(6, 7, 0.1)
            result = sim.run()

    Args:
        scenario: The validated scenario.
        backend: The API to SUMO: ``"auto"`` (traci where other traffic makes SUMO's own steps
            most of the run, libsumo otherwise: see :func:`~patrol_sumo.run.setup.chosen_backend`),
            ``"libsumo"`` or ``"traci"`` (``gui`` forces traci), all giving the same simulation;
            or ``"graph"``: the graph world instead of SUMO (the scenario's ``world = "graph"``).
        gui: Show sumo-gui: ``True``, or :class:`~patrol_sumo.world.gui.GuiOptions` for the delay,
            the colour scale, screenshots. The view never changes the results.
        progress: Called with the simulation time after every step.
        cache_dir: Where built networks are cached.
        sumo_log: File for SUMO's own messages.
        world_factory: Builds the world instead of :class:`SumoWorld` (for tests of the loop).
        layout: The network binding to use instead of building one (with ``world_factory``, no
            SUMO tool runs at all).
        strategies: Agents whose strategy is made here instead of from the scenario, by index: a
            function of the agent's context (a mixed team; ``patrol_sumo.env`` puts its learners in).
    """

    def __init__(
        self,
        scenario: Scenario,
        *,
        backend: str = "auto",
        gui: bool | GuiOptions = False,
        progress: Callable[[float], None] | None = None,
        cache_dir: Path | None = None,
        sumo_log: Path | None = None,
        world_factory: WorldFactory | None = None,
        layout: Layout | None = None,
        strategies: Mapping[int, Callable[[AgentContext], Strategy]] | None = None,
    ) -> None:
        if backend == "graph":  # the world is part of the scenario (and of its run id)
            scenario, backend = scenario.replace(world="graph"), "libsumo"
        self.scenario = scenario
        self._backend, self._progress = backend, progress
        self._gui: GuiOptions | None = gui if isinstance(gui, GuiOptions) else GuiOptions() if gui else None
        self._cache_dir, self._sumo_log = cache_dir, sumo_log
        graph_world = scenario.world == "graph"
        if graph_world and gui:
            raise InputError([scenario.problem("scenario.world", "the graph world has no sumo-gui view")])
        self._world_factory: WorldFactory = world_factory or (GraphWorld if graph_world else SumoWorld)
        self._layout_given = layout
        self._strategies = dict(strategies or {})
        self._world: World | None = None
        self._closed = False

    # --- lifecycle ----------------------------------------------------------------------------
    def __enter__(self) -> Self:
        self.open()
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def open(self) -> None:
        """Build the network and dynamics, start the world and place the agents (t = 0).

        Raises:
            SimulationError: If it is already open or closed, or SUMO fails to start.
        """
        if self._world is not None or self._closed:
            raise SimulationError("a Simulation is opened once")
        sc = self.scenario
        self._started = datetime.now(UTC)
        self._wall0 = time.perf_counter()
        if self._layout_given is not None:
            layout = self._layout_given
        elif sc.world == "graph":  # no SUMO network: the patrol graph is the world's map
            layout = GraphLayout(sc.patrol_graph().graph)
        else:
            layout = build_layout(sc, self._cache_dir)
        graph = layout.graph
        self._road = layout.road if isinstance(layout, RoadLayout) else None
        seeds = RunSeeds(sc.seed)
        self.starts = tuple(sc.team.starts or draw_starts(seeds.starts(), graph.n, sc.team.size))
        n = len(self.starts)
        planned = sc
        if sc.world == "graph" and getattr(sc.dynamics, "fit", "patrol-edges") != "patrol-edges":
            # no roads to fit speeds to: the graph world drives the patrol edges' own factors
            planned = sc.replace(dynamics=dataclasses.replace(sc.dynamics, fit="patrol-edges"))  # type: ignore[call-arg]
        plan = build_plan(planned, layout, self._cache_dir)
        self._base_profile, self._road_fit = plan.profile, plan.road_fit
        self._options = sumo_options(sc, plan, seeds, self._backend, self._gui, self._sumo_log)
        driven = self._driven(layout, self._options) if sc.prior.kind == "driven" else None
        world = self._world_factory(layout, sc.vehicle, self._options)
        self._world = world
        try:
            self.graph = graph
            step = sc.sumo.step_length
            free_flow = edge_matrix(graph, layout.free_flow_times(sc.vehicle, step))
            prior, self._noise_clipped = starting_prior(sc, free_flow, graph, seeds, driven)
            self._truth = TrueWeights(
                layout,
                sc.vehicle,
                step,
                free_flow,
                plan.profile,
                world if plan.traffic else None,
                plan.truth_window,
            )
            blackouts = [
                (f.at, f.until if f.until is not None else math.inf, f.agent)
                for f in sc.faults
                if f.kind == "blackout"
            ]
            self._bus = CommsBus(
                n,
                latency=sc.comms.latency,
                range_m=sc.comms.range,
                loss=sc.comms.loss,
                rng=seeds.comms(),
                positions=world.agent_positions,
                blackouts=blackouts,
            )
            self._oracle = self._trip_oracle(layout, plan.profile, plan.traffic)
            future = self._oracle.at if self._oracle is not None else None
            self._agents = make_agents(sc, graph, prior, seeds, n, self._bus, self._truth.at, future)
            for index, make in self._strategies.items():
                agent = self._agents[index]
                agent.strategy = make(agent.context)
            self._recorder = WeightRecorder(sc.output.record_edges, self._truth.at)
            self._monitor = IdlenessMonitor(graph.n)
            self._changes: list[tuple[float, int, float]] = []
            self._edge_row = {e: i for i, e in enumerate(graph.edges)}
            self._profile = plan.profile
            log.info(
                "run %s: %s/%s, %d agents on %s (%d vertices), %.0f s",
                sc.name,
                sc.strategy.name,
                sc.belief.name,
                n,
                graph.name,
                graph.n,
                sc.duration,
            )
            self._next_edit = 0.0 if self._profile is not None else math.inf
            # breakdowns: (time, agent, down?) in time order; a return before a start at equal times
            self._events = sorted(
                [(f.at, f.agent, True) for f in sc.faults if f.kind == "breakdown" and f.agent is not None]
                + [(f.until, f.agent, False) for f in sc.faults
                   if f.kind == "breakdown" and f.agent is not None and f.until is not None],
                key=lambda e: (e[0], e[2]),
            )  # fmt: skip
            self._down: dict[int, float] = {}  # agent -> when it broke down
            self._downtime = [0.0] * n
            try:
                world.start(self.starts)
            except SumoStartError as exc:
                raise sumo_start_error(sc, exc) from None
            self._targets = list(self.starts)
            self._departed: list[float | None] = [None] * len(self.starts)
            for agent, v in zip(self._agents, self.starts, strict=True):
                self._monitor.visit(v, 0.0, agent.index)
                self._dispatch(agent.index, agent.begin(v, 0.0))
                self._recorder.record(agent, 0.0)
        except PluginError as exc:
            self.close()
            raise exc.in_run(self._label()) from exc
        except BaseException:
            self.close()
            raise

    def _driven(self, layout: Layout, options: SumoOptions) -> NDArray[np.float64]:
        """Every edge's time as the run's world drives it with no traffic, ``n × n`` (the driven prior).

        SUMO's is measured with the run's own options, its demand left out (once per network,
        POIs, vehicle and options; cached); any other world drives the layout's free-flow times
        exactly.
        """
        sc = self.scenario
        if self._world_factory is SumoWorld:
            from patrol_sumo.run.calibration import driven_times

            where = str(sc.folder / "scenario.toml")
            times = driven_times(layout, sc.vehicle, options, self._cache_dir, where)
        else:
            times = layout.free_flow_times(sc.vehicle, sc.sumo.step_length)
        return edge_matrix(layout.graph, times)

    def close(self) -> None:
        """End the simulation (SUMO closes); safe to call twice."""
        if self._world is not None and not self._closed:
            self._end_time = self._world.time
            self._command: list[str] = getattr(self._world, "command", lambda: [])()
            self._world.close()  # the world's last figures (SUMO's trip records) come as it closes
            self._stats = self._world.stats
            self._finished = datetime.now(UTC)
            self._wall = time.perf_counter() - self._wall0
        self._closed = True

    # --- stepping -----------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """The simulation time (s)."""
        return self._open_world().time

    @property
    def done(self) -> bool:
        """Whether the scenario's duration is reached."""
        return self.time >= self.scenario.duration

    def step(self, dt: float | None = None) -> list[Arrival]:
        """Advance to the next arrivals (or a speed change), or by ``dt`` simulated seconds.

        Never past the scenario's duration. Each arrival is recorded and its agent decides and
        is dispatched before this returns.

        Returns:
            The arrivals handled, in time order.
        """
        world = self._open_world()
        end = self.scenario.duration if dt is None else min(self.scenario.duration, world.time + dt)
        handled: list[Arrival] = []
        while world.time < end:
            handled += self._advance(end)
            if dt is None and handled:
                break
        return handled

    def run_until(self, t: float) -> None:
        """Advance to simulated time ``t`` (or the duration, if sooner)."""
        self._open_world()
        while self.time < min(t, self.scenario.duration):
            self._advance(min(t, self.scenario.duration))

    def run(self) -> RunResult:
        """Run to the scenario's duration, close the world and return the result."""
        self.run_until(self.scenario.duration)
        self.close()
        return self.result()

    def _trip_oracle(self, layout: Layout, profile: SpeedProfile | None, traffic: bool) -> TripOracle | None:
        """The future trip times for the oracle belief (only it reads them), if the future is known."""
        needs = BELIEFS.get(self.scenario.belief.name).needs_future
        if profile is None or traffic or not needs:
            return None
        sc = self.scenario
        return TripOracle(layout, sc.vehicle, sc.sumo.step_length, profile, sc.duration)

    def _faults_due(self, world: World) -> float:
        """Apply the breakdowns and returns due now; the time of the next one."""
        while self._events and self._events[0][0] <= world.time + 1e-9:
            _, agent, down = self._events.pop(0)
            if agent in world.stats.lost:
                continue
            if down and agent not in self._down:
                log.info("agent %d breaks down at t=%.1f", agent, world.time)
                world.remove(agent)
                self._down[agent] = world.time
            elif not down and agent in self._down:
                log.info("agent %d is back at t=%.1f", agent, world.time)
                world.restore(agent)
                self._downtime[agent] += world.time - self._down.pop(agent)
        return self._events[0][0] if self._events else math.inf

    def _advance(self, until: float) -> list[Arrival]:
        world, profile = self._open_world(), self._profile
        step = self.scenario.sumo.step_length
        next_fault = self._faults_due(world) if self._events else math.inf
        if profile is not None and world.time >= self._next_edit - 1e-9:
            # factors of second t hold for the step from t to t + 1
            if self._road_fit is not None:
                world.apply_road_factors(
                    self._road_fit.roads, self._road_fit.factors[:, profile.slot(world.time)]
                )
            else:
                world.apply_speed_factors(profile.at(world.time))
            self._next_edit = profile.next_change(world.time, step)
        view_at = world.next_view()
        arrivals = world.advance(until=min(until, self._next_edit, next_fault, view_at))
        for a in arrivals:
            agent = self._agents[a.agent]
            self._monitor.visit(a.vertex, a.time, a.agent, a.from_vertex, a.trip_time)
            try:
                target = agent.arrive(
                    a.vertex, a.from_vertex, a.time, a.trip_time, measured=not a.interrupted
                )
            except PluginError as exc:  # the run stops: say which
                raise exc.in_run(self._label()) from exc
            self._dispatch(a.agent, target)
            self._recorder.record(agent, a.time)
        if world.time >= view_at - 1e-9:
            world.show(self.true_idleness)
        if self._progress is not None:
            self._progress(world.time)
        return arrivals

    def _label(self) -> str:
        """``scenario/run-id``, as the results folder will be named."""
        return f"{self.scenario.name}/{run_id(self.scenario)}"

    def _dispatch(self, agent: int, target: int) -> None:
        self._targets[agent] = target
        self._departed[agent] = self.time
        self._open_world().dispatch(agent, target)

    # --- looking and intervening ---------------------------------------------------------
    @property
    def agents(self) -> tuple[AgentView, ...]:
        """Every agent's vertex, target, position, trip so far, idleness estimate and belief now."""
        t = self.time
        positions = self._open_world().agent_positions()
        off_edges = self._off_edges()
        views = []
        for a in self._agents:
            idle = a.idleness.at(t).copy()
            idle.setflags(write=False)
            believed = a.belief.weights(t).copy()
            believed[off_edges] = np.nan
            believed.setflags(write=False)
            target, left = self._targets[a.index], self._departed[a.index]
            views.append(
                AgentView(
                    index=a.index,
                    vertex=a.vertex,
                    target=target,
                    position=(float(positions[a.index, 0]), float(positions[a.index, 1])),
                    trip_elapsed=t - left if left is not None and target != a.vertex else 0.0,
                    estimated_idleness=idle,
                    believed_weights=believed,
                )
            )
        return tuple(views)

    def _off_edges(self) -> NDArray[np.bool_]:
        """``n × n``: true where ``(u, v)`` is not a patrol edge."""
        off = np.ones((self.graph.n, self.graph.n), dtype=bool)
        for u, v in self.graph.edges:
            off[u, v] = False
        return off

    @property
    def true_idleness(self) -> NDArray[np.float64]:
        """Ground-truth idleness of every vertex now (s since its last visit, or since t = 0)."""
        t = self.time
        return np.array([t - self._monitor.last_visit(v) for v in range(self.graph.n)])

    @property
    def true_weights(self) -> NDArray[np.float64]:
        """The true travel time of every patrol edge now, ``n × n`` (what ``omniscient`` knows)."""
        return self._truth.at(self.time)

    def set_edge_factor(self, u: int, v: int, factor: float) -> None:
        """Set patrol edge ``(u, v)``'s speed to nominal × ``factor`` from now to the end of the run.

        The change is a SUMO speed edit from the next step on; the truth (``omniscient``, the
        recorded true weights) sees it, and the run's ``profile.parquet`` records it. It overrides
        the scenario's profile on that edge; only ``(u, v)`` changes (call again for ``(v, u)``).

        Raises:
            ValueError: If ``(u, v)`` is not a patrol edge, ``factor`` is not in (0, 1], or the run
                fits speeds per road (``fit = "roads"``), where one patrol edge is many roads.
        """
        self._open_world()
        if (u, v) not in self._edge_row:
            raise ValueError(f"({u}, {v}) is not a patrol edge")
        if not (0 < factor <= self._options.speed_headroom) or not math.isfinite(factor):
            raise ValueError(f"factor must be in (0, {self._options.speed_headroom:g}], got {factor!r}")
        if self._road_fit is not None:
            raise ValueError("set_edge_factor is not available when speeds are fitted per road")
        self._changes.append((self.time, self._edge_row[(u, v)], float(factor)))
        self._profile = with_changes(self._base_profile, self.graph.edges, self._changes)
        self._truth.set_profile(self._profile)
        if self._oracle is not None and self._profile is not None:  # the oracle knows it from now on
            self._oracle.set_profile(self._profile)
        self._next_edit = self.time  # applied before the next step

    # --- results ------------------------------------------------------------------------------
    def result(self) -> RunResult:
        """The results so far (the whole run once it is done); closes nothing."""
        sc = self.scenario
        world = self._open_world(allow_closed=True)
        horizon = min(sc.duration, self._end_time if self._closed else world.time)
        if horizon <= 0:
            raise SimulationError("no results yet: the simulation has not advanced past t = 0")
        stats = self._stats if self._closed else world.stats
        rid = run_id(sc)
        visits = visits_frame(self._monitor)
        record = RunRecord(
            sc,
            rid,
            graph=self.graph,
            starts=self.starts,
            horizon=horizon,
            monitor=self._monitor,
            bus=self._bus,
            stats=stats,
            profile=self._profile,
            road_fit=self._road_fit,
            noise_clipped=self._noise_clipped,
            downtime=tuple(self._downtime_until(horizon, stats.lost)),
            lost=tuple(sorted(set(stats.lost) | {a for a in self._down if not self._returns(a)})),
            predictions=tuple(p for a in self._agents for p in a.predictions),
        )
        summary = summarise(record, visits)
        agents = agents_frame(record, visits)
        info = {
            "begin": sc.begin,
            "begin_clock": format_clock(sc.begin),
            **({"sumo_config": self._config_manifest()} if sc.sumo.config is not None else {}),
            **({"pois": self._poi_manifest()} if self._road is not None else {}),
            "sumo_seed": self._options.seed,
            "backend": self._options.backend,
            "sumo_command": self._command if self._closed else getattr(world, "command", lambda: [])(),
            "started_at": self._started.isoformat(),
            "finished_at": (self._finished if self._closed else datetime.now(UTC)).isoformat(),
        }
        wall = self._wall if self._closed else time.perf_counter() - self._wall0
        manifest = run_manifest(sc, stats, info, wall)
        log.info(
            "run %s done: mean idleness %.2f s, %d trips, %.1f s wall",
            rid,
            summary["mean_idleness"],
            summary["trips"],
            wall,
        )
        idleness = idleness_frame(self._monitor, horizon, sc.output.idleness_interval)
        frame = self._recorder.frame()
        road = self._road
        pois = road.pois_csv() if road is not None and road.generated else None
        return RunResult(
            sc, rid, self.starts, summary, visits, idleness, manifest, self._profile, frame, agents, pois
        )

    def _config_manifest(self) -> dict[str, Any]:
        """The ``sumo.config`` the run was built on: where each value came from, what went to SUMO."""
        from patrol_sumo.scenario.sumocfg import read_sumo_config

        sc = self.scenario
        assert sc.sumo.config is not None
        config = read_sumo_config(sc.sumo.config)
        return {
            "file": str(sc.sumo.config),
            "values_from": dict(sc.origins),
            "options_passed": list(config.options),
            "changes": [str(change) for change in sc.sumo_config_changes()],
        }

    def _poi_manifest(self) -> list[dict[str, Any]]:
        """Where each POI's stop is and how far the POI moved to it (m)."""
        road = self._road
        assert road is not None
        return [
            {"vertex": v, "label": snap.label, "road": stop.edge, "lane": stop.lane, "pos": stop.pos,
             "moved_m": round(snap.moved, 3), **({"note": snap.note} if snap.note else {})}
            for v, (stop, snap) in enumerate(zip(road.stops, road.snaps, strict=True))
        ]  # fmt: skip

    def _downtime_until(self, horizon: float, lost: dict[int, float]) -> list[float]:
        """Seconds each agent was off patrol up to ``horizon`` (down now, or lost, counts to it).

        An agent is never both: the world loses only vehicles that are on the road.
        """
        out = list(self._downtime)
        for a, since in (*self._down.items(), *lost.items()):
            out[a] += max(horizon - since, 0.0)
        return out

    def _returns(self, agent: int) -> bool:
        """Whether a broken-down agent has a return still to come."""
        return any(a == agent and not down for _, a, down in self._events)

    # --- wiring -------------------------------------------------------------------------------
    @property
    def world(self) -> World:
        """The world the run drives (a :class:`SumoWorld` unless a ``world_factory`` was given)."""
        return self._open_world(allow_closed=True)

    def _open_world(self, allow_closed: bool = False) -> World:
        if self._world is None:
            raise SimulationError("the Simulation is not open: use it in a with block or call open()")
        if self._closed and not allow_closed:
            raise SimulationError("the Simulation is closed")
        return self._world
