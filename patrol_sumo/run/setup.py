"""What a run is built from, before anything moves: its id, its network binding and its dynamics.

:func:`build_plan` is the one way a scenario's dynamics are built, used by the run, ``plot-profile``,
``plot-travel-times`` and the tests, so that all of them see the same profile (and digest).
"""

from __future__ import annotations

import functools
import hashlib
import json
import logging
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.agents import Agent
from patrol_sumo.beliefs import BELIEFS, BeliefContext
from patrol_sumo.beliefs.prior import noisy_prior
from patrol_sumo.comms import CommsBus
from patrol_sumo.dynamics import BuildContext, DynamicsPlan
from patrol_sumo.errors import InputError, PatrolSumoError, Problem, SimulationError
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.graph.road_net import SPREAD_METHOD
from patrol_sumo.graph.sumo_net import RoadStyle, build_sumo_net
from patrol_sumo.run.seeds import RunSeeds
from patrol_sumo.scenario import Scenario
from patrol_sumo.strategies import STRATEGIES, AgentContext
from patrol_sumo.strategies.network_weights import SHIPPED, shipped_file
from patrol_sumo.world.connection import SumoStartError
from patrol_sumo.world.gui import GuiOptions
from patrol_sumo.world.layout import JunctionLayout, Layout, RoadLayout
from patrol_sumo.world.sumo_world import SumoOptions

log = logging.getLogger("patrol_sumo.run")

#: Lane width of networks built from a patrol graph, by vehicle kind (m).
LANE_WIDTH = {"robot": 0.8, "car": 3.2}


#: Keys that joined the configuration after run ids were first given out, with the value meaning
#: "as before": left out of the hash at that value, so that an older scenario's runs keep their ids.
LATER_DEFAULTS: dict[tuple[str, ...], Any] = {
    ("begin",): 0.0,
    ("world",): "sumo",
    ("vehicle", "vclass"): "passenger",
    ("vehicle", "routing"): "fixed",
    ("graph", "seed"): 1,
    ("graph", "loops"): None,  # the random source's
    ("sumo", "config"): None,
    ("sumo", "seed"): None,
    ("output", "fleet_figures"): None,
    ("dynamics", "volume"): None,  # the traffic source's
    ("dynamics", "volume_column"): "multiplier",
    ("dynamics", "volume_interval"): 3600.0,
    ("strategy", "params", "weights"): "published",  # mns and suns
}


def run_id(scenario: Scenario) -> str:
    """A stable id: the main factors plus a hash of the resolved configuration and its inputs' contents.

    Every input file (graph, POIs, networks, tables, profiles, route and additional files) enters
    the hash by the digest of its contents, not its path: an edited input gives a new id (so a
    resumed sweep re-runs it), and the same scenario gives the same id wherever it is checked out.
    """
    config = {k: v for k, v in scenario.to_dict().items() if k != "folder"}
    config["output"] = {k: v for k, v in config["output"].items() if k != "dir"}  # where, not what
    for path, default in LATER_DEFAULTS.items():
        *parents, last = path
        table = config
        for p in parents:
            table = table.get(p, {})
        if last in table and table[last] == default:
            del table[last]
    graph = config.get("graph", {})
    if isinstance(graph.get("pois"), int) and not isinstance(graph.get("pois"), bool):
        graph["pois_spread"] = SPREAD_METHOD  # POIs spread by another method are other POIs
    params = config.get("strategy", {}).get("params", {})
    if params.get("weights") in SHIPPED:  # a shipped weight set by name: its contents, not its name
        params["weights"] = str(shipped_file(params["weights"]))
    text = json.dumps(_with_digests(config), sort_keys=True, default=str)
    digest = hashlib.sha256(text.encode()).hexdigest()[:8]
    factors = f"{scenario.strategy.name}-{scenario.belief.name}-n{scenario.team.size}-seed{scenario.seed}"
    return f"{factors}-{digest}"


