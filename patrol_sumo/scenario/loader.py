"""Read ``scenario.toml`` and validate it, reporting every problem at once.

Every key is checked: unknown keys, wrong types, missing files, unknown strategy or belief names
and bad parameters are all collected as :class:`~patrol_sumo.errors.Problem` s, then the patrol
graph is loaded to check start vertices and connectivity. Paths are relative to the folder.
"""

from __future__ import annotations

import logging
import math
import tomllib
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from patrol_sumo.dynamics import DYNAMICS, DynamicsSource
from patrol_sumo.dynamics.generated import NoDynamics
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.sources import (
    SOURCES,
    GeoJsonRoadsSource,
    GraphSource,
    GridSource,
    PatrollingSimSource,
    PoiGraphSource,
    RingSource,
    SumoNetSource,
    load_graph,
)
from patrol_sumo.params import build_params
from patrol_sumo.scenario.model import (
    CommsSettings,
    Component,
    OutputSettings,
    PriorSettings,
    Scenario,
    SumoSettings,
    TeamSettings,
)
from patrol_sumo.world.vehicles import VehicleSpec

log = logging.getLogger("patrol_sumo.scenario")

SCENARIO_FILE = "scenario.toml"

#: Parameter classes by component kind and name, e.g. ``{"strategy": {"cr": CrParams}}``.
#: The run layer builds it from the registries, so this package never imports strategies.
Catalog = Mapping[str, Mapping[str, type[Any]]]

_SECTIONS = (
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
)


class _Checker:
    """Collects problems while reading typed values out of a TOML table."""

    def __init__(self, file: str, folder: Path) -> None:
        self.file = file
        self.folder = folder
        self.problems: list[Problem] = []

    def add(self, key: str, message: str) -> None:
        self.problems.append(Problem(self.file, key, message))

    def table(self, doc: dict[str, Any], key: str) -> dict[str, Any]:
        value = doc.get(key, {})
        if not isinstance(value, dict):
            self.add(key, "expected a table")
            return {}
        return value

    def unknown(self, table: dict[str, Any], prefix: str, allowed: set[str]) -> None:
        for k in table:
            if k not in allowed:
                self.add(f"{prefix}.{k}", f"unknown key (allowed: {', '.join(sorted(allowed))})")

    def get(
        self,
        table: dict[str, Any],
        prefix: str,
        key: str,
        kind: type | tuple[type, ...],
        default: Any,
        what: str,
        check: Callable[[Any], bool] | None = None,
    ) -> Any:
        if key not in table:
            return default
        value = table[key]
        ok = isinstance(value, kind) and not (isinstance(value, bool) and bool not in _as_tuple(kind))
        if ok and check is not None:
            ok = check(value)
        if not ok:
            self.add(f"{prefix}.{key}", f"expected {what}, got {value!r}")
            return default
        return value

    def number(
        self,
        table: dict[str, Any],
        prefix: str,
        key: str,
        default: float,
        *,
        positive: bool = True,
        minimum: float | None = None,
    ) -> float:
        if minimum is not None:
            return float(
                self.get(
                    table,
                    prefix,
                    key,
                    (int, float),
                    default,
                    f"a number >= {minimum:g}",
                    lambda v: v >= minimum,
                )
            )
        if positive:
            return float(
                self.get(table, prefix, key, (int, float), default, "a positive number", lambda v: v > 0)
            )
        return float(self.get(table, prefix, key, (int, float), default, "a number"))

    def path(self, table: dict[str, Any], prefix: str, key: str, required: bool = True) -> Path | None:
        if key not in table:
            if required:
                self.add(f"{prefix}.{key}", "missing: expected a path relative to the scenario folder")
            return None
        value = table[key]
        if not isinstance(value, str) or not value:
            self.add(f"{prefix}.{key}", f"expected a path (string), got {value!r}")
            return None
        path = (self.folder / value).resolve()
        if not path.is_file():
            self.add(f"{prefix}.{key}", f"file not found: {value} (looked for {path})")
            return None
        return path

    def paths(self, table: dict[str, Any], prefix: str, key: str) -> tuple[Path, ...]:
        value = table.get(key, [])
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            self.add(f"{prefix}.{key}", f"expected a list of paths, got {value!r}")
            return ()
        out = []
        for i, _ in enumerate(value):
            p = self.path({str(i): value[i]}, f"{prefix}.{key}", str(i))
            if p is not None:
                out.append(p)
        return tuple(out)


def _as_tuple(kind: type | tuple[type, ...]) -> tuple[type, ...]:
    return kind if isinstance(kind, tuple) else (kind,)


