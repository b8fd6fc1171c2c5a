"""A plain dict shaped like ``scenario.toml`` validated into a :class:`Scenario`, every problem at once.

Every table goes through :func:`~patrol_sumo.params.build_params` against the dataclass that
declares it (types, defaults, domains, paths), so a dict built in code and a TOML file meet the
same rules and the same messages. The patrol graph is then loaded to check starts, recorded edges
and connectivity.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from patrol_sumo.clock import format_clock, parse_clock
from patrol_sumo.dynamics import DYNAMICS, DynamicsSource
from patrol_sumo.dynamics.generated import NoDynamics
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.sources import (
    SOURCES,
    GeoJsonRoadsSource,
    GraphSource,
    LoadedGraph,
    PoiGraphSource,
    SumoNetSource,
    load_graph,
)
from patrol_sumo.graph.sumo_net import edge_id
from patrol_sumo.params import Rules, build_params
from patrol_sumo.scenario.demand import check_demand
from patrol_sumo.scenario.model import (
    CommsSettings,
    Component,
    FaultSettings,
    OutputSettings,
    PriorSettings,
    RunSettings,
    Scenario,
    SumoSettings,
    TeamSettings,
    VehicleSettings,
    fault_agent_problem,
)
from patrol_sumo.scenario.sumocfg import SumoConfig, read_sumo_config, sumo_default
from patrol_sumo.world.vehicles import VehicleSpec

SCENARIO_FILE = "scenario.toml"
#: Where a value came from when neither the scenario nor its configuration set it (``origins``).
SUMO_DEFAULT = "SUMO's default"

#: Strategy and belief classes by kind and name, e.g. ``{"strategy": {"cr": CrStrategy}}``: their
#: ``Params`` and declared capabilities. The run layer builds it from the registries, so this
#: package never imports strategies.
Catalog = Mapping[str, Mapping[str, type[Any]]]

SECTIONS = (
    "scenario",
    "graph",
    "vehicle",
    "sumo",
    "team",
    "strategy",
    "belief",
    "comms",
    "dynamics",
    "output",
    "faults",
)
#: ``[belief]`` keys that describe the prior, not the belief's own parameters.
PRIOR_KEYS = {"prior": "kind", "noise": "noise", "noise_floor": "noise_floor", "noise_redraw": "noise_redraw"}
#: The prior of a scenario on a SUMO road network (``graph.source = "sumo_net"``) that names none.
ROAD_PRIOR = "driven"
#: Default component names (the TOML tables may leave ``name`` out).
DEFAULT_COMPONENTS = {"strategy": "cr", "belief": "lazy"}


class _Reader:
    """Reads the tables of one document, collecting problems."""

    def __init__(self, data: Mapping[str, Any], file: str, folder: Path) -> None:
        self.data, self.file, self.folder = data, file, folder
        self.problems: list[Problem] = []

    def table(self, key: str) -> dict[str, Any]:
        value = self.data.get(key, {})
        if not isinstance(value, Mapping):
            self.problems.append(Problem(self.file, key, "expected a table"))
            return {}
        return dict(value)

    def section(self, cls: type[Any], raw: Mapping[str, Any], key: str, **rules: Any) -> Any:
        made, problems = build_params(
            cls,
            dict(raw),
            self.file,
            key,
            rules=Rules(self.file, key, self.folder, unknown="key", **rules),
            partial=True,
        )
        self.problems += problems
        return made

    def tagged(
        self, raw: dict[str, Any], key: str, tag: str, kinds: Mapping[str, type[Any]], default: Any
    ) -> Any:
        """A table whose ``tag`` key picks the dataclass that reads the rest (graph, dynamics)."""
        name = raw.get(tag, default)
        if name not in kinds:
            shown = ", ".join(kinds)
            # dynamics sources are plug-ins too (graph sources are not): say how one becomes known
            hint = f"; a plug-in's is known once it is imported: {PLUGIN_HOW}" if key == "dynamics" else ""
            self.problems.append(
                Problem(self.file, f"{key}.{tag}", f"expected one of {shown}, got {name!r}{hint}")
            )
            return None
        unknown = "key" if key == "graph" else "parameter"
        made, problems = build_params(
            kinds[name],
            {k: v for k, v in raw.items() if k != tag},
            self.file,
            key,
            rules=Rules(self.file, key, self.folder, unknown=unknown, extra_keys=frozenset({tag})),
            partial=True,
        )
        if key == "dynamics" and "seed" in raw:  # a source of one's own that declares no seed field
            problems = [
                dataclasses.replace(p, message=p.message + SEED_HINT) if "unknown parameter" in p.message
                and "'seed'" in p.message else p
                for p in problems
            ]  # fmt: skip
        self.problems += problems
        return made

    def component(
        self, raw: dict[str, Any], kind: str, catalog: Catalog, extra: set[str]
    ) -> Component | None:
        for k in raw:
            if k not in {"name", "params", *extra}:
                allowed = ", ".join(sorted({"name", "params", *extra}))
                self.problems.append(Problem(self.file, f"{kind}.{k}", f"unknown key (allowed: {allowed})"))
        known = catalog.get(kind, {})
        name = raw.get("name", DEFAULT_COMPONENTS[kind])
        if name not in known:
            self.problems.append(
                Problem(
                    self.file,
                    f"{kind}.name",
                    f"unknown {kind} {name!r} (known: {', '.join(sorted(known))}; a plug-in's is known once "
                    f"it is imported: {PLUGIN_HOW})",
                )
            )
            return None
        params, problems = build_params(known[name].Params, raw.get("params"), self.file, f"{kind}.params")
        self.problems += problems
        return None if params is None else Component(name, params)


#: Why ``dynamics.seed`` is refused for a source that declares no ``seed`` (a plug-in's).
SEED_HINT = (
    "; a source without a seed field still gets the run's seed (ctx.seed in build): "
    "declare a seed field for dynamics.seed to set its draws apart"
)

#: How a plug-in's strategy, belief or dynamics source becomes known (said where a name is unknown).
PLUGIN_HOW = "--plugin FILE.py or MODULE, or [sweep] plugins"


def _default_catalog() -> Catalog:
    from patrol_sumo.catalog import default_catalog

    return default_catalog()


def scenario_from_dict(
    data: Mapping[str, Any],
    folder: Path | None = None,
    *,
    catalog: Catalog | None = None,
    file: str | None = None,
) -> Scenario:
    """See :meth:`Scenario.from_dict`."""
    if not isinstance(data, Mapping):
        raise InputError([Problem(file or "scenario", "", "expected a table of sections")])
    folder = (folder or Path.cwd()).resolve()
    label = file or "Scenario.from_dict(data)"  # a dict built in code: no file holds the mistake
    catalog = catalog if catalog is not None else _default_catalog()
    r = _Reader(data, label, folder)
    for k in data:
        if k not in SECTIONS:
            r.problems.append(Problem(label, k, f"unknown section (allowed: {', '.join(SECTIONS)})"))

    run_raw, graph_raw, sumo_raw = r.table("scenario"), r.table("graph"), r.table("sumo")
    origins = _apply_sumo_config(r, run_raw, graph_raw, sumo_raw)
    config_failed = origins is None
    run = r.section(RunSettings, run_raw, "scenario")
    graph: GraphSource | None = r.tagged(graph_raw, "graph", "source", SOURCES, None)
    road = isinstance(graph, SumoNetSource | PoiGraphSource | GeoJsonRoadsSource)
    vehicle = _vehicle(r, "car" if road else "robot")
    sumo = r.section(SumoSettings, sumo_raw, "sumo")
    team = r.section(TeamSettings, r.table("team"), "team")  # its own check: one start per agent
    strategy = r.component(r.table("strategy"), "strategy", catalog, set())
    belief_raw = r.table("belief")
    belief = r.component(belief_raw, "belief", catalog, set(PRIOR_KEYS))
    prior_raw = {k: v for k, v in belief_raw.items() if k in PRIOR_KEYS}
    if isinstance(graph, SumoNetSource):  # on real roads the prior is the roads as SUMO drives them
        prior_raw.setdefault("prior", ROAD_PRIOR)
    prior = r.section(
        PriorSettings,
        prior_raw,
        "belief",
        aliases={"prior": "kind"},
        extra_keys=frozenset({"name", "params"}),
    )
    dynamics: DynamicsSource | None = r.tagged(
        r.table("dynamics"), "dynamics", "source", dict(DYNAMICS), "none"
    )
    comms = r.section(CommsSettings, r.table("comms"), "comms")
    faults = _faults(r, team)
    output = r.section(OutputSettings, r.table("output"), "output")

    if isinstance(graph, SumoNetSource) and graph.net is None:
        if not config_failed:  # a configuration that could not be read said so already
            r.problems.append(
                Problem(label, "graph.net", "missing: expected a .net.xml (or a sumo.config naming one)")
            )
        graph = None  # nothing to load the patrol graph on
    if graph is not None and vehicle is not None and team is not None and output is not None:
        loaded = _check_graph(r, graph, vehicle, team, output)
        if loaded is not None and dynamics is not None and run is not None:
            _check_dynamics(r, dynamics, loaded.graph, float(run.duration), run.seed, float(run.begin))
            if sumo is not None:
                _check_demand_files(r, loaded, sumo, dynamics, float(run.begin), float(run.duration))
    if belief is not None and dynamics is not None:
        # a belief may declare that it needs the dynamics' future (the oracle does)
        belief_class = catalog.get("belief", {}).get(belief.name)
        if belief_class is not None and belief_class.needs_future and not type(dynamics).future_known:
            source = next((k for k, v in DYNAMICS if v is type(dynamics)), type(dynamics).__name__)
            r.problems.append(
                Problem(
                    label,
                    "belief.name",
                    f"{belief.name!r} needs the future of the dynamics, and dynamics.source {source!r} "
                    "has none (its congestion emerges during the run); use a profile source",
                )
            )
    parts = (run, graph, vehicle, sumo, team, strategy, belief, prior, comms, output, faults)
    if r.problems or any(p is None for p in parts) or dynamics is None:
        raise InputError(r.problems or [Problem(label, "", "invalid scenario")])
    return Scenario(
        folder=folder,
        name=run.name if run.name is not None else folder.name,
        description=run.description,
        duration=float(run.duration),
        seed=run.seed,
        begin=float(run.begin),
        world=run.world,
        graph=graph,  # type: ignore[arg-type]
        vehicle=vehicle,  # type: ignore[arg-type]
        sumo=sumo,
        team=team,
        strategy=strategy,  # type: ignore[arg-type]
        belief=belief,  # type: ignore[arg-type]
        comms=comms,
        output=output,
        prior=prior,
        dynamics=dynamics if dynamics is not None else NoDynamics(),
        faults=faults,  # type: ignore[arg-type]
        origins=origins or {},
    )


#: Scenario keys a ``.sumocfg`` can give: (table, key) -> how to read it off the configuration.
_FROM_CONFIG: dict[tuple[str, str], Callable[[SumoConfig], Any]] = {
    ("graph", "net"): lambda c: str(c.net) if c.net is not None else None,
    ("sumo", "route_files"): lambda c: [str(p) for p in c.route_files] or None,
    ("sumo", "additional"): lambda c: [str(p) for p in c.additional] or None,
    ("sumo", "step_length"): lambda c: c.step_length,
    ("sumo", "time_to_teleport"): lambda c: c.time_to_teleport,
    ("sumo", "seed"): lambda c: c.seed,
    ("scenario", "begin"): lambda c: c.begin,
}
#: Keys whose value, where neither the scenario nor its configuration sets one, is SUMO's default
#: (not the one a scenario without a configuration has): the configuration runs as SUMO runs it.
_SUMO_DEFAULTS: dict[tuple[str, str], tuple[str, Callable[[str], Any]]] = {
    ("sumo", "time_to_teleport"): ("time-to-teleport", float),
    ("sumo", "seed"): ("seed", int),
}


def _apply_sumo_config(
    r: _Reader, run_raw: dict[str, Any], graph_raw: dict[str, Any], sumo_raw: dict[str, Any]
) -> dict[str, str] | None:
    """Fill the keys the scenario leaves out from its ``sumo.config``; where each value came from.

    The scenario's own keys win. The run's duration defaults to the configuration's end less the
    run's begin. ``None`` if a configuration is named but cannot be read (the problem is said).
    """
    given = sumo_raw.get("config")
    if given is None:
        return {}
    if not isinstance(given, str) or not given:
        return None  # the section's own check says what is wrong with it
    path = Path(given).expanduser()
    path = (path if path.is_absolute() else r.folder / path).resolve()
    if not path.is_file():
        return None  # reported as sumo.config: file not found
    try:
        config = read_sumo_config(path)
    except InputError as exc:
        r.problems.extend(exc.problems)
        return None
    tables = {"scenario": run_raw, "graph": graph_raw, "sumo": sumo_raw}
    origins: dict[str, str] = {}
    if config.net is not None and graph_raw.get("source") != "sumo_net":
        r.problems.append(
            Problem(
                r.file,
                "graph.source",
                f'sumo.config {path.name} names a network: expected source = "sumo_net" (POIs on its roads)',
            )
        )
    for (table, key), read in _FROM_CONFIG.items():
        if key in tables[table]:
            origins[f"{table}.{key}"] = Path(r.file).name
            continue
        value = read(config)
        if value is not None and not (table == "graph" and graph_raw.get("source") != "sumo_net"):
            tables[table][key] = value
            origins[f"{table}.{key}"] = path.name
        elif value is None and (table, key) in _SUMO_DEFAULTS:
            option, parse = _SUMO_DEFAULTS[(table, key)]
            tables[table][key] = parse(sumo_default(option))
            origins[f"{table}.{key}"] = SUMO_DEFAULT
    if "duration" in run_raw:
        origins["scenario.duration"] = Path(r.file).name
    elif config.end is not None:
        begin = parse_clock(run_raw.get("begin", 0.0))
        if begin is not None and config.end > begin:
            run_raw["duration"] = config.end - begin
            origins["scenario.duration"] = f"{path.name} (its end less the begin)"
        elif begin is not None:
            r.problems.append(
                Problem(
                    r.file,
                    "scenario.begin",
                    f"{format_clock(begin)} is not before the end of {path.name} "
                    f"({format_clock(config.end)})",
                )
            )
    return origins


def _vehicle(r: _Reader, default_kind: str) -> VehicleSpec | None:
    raw = r.table("vehicle")
    settings = r.section(VehicleSettings, raw, "vehicle")
    if settings is None:
        return None
    kind = settings.type if settings.type is not None else default_kind
    if kind not in VehicleSpec.kinds():
        r.problems.append(
            Problem(r.file, "vehicle.type", f"expected one of {', '.join(VehicleSpec.kinds())}, got {kind!r}")
        )
        return None
    overrides: dict[str, Any] = {
        k: float(v)
        for k, v in dataclasses.asdict(settings).items()
        if k in VehicleSpec.preset_fields() and v is not None
    }
    return VehicleSpec.preset(kind, **overrides, vclass=settings.vclass, routing=settings.routing)


def _faults(r: _Reader, team: TeamSettings | None) -> tuple[FaultSettings, ...] | None:
    raw = r.data.get("faults", [])
    if not isinstance(raw, list) or not all(isinstance(x, Mapping) for x in raw):
        r.problems.append(Problem(r.file, "faults", "expected [[faults]] tables (kind, at, until, agent)"))
        return None
    out = []
    for i, table in enumerate(raw):
        fault = r.section(FaultSettings, table, f"faults[{i}]")
        if fault is None:
            continue
        problem = fault_agent_problem(i, fault, team.size, r.file) if team is not None else None
        r.problems += [problem] if problem is not None else []
        out.append(fault)
    return tuple(out)


def _check_dynamics(
    r: _Reader, source: DynamicsSource, graph: Any, duration: float, seed: int, begin: float
) -> None:
    """Open the dynamics' files and check them against the graph, before any SUMO starts."""
    from patrol_sumo.dynamics import BuildContext

    try:
        source.check(BuildContext(graph, duration, seed, begin=begin))
    except InputError as exc:  # a problem of the scenario's own keys names no file of its own
        r.problems.extend(Problem(p.file or r.file, p.key, p.message) for p in exc.problems)