@functools.lru_cache(maxsize=256)
def file_digest(path: str, mtime_ns: int, size: int) -> str:
    """SHA-256 of a file's bytes (cached on path, modification time and size)."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:16]


def _with_digests(value: Any) -> Any:
    """``value`` with every string that names an existing absolute file replaced by its content digest."""
    if isinstance(value, dict):
        return {k: _with_digests(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_with_digests(v) for v in value]
    if isinstance(value, str) and value.startswith("/") and os.path.isfile(value):
        st = os.stat(value)
        return "sha256:" + file_digest(value, st.st_mtime_ns, st.st_size)
    return value


def build_layout(scenario: Scenario, cache_dir: Path | None = None) -> Layout:
    """Load the patrol graph and bind it to a SUMO network (building one if needed)."""
    loaded = scenario.patrol_graph()
    if loaded.road is not None:
        return RoadLayout(loaded.road)
    style = RoadStyle(speed=scenario.vehicle.max_speed, width=LANE_WIDTH.get(scenario.vehicle.kind, 3.2))
    return JunctionLayout(loaded.graph, build_sumo_net(loaded.graph, style, cache_dir))


def build_plan(
    scenario: Scenario, layout: Layout | None = None, cache_dir: Path | None = None
) -> DynamicsPlan:
    """The dynamics of a run of ``scenario``: its speed profile, per-road fit and background traffic.

    On a real road network with a per-road fit, each patrol edge's free-flow trip is measured in
    SUMO first (once per network; cached), so this must not run while another libsumo simulation
    is open in the process.

    Args:
        scenario: The scenario.
        layout: Its network binding (built if omitted).
        cache_dir: Where built networks and measurements are cached.
    """
    layout = layout or build_layout(scenario, cache_dir)
    vehicle = scenario.vehicle
    free_flow_trips = None
    road = layout.road if isinstance(layout, RoadLayout) else None
    if road is not None and getattr(scenario.dynamics, "fit", None) in ("auto", "roads"):
        from patrol_sumo.run.calibration import measure_free_flow

        assert isinstance(layout, RoadLayout)
        free_flow_trips = measure_free_flow(layout, vehicle, scenario.sumo.step_length, cache_dir)
    context = BuildContext(
        layout.graph,
        scenario.duration,
        scenario.seed,
        layout.net_file,
        cache_dir,
        (vehicle.max_speed, vehicle.accel, vehicle.decel),
        road,
        free_flow_trips,
        scenario.begin,
    )
    plan = scenario.dynamics.build(context)
    # a time-of-day profile is built over the day; the run sees it from its begin on
    return plan.from_clock(scenario.begin) if type(scenario.dynamics).clock_times else plan


def _file_options(sc: Scenario, plan: DynamicsPlan) -> list[str]:
    """SUMO's options for the scenario's own configuration, additional and route files."""
    extra: list[str] = list(sumo_config_options(sc))
    if sc.sumo.additional:
        extra += ["-a", ",".join(str(p) for p in sc.sumo.additional)]
    route_files = [*sc.sumo.route_files, *plan.route_files]
    if route_files:
        extra += ["-r", ",".join(str(p) for p in route_files)]
    return extra


def other_vehicles(scenario: Scenario, plan: DynamicsPlan) -> bool:
    """Whether vehicles other than the patrol may drive: traffic, or the user's files or arguments."""
    return plan.traffic or bool(_file_options(scenario, plan) or scenario.sumo.extra_args)


def sumo_options(
    scenario: Scenario,
    plan: DynamicsPlan,
    seeds: RunSeeds,
    backend: str,
    gui: GuiOptions | None,
    sumo_log: Path | None,
) -> SumoOptions:
    """How SUMO is started for a run: step, seed, files, the speed headroom the dynamics need."""
    sc = scenario
    extra = _file_options(sc, plan)
    fit, profile = plan.road_fit, plan.profile
    others = other_vehicles(sc, plan)
    return SumoOptions(
        step_length=sc.sumo.step_length,
        seed=sc.sumo.seed if sc.sumo.seed is not None else seeds.sumo(),
        backend="traci" if gui is not None else chosen_backend(backend, others, calls_often(sc, plan)),
        gui=gui is not None,
        view=gui,
        time_to_teleport=sc.sumo.time_to_teleport,
        # a user's configuration deals with collisions as its author chose (SUMO's default or its own)
        collision_action=None if sc.sumo.config is not None else "warn",
        extra_args=(*extra, *sc.sumo.extra_args),
        log_file=sumo_log,
        other_vehicles=others,
        begin=sc.begin,
        fleet_figures=sc.team.size > 0
        and (sc.output.fleet_figures if sc.output.fleet_figures is not None else sc.vehicle.kind == "car"),
        speed_headroom=max(
            1.0,
            float(fit.factors.max()) if fit is not None else 1.0,
            float(profile.factors.max()) if profile is not None else 1.0,
        ),
    )


#: The backends a run can ask for: ``auto`` chooses one of the others for the scenario.
BACKENDS = ("auto", "libsumo", "traci")


def calls_often(scenario: Scenario, plan: DynamicsPlan) -> bool:
    """Whether a run calls SUMO many times a step or a decision: speed edits, or reading its edge times."""
    reads_truth = BELIEFS.get(scenario.belief.name).reads_truth and plan.traffic
    return (
        plan.profile is not None
        or plan.road_fit is not None
        or reads_truth
        or bool(scenario.output.record_edges)
    )


def chosen_backend(backend: str, other_vehicles: bool, many_calls: bool) -> str:
    """The API a run reaches SUMO through: ``backend``, or for ``"auto"`` the cheaper one for the run.

    Both give the same simulation. libsumo's calls cost almost nothing, but its simulation steps
    run slower than the ``sumo`` binary's (about 10-20 % in a dense city); traci's calls cost a
    round trip to the binary each. Where other vehicles drive and the run makes few calls (no
    speed edits, no reading of every road's travel time), SUMO's own steps are nearly all of the
    run: traci, the binary. Otherwise libsumo.

    Raises:
        ValueError: If ``backend`` is not one of :data:`BACKENDS`.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if backend != "auto":
        return backend
    return "traci" if other_vehicles and not many_calls else "libsumo"


def sumo_config_options(scenario: Scenario) -> tuple[str, ...]:
    """The options of the scenario's ``sumo.config`` that go to SUMO as they are (none without one)."""
    if scenario.sumo.config is None:
        return ()
    from patrol_sumo.scenario.sumocfg import read_sumo_config

    return read_sumo_config(scenario.sumo.config).options


