"""Bringing data in: ``import-map``, ``import-osm`` and ``fetch-routes``."""

from __future__ import annotations

import argparse
import shutil
from pathlib import Path

from patrol_sumo.errors import InputError, Problem


def cmd_import_map(args: argparse.Namespace) -> int:
    """``import-map FILE.graph OUTDIR``: a scenario folder around a patrolling_sim map."""
    from patrol_sumo.atomic import atomic_directory
    from patrol_sumo.graph.patrolling_sim import read_patrolling_sim_graph
    from patrol_sumo.scenario.template import scenario_template

    graph = read_patrolling_sim_graph(args.graph_file, weights=args.weights)
    if not graph.is_strongly_connected():
        raise InputError([Problem(str(args.graph_file), "", "the map is not connected")])
    out: Path = args.outdir
    if out.exists() and any(out.iterdir()) and not args.force:
        raise InputError([Problem(str(out), "", "exists and is not empty (use --force to replace it)")])
    name = out.resolve().name
    n_edges = len(graph.undirected_edges())
    with atomic_directory(out) as tmp:
        shutil.copyfile(args.graph_file, tmp / args.graph_file.name)
        what = f"patrolling_sim map {args.graph_file.name}: {graph.n} vertices, {n_edges} edges"
        sections = {
            "scenario": {"name": name, "description": what},
            "graph": {"source": "patrolling_sim", "file": args.graph_file.name, "weights": args.weights},
            "vehicle": {"type": "robot"},
            "team": {"size": args.agents},
        }
        comment = f"Imported from {args.graph_file.name} by patrol-sumo import-map."
        (tmp / "scenario.toml").write_text(scenario_template(sections, comment), encoding="utf-8")
    print(
        f"imported {args.graph_file} ({graph.n} vertices, {len(graph.undirected_edges())} edges) into {out}"
    )
    return 0


def cmd_fetch_routes(args: argparse.Namespace) -> int:
    """``fetch-routes POIS``: a travel-time profile of every patrol edge and slot of a future day."""
    import datetime as dt
    import os

    from patrol_sumo.graph.poi_graph import poi_edges
    from patrol_sumo.sumo_env import default_cache_dir
    from patrol_sumo.travel.google_routes import URL, FetchSettings, RoutesFetcher, plan

    try:
        day = dt.date.fromisoformat(args.date)
    except ValueError:
        raise InputError([Problem("--date", "", f"expected YYYY-MM-DD, got {args.date!r}")]) from None
    labels, lat_lon, edges = poi_edges(args.pois, args.edges)
    settings = FetchSettings(
        day=day,
        timezone=args.timezone,
        slot_minutes=args.slot_minutes,
        routing_preference=args.routing,
        traffic_model=args.traffic_model,
        elements_per_minute=args.epm,
        url=args.url or URL,
    )
    p = plan(edges, len(settings.departures()), settings.routing_preference)
    print(
        f"{len(labels)} POIs, {len(edges)} directed patrol edges, {len(settings.departures())} slots: "
        f"{len(p.requests)} requests, {p.elements} billable elements "
        f"(at least {p.elements / settings.elements_per_minute:.1f} min "
        f"at {settings.elements_per_minute:g} per minute)"
    )
    if args.dry_run:
        return 0
    key = os.environ.get(args.key_env, "")
    if not key:
        raise InputError(
            [Problem(f"${args.key_env}", "", "expected the Routes API key in this environment variable")]
        )
    cache = args.cache or default_cache_dir() / "routes"
    fetcher = RoutesFetcher(key, settings, cache)
    table = fetcher.fetch(lat_lon, edges)
    out = args.out or cache / f"profile-{args.pois.stem}-{day.isoformat()}.parquet"
    table.meta |= {"pois": str(args.pois), "edges": args.edges}
    table.save(out)
    errors = int(table.frame["error"].notna().sum())
    fallbacks = int(table.frame["fallback"].sum())
    print(f"{fetcher.sent} requests sent; {errors} element errors, {fallbacks} fallback elements")
    print(f"profile: {out} (Google data: keep it to yourself, do not commit or redistribute it)")
    return 0


#: netconvert options for city patrol on OSM data: cars' roads only, geo-referenced, U-turns allowed.
OSM_NETCONVERT = (
    "--geometry.remove", "true", "--roundabouts.guess", "true", "--ramps.guess", "true",
    "--junctions.join", "true", "--tls.guess-signals", "true", "--tls.discard-simple", "true",
    "--keep-edges.by-vclass", "passenger", "--remove-edges.isolated", "true",
    "--keep-edges.components", "1", "--no-turnarounds.geometry", "false", "--proj.utm", "true",
)  # fmt: skip