def _check_demand_files(
    r: _Reader,
    loaded: LoadedGraph,
    sumo: SumoSettings,
    dynamics: DynamicsSource,
    begin: float,
    duration: float,
) -> None:
    """The demand's roads against the network, and its departures against the run's time window."""
    files = [(f"sumo.route_files[{i}]", p) for i, p in enumerate(sumo.route_files)]
    files += [(f"dynamics.route_files[{i}]", p) for i, p in enumerate(getattr(dynamics, "route_files", ()))]
    additional = [(f"sumo.additional[{i}]", p) for i, p in enumerate(sumo.additional)]
    if not files and not additional:
        return
    if loaded.road is not None:
        roads, network = loaded.road.road_ids, loaded.road.net_file.name
    else:  # the network is built from the patrol graph: a road per patrol edge
        roads, network = frozenset(edge_id(u, v) for u, v in loaded.graph.edges), "the patrol graph's network"
    r.problems += check_demand(files, roads, network, begin, duration, r.file, additional)


def _check_graph(
    r: _Reader, source: GraphSource, vehicle: VehicleSpec, team: TeamSettings, output: OutputSettings
) -> LoadedGraph | None:
    try:
        loaded = load_graph(source, vehicle.max_speed, vehicle.vclass)
    except InputError as exc:
        r.problems.extend(exc.problems)
        return None
    graph = loaded.graph
    if not graph.is_strongly_connected():
        import networkx as nx

        parts = sorted(nx.strongly_connected_components(graph.graph), key=len)
        message = (
            f"the patrol graph is not connected ({len(parts)} parts; the smallest holds vertices "
            f"{', '.join(str(v) for v in sorted(parts[0])[:8])}): every vertex must reach every other"
        )
        map_file = getattr(source, "file", None)  # a map file's own problem is named at the file
        if isinstance(map_file, Path):
            r.problems.append(Problem(str(map_file), "", f"{message} (read as {r.file}: graph.file)"))
        else:
            r.problems.append(Problem(r.file, "graph", message))
    for i, (u, v) in enumerate(output.record_edges):
        if not graph.has_edge(u, v):
            r.problems.append(
                Problem(r.file, f"output.record_edges[{i}]", f"[{u}, {v}] is not a patrol edge")
            )
    for i, v in enumerate(team.starts or ()):
        if not 0 <= v < graph.n:
            r.problems.append(
                Problem(
                    r.file,
                    f"team.starts[{i}]",
                    f"vertex {v} is not in the graph (vertices are 0..{graph.n - 1})",
                )
            )
    return loaded


__all__ = ["SCENARIO_FILE", "Catalog", "scenario_from_dict"]