def starting_prior(
    scenario: Scenario,
    free_flow: NDArray[np.float64],
    graph: PatrolGraph,
    seeds: RunSeeds,
    driven: NDArray[np.float64] | None = None,
) -> tuple[NDArray[np.float64], float | None]:
    """The belief every agent starts from (read-only), and the fraction of noisy multipliers clipped.

    Args:
        scenario: The scenario (its ``prior``).
        free_flow: Every edge's free-flow time, ``n × n``.
        graph: The patrol graph.
        seeds: The run's seeds (a noisy prior's draws).
        driven: Every edge's time as SUMO drives it, ``n × n`` (needed for ``prior = "driven"``).
    """
    p = scenario.prior
    if p.kind == "driven":
        if driven is None:
            raise ValueError('prior = "driven" needs the times SUMO drove')
        prior = driven
    else:
        prior = free_flow if p.kind == "free-flow" else graph.nominal_matrix()
    clipped = None
    if p.noise > 0:
        noisy = noisy_prior(prior, p.noise, seeds.prior(), p.noise_floor, p.noise_redraw)
        prior, clipped = noisy.weights, noisy.clipped_fraction
        log.info("noisy prior: sigma %.3g, %.1f%% of edges raised to the floor", p.noise, 100 * clipped)
    prior.setflags(write=False)
    return prior, clipped


def make_agents(
    scenario: Scenario,
    graph: PatrolGraph,
    prior: NDArray[np.float64],
    seeds: RunSeeds,
    n: int,
    bus: CommsBus,
    truth: Callable[[float], NDArray[np.float64]],
    future: Callable[[float], NDArray[np.float64]] | None = None,
) -> list[Agent]:
    """The team: each agent with its strategy, belief and own generators from the run seed."""
    sc = scenario
    neighbours = tuple(graph.neighbours(v) for v in graph.vertices)
    strategy_cls, belief_cls = STRATEGIES.get(sc.strategy.name), BELIEFS.get(sc.belief.name)
    for kind, part, cls in (("strategy", sc.strategy, strategy_cls), ("belief", sc.belief, belief_cls)):
        if not isinstance(part.params, cls.Params):
            where = str(sc.folder / "scenario.toml")
            expected = f"{cls.Params.__name__} of {kind} {part.name!r}, got {type(part.params).__name__}"
            raise InputError([Problem(where, f"{kind}.params", f"expected {expected}")])
    agents = []
    timeout = sc.comms.intention_timeout if sc.comms.intention_timeout is not None else float("inf")
    for i, (rng, belief_rng) in enumerate(zip(seeds.agents(n), seeds.beliefs(n), strict=True)):
        ctx = AgentContext(i, n, neighbours, graph.positions, rng, intention_timeout=timeout)
        belief = belief_cls(
            sc.belief.params, BeliefContext(i, prior, graph.is_symmetric, belief_rng, truth, future)
        )
        agents.append(Agent(ctx, strategy_cls(sc.strategy.params, ctx), belief, bus))
    return agents


def sumo_start_error(scenario: Scenario, exc: SumoStartError) -> PatrolSumoError:
    """What SUMO refusing to start means: the user's input where it names it, else a fault.

    SUMO's complaint about its command line points at ``sumo.extra_args`` (or the options of the
    ``sumo.config``); one naming a file, a route or a vehicle points at the route or additional file
    it came from. Those are the user's input (exit status 2); anything else is SUMO's fault.
    """
    said = f"{exc.said} {exc.reason}"
    lines = [ln.strip() for ln in exc.said.splitlines() if ln.strip()]
    detail = " ".join(lines[:2]) or exc.reason
    sumo = scenario.sumo
    route_files = [*sumo.route_files, *getattr(scenario.dynamics, "route_files", ())]
    for key, files in (("sumo.route_files", sumo.route_files), ("sumo.additional", sumo.additional)):
        for i, f in enumerate(files):
            if Path(f).name in said:
                return InputError(
                    [scenario.problem(f"{key}[{i}]", f"SUMO rejected {Path(f).name}: {detail}")]
                )
    if "option" in said.lower() and sumo.extra_args:
        what = f"SUMO rejected its options {list(sumo.extra_args)}: {detail}"
        return InputError([scenario.problem("sumo.extra_args", what)])
    if "option" in said.lower() and sumo.config is not None:
        what = f"SUMO rejected an option of {sumo.config.name}: {detail}"
        return InputError([scenario.problem("sumo.config", what)])
    if route_files and ("route" in said.lower() or "vehicle" in said.lower()):
        key = "sumo.route_files[0]" if sumo.route_files else "dynamics.route_files[0]"
        return InputError([scenario.problem(key, f"SUMO rejected {Path(route_files[0]).name}: {detail}")])
    return SimulationError(f"{scenario.folder / 'scenario.toml'}: sumo: SUMO did not start: {detail}")