def cmd_import_osm(args: argparse.Namespace) -> int:
    """``import-osm FILE OUT``: a SUMO road network for the ``sumo_net`` graph source."""
    import subprocess

    from patrol_sumo.atomic import atomic_path
    from patrol_sumo.sumo_env import sumo_binary

    src: Path = args.osm
    if not src.is_file():
        raise InputError([Problem(str(src), "", "no such OSM file")])
    if args.out.exists() and not args.force:
        raise InputError([Problem(str(args.out), "", "exists (use --force to replace it)")])
    with atomic_path(args.out) as tmp:
        cmd = [str(sumo_binary("netconvert")), "--osm-files", str(src), *OSM_NETCONVERT, "-o", str(tmp)]
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            lines = (proc.stderr or proc.stdout).strip().splitlines()
            raise InputError(
                [Problem(str(src), "", f"netconvert failed: {lines[-1] if lines else proc.returncode}")]
            )
    print(f'network: {args.out} (use it with [graph] source = "sumo_net", net = ..., pois = ...)')
    return 0


def cmd_import_sumo(args: argparse.Namespace) -> int:
    """``import-sumo CONFIG OUTDIR``: a scenario folder that patrols a SUMO scenario as it is."""
    import os
    import tomllib

    from patrol_sumo.atomic import atomic_directory
    from patrol_sumo.clock import format_clock
    from patrol_sumo.graph.road_net import load_road_network
    from patrol_sumo.scenario import Scenario
    from patrol_sumo.scenario.demand import describe_demand
    from patrol_sumo.scenario.sumocfg import read_sumo_config
    from patrol_sumo.scenario.template import scenario_template

    src: Path = args.config
    if not src.is_file():
        raise InputError([Problem(str(src), "", "no such SUMO configuration")])
    config = read_sumo_config(src.resolve())
    if config.net is None:
        raise InputError([Problem(str(src), "net-file", "missing: the configuration names no network")])
    out: Path = args.outdir
    if out.exists() and any(out.iterdir()) and not args.force:
        raise InputError([Problem(str(out), "", "exists and is not empty (use --force to replace it)")])
    pois = args.pois_file if args.pois_file is not None else args.pois
    road = load_road_network(config.net, pois, "delaunay", seed=args.seed)
    final = out.resolve()

    def rel(p: Path) -> str:
        return os.path.relpath(p, final)

    sections: dict[str, dict[str, object]] = {
        "scenario": {
            "name": final.name,
            "description": f"a patrol on {src.name} ({road.graph.n} POIs)",
            "seed": args.seed,
            # begin and duration come from the configuration (its begin, and its end less the begin)
            "begin": None,
            "duration": None if config.end is not None else 3600.0,
        },
        "graph": {"source": "sumo_net", "pois": "pois.csv", "edges": "delaunay"},
        "vehicle": {"type": "car"},
        "sumo": {"config": rel(src.resolve())},
        "team": {"size": args.agents},
        "strategy": {"name": args.strategy},
    }
    if config.route_files:  # the demand drives as background traffic, which beliefs may read off SUMO
        sections["sumo"]["route_files"] = []
        sections["dynamics"] = {"source": "traffic", "route_files": [rel(p) for p in config.route_files]}
    comment = (
        f"Imported from {src.name} by patrol-sumo import-sumo: it runs as its author set it.\n# Its network,"
        " demand, additional files, time window, step, teleport time, seed and other options are used\n# (a"
        " key set here overrides the configuration's; patrol-sumo validate lists what the run changes);\n#"
        " the demand runs as background traffic ([dynamics]), so beliefs may read SUMO's traffic."
    )
    with atomic_directory(out) as tmp:
        (tmp / "pois.csv").write_text(road.pois_csv(), encoding="utf-8")
        (tmp / "scenario.toml").write_text(scenario_template(sections, comment), encoding="utf-8")
        # the folder must run as written: read it from here (beside OUTDIR, so relative paths are the
        # same), its problems named as in OUTDIR
        doc = tomllib.loads((tmp / "scenario.toml").read_text(encoding="utf-8"))
        sc = Scenario.from_dict(doc, tmp, file=str(out / "scenario.toml"))
    spread = f"spread over {config.net.name} (seed {args.seed})" if road.generated else f"from {pois}"
    print(f"imported {src} into {out}: {road.graph.n} POIs {spread}, {len(road.routes)} patrol edges")
    demand = describe_demand([*config.route_files, *config.additional], sc.begin, sc.begin + sc.duration)
    if demand is not None:
        print(f"  demand: {demand}")
    print(f"  run: {sc.duration:g} s from {format_clock(sc.begin)} (patrol-sumo run {out})")
    return 0


def cmd_examples(args: argparse.Namespace) -> int:
    """``examples``: the shipped scenarios and studies, one line each."""
    from patrol_sumo.shipped import list_examples

    examples = list_examples()
    width = max(len(e.name) for e in examples)
    for e in examples:
        print(f"{e.name:<{width}}  {e.kind:<17} {e.description}")
    print("copy one to edit: patrol-sumo example NAME [DIR]; run it: patrol-sumo run DIR")
    return 0


def cmd_example(args: argparse.Namespace) -> int:
    """``example NAME [DIR]``: copy a shipped example into a new folder."""
    from patrol_sumo.shipped import copy_example

    folder, inside = copy_example(args.name, args.dir)
    print(f"copied {args.name} to {folder}")
    verb = "sweep" if not (inside / "scenario.toml").is_file() else "run"
    print(f"  patrol-sumo {verb} {inside}")
    return 0