def _set_dotted(doc: dict[str, Any], dotted: str, value: Any) -> None:
    """Set a dotted key; ``None`` removes it (back to the default)."""
    *parents, last = dotted.split(".")
    node = doc
    for p in parents:
        node = node.setdefault(p, {})
    if value is None:
        node.pop(last, None)
    else:
        node[last] = value


def load_scenario(folder: Path, catalog: Catalog, overrides: Mapping[str, Any] | None = None) -> Scenario:
    """Load and validate the scenario in ``folder``.

    Args:
        folder: The scenario folder (holding ``scenario.toml``).
        catalog: Parameter classes of the registered strategies and beliefs.
        overrides: Dotted keys replacing file values (``{"team.size": 4}``), validated like the file;
            a ``None`` value removes the key. Overriding ``strategy.name`` or ``belief.name`` with a
            different name drops the file's parameters for the old one.

    Returns:
        The scenario.

    Raises:
        InputError: With every problem found.
    """
    folder = Path(folder)
    file = folder / SCENARIO_FILE
    label = str(file)
    if not file.is_file():
        raise InputError(
            [Problem(label, "", f"not found: expected a scenario folder holding {SCENARIO_FILE}")]
        )
    try:
        doc = tomllib.loads(file.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise InputError([Problem(label, "", f"not valid TOML: {exc}")]) from None
    # a new strategy/belief name or dynamics source drops the file's parameters first, so
    # parameters given with it survive
    renames = ("strategy.name", "belief.name", "dynamics.source")
    ordered = sorted((overrides or {}).items(), key=lambda kv: kv[0] not in renames)
    for dotted, value in ordered:
        section, _, key = dotted.partition(".")
        if dotted == "dynamics.source" and isinstance(doc.get("dynamics"), dict):
            old_dyn = doc["dynamics"]
            if old_dyn.get("source", "none") != value and set(old_dyn) - {"source"}:
                log.info("dynamics changed to %r: dropping the file's dynamics keys", value)
                doc["dynamics"] = {}
        if key == "name" and section in ("strategy", "belief"):
            old = doc.get(section, {}) if isinstance(doc.get(section), dict) else {}
            if old.get("name") != value and "params" in old:
                log.info("%s changed to %r: dropping the file's %s.params", section, value, section)
                del old["params"]
        _set_dotted(doc, dotted, value)

    c = _Checker(label, folder.resolve())
    for k in doc:
        if k not in _SECTIONS:
            c.add(k, f"unknown section (allowed: {', '.join(_SECTIONS)})")

    sc = c.table(doc, "scenario")
    c.unknown(sc, "scenario", {"name", "description", "duration", "seed"})
    name = c.get(sc, "scenario", "name", str, folder.resolve().name, "a string")
    description = c.get(sc, "scenario", "description", str, "", "a string")
    duration = c.number(sc, "scenario", "duration", 2500.0)
    seed = int(c.get(sc, "scenario", "seed", int, 1, "an integer >= 0", lambda v: v >= 0))

    graph = _graph(c, c.table(doc, "graph"))
    vehicle = _vehicle(
        c,
        c.table(doc, "vehicle"),
        default_kind="car"
        if isinstance(graph, SumoNetSource | PoiGraphSource | GeoJsonRoadsSource)
        else "robot",
    )
    sumo = _sumo(c, c.table(doc, "sumo"))
    team = _team(c, c.table(doc, "team"))
    strategy = _component(c, c.table(doc, "strategy"), "strategy", catalog, default="cr")
    bt = c.table(doc, "belief")
    prior_keys = {"prior", "noise", "noise_floor", "noise_redraw"}
    belief = _component(c, {k: v for k, v in bt.items() if k not in prior_keys}, "belief", catalog, "lazy")
    prior = PriorSettings(
        kind=c.get(
            bt,
            "belief",
            "prior",
            str,
            "free-flow",
            "'free-flow' or 'nominal'",
            lambda v: v in ("free-flow", "nominal"),
        ),
        noise=c.number(bt, "belief", "noise", 0.0, minimum=0.0),
        noise_floor=c.number(bt, "belief", "noise_floor", 0.05),
        noise_redraw=bool(c.get(bt, "belief", "noise_redraw", bool, False, "true or false")),
    )
    dynamics = _dynamics(c, c.table(doc, "dynamics"), folder.resolve())

    cm = c.table(doc, "comms")
    c.unknown(cm, "comms", {"latency", "range", "loss"})
    comm_range = c.number(cm, "comms", "range", math.inf, minimum=0.0)
    loss = c.get(cm, "comms", "loss", (int, float), 0.0, "a probability in [0, 1]", lambda v: 0 <= v <= 1)
    comms = CommsSettings(
        latency=c.number(cm, "comms", "latency", 0.0, minimum=0.0),
        range=None if math.isinf(comm_range) else comm_range,
        loss=float(loss),
    )

    out = c.table(doc, "output")
    c.unknown(out, "output", {"dir", "idleness_interval", "plot", "record_edges"})
    record = c.get(
        out,
        "output",
        "record_edges",
        list,
        [],
        "a list of [u, v] patrol edges",
        lambda v: all(isinstance(e, list) and len(e) == 2 and all(isinstance(x, int) for x in e) for e in v),
    )
    output = OutputSettings(
        dir=Path(c.get(out, "output", "dir", str, "results", "a path")),
        idleness_interval=c.number(out, "output", "idleness_interval", 10.0),
        plot=bool(c.get(out, "output", "plot", bool, False, "true or false")),
        record_edges=tuple((int(u), int(v)) for u, v in record),
    )

    if graph is not None and vehicle is not None:
        _check_graph(c, graph, vehicle, team, output)
    if c.problems or graph is None or vehicle is None or strategy is None or belief is None:
        raise InputError(c.problems)
    return Scenario(
        folder=folder.resolve(),
        name=name,
        description=description,
        duration=duration,
        seed=seed,
        graph=graph,
        vehicle=vehicle,
        sumo=sumo,
        team=team,
        strategy=strategy,
        belief=belief,
        comms=comms,
        output=output,
        prior=prior,
        dynamics=dynamics if dynamics is not None else NoDynamics(),
    )


def _dynamics(c: _Checker, t: dict[str, Any], folder: Path) -> DynamicsSource | None:
    source = t.get("source", "none")
    if source not in DYNAMICS:
        c.add("dynamics.source", f"expected one of {', '.join(DYNAMICS.names())}, got {source!r}")
        return None
    params, problems = build_params(
        DYNAMICS.get(source), {k: v for k, v in t.items() if k != "source"}, c.file, "dynamics"
    )
    c.problems.extend(problems)
    if params is None:
        return None
    resolved, problems = params.resolve(folder, c.file)
    c.problems.extend(problems)
    return resolved


def _graph(c: _Checker, g: dict[str, Any]) -> GraphSource | None:
    source = g.get("source")
    if source not in SOURCES:
        c.add("graph.source", f"expected one of {', '.join(SOURCES)}, got {source!r}")
        return None
    p = "graph"
    if source == "grid":
        c.unknown(g, p, {"source", "rows", "cols", "spacing", "origin"})
        origin = c.get(
            g,
            p,
            "origin",
            list,
            [1.425, 1.575],
            "[x, y] in metres",
            lambda v: len(v) == 2 and all(isinstance(x, int | float) for x in v),
        )
        return GridSource(
            rows=c.get(g, p, "rows", int, 5, "an integer >= 1", lambda v: v >= 1),
            cols=c.get(g, p, "cols", int, 5, "an integer >= 1", lambda v: v >= 1),
            spacing=c.number(g, p, "spacing", 5.7),
            origin=(float(origin[0]), float(origin[1])),
        )
    if source == "ring":
        c.unknown(g, p, {"source", "vertices", "edge_length"})
        return RingSource(
            vertices=c.get(g, p, "vertices", int, 6, "an integer >= 3", lambda v: v >= 3),
            edge_length=c.number(g, p, "edge_length", 20.0),
        )
    if source == "patrolling_sim":
        c.unknown(g, p, {"source", "file", "weights"})
        weights = c.get(
            g, p, "weights", str, "euclidean", "'euclidean' or 'cost'", lambda v: v in ("euclidean", "cost")
        )
        file = c.path(g, p, "file")
        return None if file is None else PatrollingSimSource(file=file, weights=weights)
    if source == "geojson":
        c.unknown(g, p, {"source", "geojson", "pois", "edges", "snap_radius", "margin"})
        gj, poi_file = c.path(g, p, "geojson"), c.path(g, p, "pois")
        rule = g.get("edges", "delaunay")
        rule_path: str | Path | None = rule if rule in ("delaunay", "complete") else c.path(g, p, "edges")
        snap_r, margin = c.number(g, p, "snap_radius", 800.0), c.number(g, p, "margin", 1500.0)
        if gj is None or poi_file is None or rule_path is None:
            return None
        return GeoJsonRoadsSource(
            geojson=gj, pois=poi_file, edges=rule_path, snap_radius=snap_r, margin=margin
        )
    if source == "pois":
        c.unknown(g, p, {"source", "pois", "edges", "detour"})
        poi_file = c.path(g, p, "pois")
        rule = g.get("edges", "delaunay")
        edge_rule: str | Path | None = rule if rule in ("delaunay", "complete") else c.path(g, p, "edges")
        detour = c.number(g, p, "detour", 1.3)
        if poi_file is None or edge_rule is None:
            return None
        return PoiGraphSource(pois=poi_file, edges=edge_rule, detour=detour)
    c.unknown(g, p, {"source", "net", "pois", "edges", "snap_radius"})
    net, pois = c.path(g, p, "net"), c.path(g, p, "pois")
    snap = c.number(g, p, "snap_radius", 200.0)
    edges_raw = g.get("edges", "delaunay")
    edges: str | Path | None = edges_raw
    if edges_raw not in ("delaunay", "complete"):
        edges = c.path(g, p, "edges")
    if net is None or pois is None or edges is None:
        return None
    return SumoNetSource(net=net, pois=pois, edges=edges, snap_radius=snap)


def _vehicle(c: _Checker, v: dict[str, Any], default_kind: str) -> VehicleSpec | None:
    fields = VehicleSpec.preset_fields()
    c.unknown(v, "vehicle", {"type", *fields})
    kind = c.get(
        v,
        "vehicle",
        "type",
        str,
        default_kind,
        f"one of {', '.join(VehicleSpec.kinds())}",
        lambda k: k in VehicleSpec.kinds(),
    )
    overrides = {}
    for f in fields:
        if f in v:
            overrides[f] = c.number(
                v, "vehicle", f, 0.0, positive=f != "dwell", minimum=0.0 if f == "dwell" else None
            )
    return VehicleSpec.preset(kind, **overrides)


def _sumo(c: _Checker, s: dict[str, Any]) -> SumoSettings:
    c.unknown(s, "sumo", {"step_length", "time_to_teleport", "additional", "route_files", "extra_args"})
    extra = c.get(
        s, "sumo", "extra_args", list, [], "a list of strings", lambda v: all(isinstance(x, str) for x in v)
    )
    return SumoSettings(
        step_length=c.get(
            s,
            "sumo",
            "step_length",
            (int, float),
            1.0,
            "a step between 0.001 and 10 s",
            lambda x: 0.001 <= x <= 10,
        ),
        time_to_teleport=c.number(s, "sumo", "time_to_teleport", -1.0, positive=False),
        additional=c.paths(s, "sumo", "additional"),
        route_files=c.paths(s, "sumo", "route_files"),
        extra_args=tuple(extra),
    )


def _team(c: _Checker, t: dict[str, Any]) -> TeamSettings:
    c.unknown(t, "team", {"size", "starts"})
    size = c.get(t, "team", "size", int, 1, "an integer >= 1", lambda v: v >= 1)
    starts = c.get(
        t,
        "team",
        "starts",
        list,
        None,
        "a list of vertex ids",
        lambda v: all(isinstance(x, int) and not isinstance(x, bool) for x in v),
    )
    if starts is not None and len(starts) != size:
        c.add(
            "team.starts", f"has {len(starts)} entries but team.size is {size}: expected one start per agent"
        )
    return TeamSettings(size=size, starts=None if starts is None else tuple(starts))


def _component(c: _Checker, t: dict[str, Any], kind: str, catalog: Catalog, default: str) -> Component | None:
    c.unknown(t, kind, {"name", "params"})
    known = catalog.get(kind, {})
    name = t.get("name", default)
    if name not in known:
        c.add(f"{kind}.name", f"unknown {kind} {name!r} (known: {', '.join(sorted(known))})")
        return None
    params, problems = build_params(known[name], t.get("params"), c.file, f"{kind}.params")
    c.problems.extend(problems)
    return None if params is None else Component(name, params)


def _check_graph(
    c: _Checker, source: GraphSource, vehicle: VehicleSpec, team: TeamSettings, output: OutputSettings
) -> None:
    try:
        graph = load_graph(source, vehicle.max_speed).graph
    except InputError as exc:
        c.problems.extend(exc.problems)
        return
    if not graph.is_strongly_connected():
        import networkx as nx

        parts = nx.number_strongly_connected_components(graph.graph)
        c.add(
            "graph", f"the patrol graph is not connected ({parts} parts): every vertex must reach every other"
        )
    for i, (u, v) in enumerate(output.record_edges):
        if not graph.has_edge(u, v):
            c.add(f"output.record_edges[{i}]", f"[{u}, {v}] is not a patrol edge")
    for i, v in enumerate(team.starts or ()):
        if not 0 <= v < graph.n:
            c.add(f"team.starts[{i}]", f"vertex {v} is not in the graph (vertices are 0..{graph.n - 1})")
