"""The typed, frozen scenario a run is made from, and its sections with their defaults and domains.

Each section of ``scenario.toml`` is a frozen dataclass here; its fields' types, defaults and
domains (``Annotated[float, POSITIVE]``) are the one place they live: validation
(:meth:`Scenario.from_dict`), the catalogues and the import-map template all read them.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

from patrol_sumo.clock import parse_clock
from patrol_sumo.dynamics import DynamicsSource, source_name
from patrol_sumo.dynamics.generated import NoDynamics
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.road_model import VEHICLE_CLASSES
from patrol_sumo.graph.sources import SOURCES, GraphSource, LoadedGraph, load_graph
from patrol_sumo.params import NON_NEGATIVE, OUTPUT, POSITIVE, Described, Range, value_problems
from patrol_sumo.world.vehicles import VehicleSpec

#: SUMO options for the simulated time window, which a scenario sets with ``scenario.begin``/``duration``.
TIME_OPTIONS = ("--begin", "-b", "--end", "-e")


@dataclass(frozen=True)
class RunSettings:
    """The ``[scenario]`` table: what the run is and how long it lasts.

    Attributes:
        name: Scenario name (default: the folder name); results go to ``results/<name>/``.
        description: Free text.
        duration: Simulated time T (s), from ``begin``.
        seed: Run seed; every random draw of the run derives from it (SUMO gets ``--seed`` too).
        begin: Time of day the run starts at: SUMO seconds since midnight, or ``"HH:MM"`` /
            ``"HH:MM:SS"``. SUMO's clock reads ``begin + t`` at the run's time ``t``; every time the
            run reports or takes (visits, faults, closures, screenshots) is ``t``.
        world: Who moves the vehicles: ``"sumo"`` (SUMO's vehicle dynamics, roads and traffic) or
            ``"graph"`` (vehicles at constant speed along the patrol edges, no SUMO: see
            ``patrol_sumo.world.graph_world``).
    """

    name: str | None = None
    description: str = ""
    duration: Annotated[float, POSITIVE] = 2500.0
    seed: Annotated[int, NON_NEGATIVE] = 1
    begin: Annotated[float | str, Described("seconds >= 0 or a time of day 'HH:MM[:SS]'")] = 0.0
    world: Literal["sumo", "graph"] = "sumo"

    def __post_init__(self) -> None:
        at = parse_clock(self.begin)
        if at is None:
            raise ValueError(f"begin: expected seconds >= 0 or 'HH:MM' / 'HH:MM:SS', got {self.begin!r}")
        object.__setattr__(self, "begin", at)


@dataclass(frozen=True)
class VehicleSettings:
    """The ``[vehicle]`` table: a preset and the fields it overrides.

    Attributes:
        type: ``"robot"`` (1 m/s, indoor maps) or ``"car"`` (13.89 m/s); default ``car`` on road
            networks, ``robot`` elsewhere.
        max_speed: Maximum speed (m/s).
        accel: Acceleration (m/s²).
        decel: Comfortable deceleration (m/s²).
        length: Length (m).
        min_gap: Gap kept to the vehicle ahead when stopped (m).
        width: Width (m).
        dwell: Time spent at each vertex before leaving (s).
        vclass: SUMO vehicle class (``passenger``, ``emergency``, ``authority``, ``delivery``, …):
            which lanes it may use; bus lanes, sidewalks and bike lanes are used only by the classes
            they admit.
        routing: ``"fixed"``: every trip along a patrol edge takes the edge's free-flow route;
            ``"fastest"``: each trip is routed when it starts on SUMO's current travel times.
    """

    type: str | None = None
    max_speed: Annotated[float, POSITIVE] | None = None
    accel: Annotated[float, POSITIVE] | None = None
    decel: Annotated[float, POSITIVE] | None = None
    length: Annotated[float, POSITIVE] | None = None
    min_gap: Annotated[float, POSITIVE] | None = None
    width: Annotated[float, POSITIVE] | None = None
    dwell: Annotated[float, NON_NEGATIVE] | None = None
    vclass: Annotated[str, Described("a SUMO vehicle class, e.g. 'passenger'")] = "passenger"
    routing: Literal["fixed", "fastest"] = "fixed"

    def __post_init__(self) -> None:
        if self.vclass not in VEHICLE_CLASSES:
            raise ValueError(
                f"vclass: {self.vclass!r} is not a SUMO vehicle class (e.g. passenger, emergency)"
            )


@dataclass(frozen=True)
class SumoSettings:
    """How SUMO runs.

    Attributes:
        step_length: Simulation step (s).
        time_to_teleport: SUMO's jam teleport time (s); negative disables teleports. With a
            ``config``: the configuration's, else SUMO's default (300 s).
        seed: SUMO's random seed (background traffic's speeds, dawdling, departures); unset:
            with a ``config``, the configuration's, else SUMO's default; without one, derived
            from ``scenario.seed``. The patrol's own draws always come from ``scenario.seed``.
        additional: Extra SUMO additional files (``-a``).
        route_files: Extra SUMO route files (``-r``), e.g. background traffic.
        extra_args: More SUMO command-line arguments (not the begin or end: ``scenario.begin`` and
            ``scenario.duration`` say when the run is).
        config: A SUMO configuration (``.sumocfg``) the run is built on: its network (for a
            ``sumo_net`` graph), route files, additional files, begin, end (the duration),
            step length, teleport time and seed fill the keys the scenario leaves out, and its
            other simulation options go to SUMO as they are (``validate`` lists what the run
            changes, and why).
    """

    step_length: Annotated[float, Range(ge=0.001, le=10, what="a step between 0.001 and 10 s")] = 1.0
    time_to_teleport: Annotated[float, Range()] = -1.0
    seed: Annotated[int, NON_NEGATIVE] | None = None
    additional: tuple[Path, ...] = ()
    route_files: tuple[Path, ...] = ()
    extra_args: Annotated[tuple[str, ...], Described("a list of strings")] = ()
    config: Path | None = None

    def __post_init__(self) -> None:
        for arg in self.extra_args:
            name = arg.split("=", 1)[0]
            if name in TIME_OPTIONS:
                raise ValueError(
                    f"extra_args: sets {name}: the run's time window is scenario.begin (its start, "
                    "seconds or 'HH:MM') and scenario.duration"
                )


@dataclass(frozen=True)
class TeamSettings:
    """The patrol team.

    Attributes:
        size: Number of agents; 0 runs the scenario's traffic alone (a baseline: the same windows
            and seeds without the fleet, to measure what the fleet costs the other vehicles).
        starts: Start vertex per agent, or ``None`` to draw distinct starts from the run seed.
    """

    size: Annotated[int, Range(ge=0)] = 1
    starts: Annotated[tuple[int, ...] | None, Described("a list of vertex ids")] = None

    def __post_init__(self) -> None:
        if self.starts is not None and len(self.starts) != self.size:
            raise ValueError(
                f"starts: has {len(self.starts)} entries but team.size is {self.size}: "
                "expected one start per agent"
            )
        if self.starts is not None and len(set(self.starts)) != len(self.starts):
            twice = sorted({v for v in self.starts if self.starts.count(v) > 1})
            raise ValueError(f"starts: has vertex {twice[0]} more than once: expected distinct starts")


@dataclass(frozen=True)
class Component:
    """A registered strategy or belief with its validated parameters.

    Attributes:
        name: Registry name.
        params: The component's parameter dataclass instance.
    """

    name: str
    params: Any


@dataclass(frozen=True)
class PriorSettings:
    """The belief every agent starts from (and the lazy belief keeps).

    Attributes:
        kind: ``"free-flow"``: each edge's routed time with one acceleration and one braking, in
            whole steps (junctions, lights and turns left out); ``"driven"``: each edge's time as
            SUMO drives it with no other traffic, the stop at the POI, junctions, traffic lights,
            turns and lane changes included (measured once per network and vehicle, and cached;
            the default on a ``sumo_net`` road network); ``"nominal"``: length / speed (the
            paper's L, lower than any trip SUMO measures).
        noise: σ of a fixed multiplicative noise ``1 + σZ`` per undirected edge, shared by the team
            (the paper's noise test); 0 for none.
        noise_floor: Lowest multiplier (negative weights would break the strategies).
        noise_redraw: Draw a multiplier again instead of raising it to the floor.
    """

    kind: Literal["free-flow", "nominal", "driven"] = "free-flow"
    noise: Annotated[float, NON_NEGATIVE] = 0.0
    noise_floor: Annotated[float, POSITIVE] = 0.05
    noise_redraw: bool = False


@dataclass(frozen=True)
class CommsSettings:
    """Communication between agents.

    Attributes:
        latency: Message delivery delay (s).
        range: Largest sender-receiver distance (m, straight line between the vehicles at the send
            time) at which a message arrives; ``None`` (the TOML default, or ``inf``) is unlimited.
        loss: Probability that a broadcast is lost for every receiver (one seeded draw per broadcast).
        intention_timeout: How long an announced intention (a teammate's next vertex or goal) counts
            (s); unset: until replaced. Set it so that a silent teammate stops blocking vertices.
    """

    latency: Annotated[float, NON_NEGATIVE] = 0.0
    range: Annotated[float, Range(ge=0, finite=False)] | None = None
    loss: Annotated[float, Range(ge=0, le=1, what="a probability in [0, 1]")] = 0.0
    intention_timeout: Annotated[float, POSITIVE] | None = None

    def __post_init__(self) -> None:
        if self.range is not None and math.isinf(self.range):
            object.__setattr__(self, "range", None)  # unlimited, as when left out


@dataclass(frozen=True)
class FaultSettings:
    """One ``[[faults]]`` entry: an agent that breaks down, or comms that black out, for a while.

    Attributes:
        kind: ``"breakdown"``: the agent's vehicle stops and leaves the road network at ``at`` and
            comes back where it stopped at ``until`` (never, if unset); ``"blackout"``: no
            messages to or from ``agent`` (everybody, if unset) from ``at`` to ``until``.
        at: When it starts (s).
        until: When it ends (s); unset: never.
        agent: The agent (required for a breakdown).
    """

    kind: Literal["breakdown", "blackout"]
    at: Annotated[float, NON_NEGATIVE]
    until: Annotated[float, POSITIVE] | None = None
    agent: Annotated[int, NON_NEGATIVE] | None = None

    def __post_init__(self) -> None:
        if self.until is not None and self.until <= self.at:
            raise ValueError(f"until: {self.until:g} is not after at ({self.at:g}): expected a later time")
        if self.kind == "breakdown" and self.agent is None:
            raise ValueError("agent: missing: a breakdown needs the agent that breaks down")


def named_where_given(problem: Problem, label: str, given: Mapping[str, tuple[str, str]]) -> Problem:
    """``problem`` named where the override it is about came from (itself if it is the file's own).

    Args:
        problem: A problem found in the scenario file ``label`` with its overrides applied.
        label: The scenario file's name in problems.
        given: Where each override came from, ``(file, key)`` by dotted key.

    Returns:
        The problem in ``given``'s file and key where one of the overrides covers its key.
    """
    if problem.file != label and Path(problem.file).resolve() != Path(label).resolve():
        return problem  # (a Scenario names its file by its resolved folder, the loader as given)
    for dotted, (file, key) in given.items():
        if problem.key == dotted or problem.key.startswith((dotted + ".", dotted + "[")):
            return Problem(file, key + problem.key[len(dotted) :], problem.message)
        if dotted.startswith(problem.key + "."):
            return Problem(file, f"{key} ({problem.key})", problem.message)
    return problem


def fault_agent_problem(index: int, fault: FaultSettings, team_size: int, file: str) -> Problem | None:
    """The problem with ``faults[index]`` naming an agent the team does not have, if it does."""
    if fault.agent is None or fault.agent < team_size:
        return None
    what = f"agent {fault.agent} is not in the team (agents are 0..{team_size - 1})"
    return Problem(file, f"faults[{index}].agent", what)


@dataclass(frozen=True)
class OutputSettings:
    """What a run writes.

    Attributes:
        dir: Results root; ``results/<scenario>/<run-id>/`` goes under it (relative to the working directory).
        idleness_interval: Sampling interval of the idleness time series (s).
        plot: Also write an idleness-over-time PNG.
        record_edges: Patrol edges whose true and believed weights are recorded at every decision
            (``weights.parquet``), as ``(u, v)`` pairs; empty records none.
        fleet_figures: SUMO's trip records of every patrol vehicle (distance, waiting time, CO2,
            fuel: ``agents.parquet`` and the ``patrol_*`` figures); they cost SUMO a little every
            step for every patrol vehicle. Unset: on for cars, off for robots.
    """

    dir: Annotated[Path, OUTPUT] = Path("results")
    idleness_interval: Annotated[float, POSITIVE] = 10.0
    plot: bool = False
    record_edges: Annotated[tuple[tuple[int, int], ...], Described("a list of [u, v] patrol edges")] = ()
    fleet_figures: bool | None = None


@dataclass(frozen=True)
class Scenario:
    """A validated scenario.

    Attributes:
        folder: The scenario folder.
        name: Scenario name (the folder name unless set).
        description: Free text.
        duration: Simulated time T (s).
        seed: Run seed; every random draw of the run derives from it.
        graph: Where the patrol graph comes from.
        vehicle: Patrol vehicle dynamics.
        sumo: SUMO settings.
        team: Team size and starts.
        strategy: The strategy and its parameters.
        belief: The belief and its parameters.
        comms: Communication settings.
        output: Output settings.
        prior: The agents' starting belief.
        dynamics: Where the run's dynamics come from.
        faults: Breakdowns and comms blackouts (``[[faults]]``), in the file's order.
        begin: SUMO's clock at the run's t = 0 (s since midnight).
        world: ``"sumo"`` or ``"graph"`` (who moves the vehicles).
        origins: Where each value a ``sumo.config`` could give came from (the scenario file, the
            configuration, or a default), for the run's manifest; empty without a configuration.
        given: Where each override of the file came from, ``(file, key)`` (``("--set",
            "sumo.extra_args")``, a sweep's factor), so a later problem with its value is named there.
    """

    folder: Path
    name: str
    description: str
    duration: float
    seed: int
    graph: GraphSource
    vehicle: VehicleSpec
    sumo: SumoSettings
    team: TeamSettings
    strategy: Component
    belief: Component
    comms: CommsSettings
    output: OutputSettings
    prior: PriorSettings = PriorSettings()
    dynamics: DynamicsSource = NoDynamics()
    faults: tuple[FaultSettings, ...] = ()
    begin: float = 0.0
    world: Literal["sumo", "graph"] = "sumo"
    origins: Mapping[str, str] = dataclasses.field(default_factory=dict, compare=False, repr=False)
    given: Mapping[str, tuple[str, str]] = dataclasses.field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        # from_dict has checked the tables as it read them; a Scenario built or changed in code
        # (replace, parts made by hand) gets the same checks of every part's declared types and
        # domains here, and of what ties the parts together
        where = str(self.folder / "scenario.toml")
        problems = [
            problem
            for key, part in (
                ("vehicle", self.vehicle),
                ("sumo", self.sumo),
                ("team", self.team),
                ("comms", self.comms),
                ("output", self.output),
                ("prior", self.prior),
                ("strategy.params", self.strategy.params),
                ("belief.params", self.belief.params),
                ("dynamics", self.dynamics),
                ("graph", self.graph),
            )
            for problem in value_problems(part, where, key)
        ]
        if not (isinstance(self.duration, int | float) and 0 < self.duration < math.inf):
            problems.append(
                Problem(where, "scenario.duration", f"expected a positive number, got {self.duration!r}")
            )
        if self.world == "graph":  # what the graph world cannot do: other vehicles
            if not type(self.dynamics).future_known:
                source = source_name(self.dynamics)
                why = f"{source!r} needs SUMO's vehicles: the graph world has none (scenario.world = 'graph')"
                problems.append(self.problem("dynamics.source", why))
            if self.sumo.route_files:
                why = (
                    "the graph world drives no other vehicles: leave them out or use scenario.world = 'sumo'"
                )
                problems.append(self.problem("sumo.route_files", why))
        if self.team.size == 0:  # a baseline: what needs a patrol has none
            if self.world == "graph":
                why = "a baseline (team.size = 0) is the scenario's traffic alone: the graph world has none"
                problems.append(self.problem("team.size", why))
            if self.output.record_edges:
                why = "a baseline (team.size = 0) has no agents whose beliefs to record"
                problems.append(self.problem("output.record_edges", why))
        if self.world not in ("sumo", "graph"):
            problems.append(
                Problem(where, "scenario.world", f"expected 'sumo' or 'graph', got {self.world!r}")
            )
        if not (isinstance(self.begin, int | float) and 0 <= self.begin < math.inf):
            problems.append(Problem(where, "scenario.begin", f"expected seconds >= 0, got {self.begin!r}"))
        for kind, part in (("strategy", self.strategy), ("belief", self.belief)):
            if isinstance(part.params, Mapping):
                problems.append(
                    Problem(
                        where,
                        f"{kind}.params",
                        "expected the parameter dataclass (Scenario.from_dict reads a dict)",
                    )
                )
        problems += [
            p for i, f in enumerate(self.faults) if (p := fault_agent_problem(i, f, self.team.size, where))
        ]
        if problems:
            raise InputError(problems)

    @classmethod
    def from_dict(
        cls,
        data: Mapping[str, Any],
        folder: Path | None = None,
        *,
        catalog: Any = None,
        file: str | None = None,
    ) -> Scenario:
        """Validate a dict shaped like ``scenario.toml`` into a scenario (every problem at once).

        Args:
            data: ``{"graph": {"source": "grid"}, "team": {"size": 4}, ...}``.
            folder: Where relative paths start and the default name comes from (default: the
                working directory).
            catalog: Parameter classes of the strategies and beliefs (default: the registered ones).
            file: The file name problems are reported under (default: ``Scenario.from_dict(data)``).

        Raises:
            InputError: With every problem, each naming its key.
        """
        from patrol_sumo.scenario.validate import scenario_from_dict

        return scenario_from_dict(data, folder, catalog=catalog, file=file)

    def patrol_graph(self) -> LoadedGraph:
        """The patrol graph (and its road-network binding) for this scenario's vehicle (memoised)."""
        return load_graph(self.graph, self.vehicle.max_speed, self.vehicle.vclass)

    def sumo_config_changes(self) -> list[Any]:
        """How the run differs from its ``sumo.config`` as the author set it (empty without one).

        Returns:
            One :class:`~patrol_sumo.scenario.sumocfg.ConfigChange` per option the run leaves out
            or sets otherwise, each with its reason.
        """
        if self.sumo.config is None:
            return []
        from patrol_sumo.scenario.sumocfg import config_changes, read_sumo_config

        used: dict[str, object] = {
            "route-files": [*self.sumo.route_files, *getattr(self.dynamics, "route_files", ())],
            "additional-files": list(self.sumo.additional),
            "begin": self.begin,
            "end": self.begin + self.duration,
            "step-length": self.sumo.step_length,
            "time-to-teleport": self.sumo.time_to_teleport,
            "seed": self.sumo.seed,
        }
        net = getattr(self.graph, "net", None)
        if net is not None:
            used["net-file"] = net
        origins = {k: self.given[k][0] if k in self.given else v for k, v in self.origins.items()}
        return config_changes(read_sumo_config(self.sumo.config), used, origins)

    def problem(self, key: str, message: str) -> Problem:
        """A problem with this scenario's value at ``key``, named where that value came from.

        Args:
            key: The dotted key (``"sumo.extra_args"``).
            message: What is wrong with it.

        Returns:
            The problem, in the scenario file or where the override of ``key`` was given.
        """
        label = str(self.folder / "scenario.toml")
        return named_where_given(Problem(label, key, message), label, self.given)

    def replace(self, **changes: Any) -> Scenario:
        """A copy with some fields changed, checked as a new scenario is.

        Raises:
            InputError: If a changed part breaks its declared types or domains (named at
                ``Scenario.replace(...)``, where the mistake is).
        """
        try:
            return dataclasses.replace(self, **changes)
        except InputError as exc:
            label = f"Scenario.replace({', '.join(f'{k}=...' for k in changes)})"
            sections = {"name", "description", "duration", "seed", "begin", "world"} & set(changes)
            changed = set(changes) | ({"scenario"} if sections else set())
            raise InputError(
                [
                    Problem(label, p.key, p.message) if p.key.split(".")[0] in changed else p
                    for p in exc.problems
                ]
            ) from None

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict of the resolved scenario (paths as strings)."""
        doc: dict[str, Any] = _jsonable(dataclasses.asdict(self))
        for how_read in ("origins", "given"):  # how it was read, not what it is
            doc.pop(how_read)
        return doc | {
            "graph": {"source": _source_name(self.graph), **_jsonable(dataclasses.asdict(self.graph))},
            "dynamics": {
                "source": source_name(self.dynamics),
                **_jsonable(dataclasses.asdict(self.dynamics)),
            },
        }


def _source_name(source: GraphSource) -> str:
    return next(name for name, cls in SOURCES.items() if isinstance(source, cls))


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(v) for v in x]
    if isinstance(x, Path):
        return str(x)
    return x
