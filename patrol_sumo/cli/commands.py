"""The subcommands of ``patrol-sumo``: each parses nothing and prints the result."""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path
from typing import Any

import numpy as np

from patrol_sumo.errors import InputError, Problem


def _load(folder: Path, overrides: dict[str, Any] | None = None) -> Any:
    from patrol_sumo.run import catalog
    from patrol_sumo.scenario import load_scenario

    return load_scenario(folder, catalog(), overrides)


def cmd_validate(args: argparse.Namespace) -> int:
    """``validate DIR``: every problem at once, or a one-line OK."""
    from patrol_sumo.cli.main import parse_setting
    from patrol_sumo.plugins import import_plugins

    import_plugins(args.plugin)
    sc = _load(args.scenario, dict(parse_setting(item) for item in args.set))
    print(
        f"ok: {args.scenario} ({sc.name}: {sc.strategy.name}/{sc.belief.name}, {sc.team.size} agents, "
        f"{sc.duration:g} s)"
    )
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    """``run DIR``: one run with a progress bar, a summary, and a results folder."""
    from tqdm import tqdm

    from patrol_sumo.cli.main import overrides_from
    from patrol_sumo.plugins import import_plugins
    from patrol_sumo.run import run_scenario, write_run

    import_plugins(args.plugin)
    sc = _load(args.scenario, overrides_from(args))
    bar = tqdm(
        total=sc.duration,
        unit="sim-s",
        disable=args.no_progress or None,
        leave=False,
        bar_format="{l_bar}{bar}| {n:.0f}/{total:.0f} s [{elapsed}<{remaining}]",
        file=sys.stderr,
    )
    last = [0.0]

    def progress(t: float) -> None:
        bar.update(min(t, sc.duration) - last[0])
        last[0] = min(t, sc.duration)

    try:
        result = run_scenario(sc, backend=args.backend, gui=args.gui, progress=progress)
    finally:
        bar.close()
    folder = write_run(result, sc.output.dir, plot=args.plot or sc.output.plot)
    s = result.summary
    print(
        f"{sc.name}: {s['strategy']}/{s['belief']}, {s['agents']} agents, seed {s['seed']}, {sc.duration:g} s"
    )
    print(f"  mean idleness  {s['mean_idleness']:.2f} s   max idleness {s['max_idleness']:.2f} s")
    trip = s["mean_trip_time"]
    print(
        f"  visits {s['visits']}   trips {s['trips']}   mean trip {trip:.2f} s"
        if trip is not None
        else f"  visits {s['visits']}   no completed trips"
    )
    if s["profile_digest"] is not None:
        print(
            f"  dynamics {s['dynamics']}: E[1/s] {s['profile_inverse_mean']:.2f}, "
            f"blocked {100 * s['profile_blocked_fraction']:.0f}%, {s['speed_edits']} speed edits, "
            f"profile {s['profile_digest']}"
        )
    elif s["dynamics"] != "none":
        print(f"  dynamics {s['dynamics']}")
    if s["messages_sent"]:
        dropped = []
        if s["messages_lost"]:
            dropped.append(f"{s['messages_lost']} lost")
        if s["messages_out_of_range"]:
            dropped.append(f"{s['messages_out_of_range']} copies out of range")
        extra = f" ({', '.join(dropped)})" if dropped else ""
        print(f"  messages {s['messages_sent']} broadcast, {s['messages_delivered']} copies read{extra}")
    if s["teleports"] or s["collisions"]:
        print(f"  teleports {s['teleports']} (patrol {s['patrol_teleports']})   collisions {s['collisions']}")
    print(f"  wall time {result.manifest['wall_time_s']:.1f} s")
    print(f"results: {folder}")
    return 0


def cmd_doctor(args: argparse.Namespace) -> int:
    """``doctor``: SUMO version and binaries; does libsumo load and step?"""
    from patrol_sumo.errors import PatrolSumoError
    from patrol_sumo.run.manifest import environment_manifest
    from patrol_sumo.sumo_env import sumo_binary, sumo_home

    env = environment_manifest()
    print(f"patrol-sumo {env['package_version']}  python {env['python_version']}  ({env['platform']})")
    print(f"SUMO {env['sumo_version']} at {sumo_home()}")
    ok = True
    for name in ("sumo", "sumo-gui", "netconvert", "duarouter"):
        try:
            print(f"  {name:<11} {sumo_binary(name)}")
        except PatrolSumoError as exc:
            ok = False
            print(f"  {name:<11} MISSING ({exc})")
    try:
        import libsumo

        version = libsumo.getVersion()[1] if hasattr(libsumo, "getVersion") else "?"
        print(f"libsumo: loads ({version})")
    except ImportError as exc:
        ok = False
        print(f"libsumo: FAILED to load: {exc}")
    print("ok" if ok else "problems found")
    return 0 if ok else 1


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


def _catalogue(registry: Any, params_of: Any = lambda cls: cls.Params) -> int:
    from patrol_sumo.params import describe_params

    for name, cls in registry:
        print(f"{name:<12} {cls.summary}")
        for pname, ptype, default, doc in describe_params(params_of(cls)):
            shown = "unset" if default is None else json.dumps(default)
            print(f"    {pname} ({ptype}, default {shown}): {doc}")
    return 0


def cmd_strategies(args: argparse.Namespace) -> int:
    """``strategies``: the catalogue of registered strategies."""
    from patrol_sumo.strategies import STRATEGIES

    return _catalogue(STRATEGIES)


def cmd_beliefs(args: argparse.Namespace) -> int:
    """``beliefs``: the catalogue of registered beliefs."""
    from patrol_sumo.beliefs import BELIEFS

    return _catalogue(BELIEFS)


def cmd_dynamics(args: argparse.Namespace) -> int:
    """``dynamics``: the catalogue of dynamics sources."""
    from patrol_sumo.dynamics import DYNAMICS

    return _catalogue(DYNAMICS, params_of=lambda cls: cls)


def cmd_plot_profile(args: argparse.Namespace) -> int:
    """``plot-profile``: draw a speed-factor profile and print its statistics."""
    from patrol_sumo.atomic import atomic_path
    from patrol_sumo.cli.main import parse_setting
    from patrol_sumo.dynamics import SpeedProfile
    from patrol_sumo.report.plots import plot_profile
    from patrol_sumo.run import build_plan

    src: Path = args.source
    if src.is_dir():
        sc = _load(src, dict(parse_setting(item) for item in args.set))
        plan = build_plan(sc)  # the dynamics exactly as a run builds them (same digest)
        if plan.profile is None:
            what = "background traffic (congestion comes from SUMO)" if plan.traffic else "no speed profile"
            raise InputError(
                [Problem(str(src / "scenario.toml"), "dynamics.source", f"{what}: nothing to plot")]
            )
        profile, label, horizon = plan.profile, f"{sc.name}: {plan.profile.kind}", sc.duration
    else:
        profile, label, horizon = SpeedProfile.load(src), f"{src}", None
    if args.edges:
        try:
            edges = [tuple(int(x) for x in part.split("-")) for part in args.edges.split(",")]
        except ValueError:
            raise InputError(
                [Problem("--edges", "", f"expected edges like 0-1,5-6, got {args.edges!r}")]
            ) from None
        unknown = [e for e in edges if e not in profile.index]
        if unknown or any(len(e) != 2 for e in edges):
            raise InputError([Problem("--edges", "", f"not edges of the profile: {unknown or edges}")])
    else:
        k = max(1, min(args.count, len(profile.edges)))
        edges = [profile.edges[i] for i in np.linspace(0, len(profile.edges) - 1, k).round().astype(int)]
    out: Path = args.output or Path("profile.png")
    with atomic_path(out) as tmp:
        plot_profile(profile, [(int(e[0]), int(e[1])) for e in edges], tmp, title=label, horizon=horizon)
    print(
        f"{label}: {len(profile.edges)} edges, {len(profile.times)} samples, "
        f"E[1/s] {profile.inverse_mean(horizon):.3f}, "
        f"blocked {100 * profile.blocked_fraction(horizon):.1f}%, "
        f"digest {profile.digest()}"
    )
    print(f"plot: {out}")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    """``sweep DIR``: run a sweep's unfinished runs; exit 1 if any failed."""
    import dataclasses

    from tqdm import tqdm

    from patrol_sumo.sweep import EXECUTORS, RayExecutor, load_sweep, prepare, run_sweep, sweep_folder
    from patrol_sumo.sweep.work import results_folder

    spec = load_sweep(args.folder)
    if args.timeout is not None:
        spec = dataclasses.replace(spec, timeout=args.timeout)
    folder = sweep_folder(spec, args.output)
    if args.dry_run:
        runs = prepare(spec)
        done = sum((results_folder(folder / "runs", r) / "summary.json").exists() for r in runs)
        for r in runs:
            print(f"{r.key}  " + " ".join(f"{k}={v}" for k, v in r.task.factors.items()))
        print(f"{len(runs)} runs, {done} finished, {len(runs) - done} to do -> {folder}")
        return 0
    cls = EXECUTORS[args.executor]
    executor = (
        RayExecutor(args.jobs, spec.timeout, spec.plugins, address=args.address)
        if cls is RayExecutor
        else cls(args.jobs, spec.timeout, spec.plugins)
    )
    bar: Any = None

    def progress(ok: int, failed: int, total: int) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, unit="run", disable=args.no_progress or None, leave=False)
        bar.update(1)
        bar.set_postfix(failed=failed)

    command = "patrol-sumo " + " ".join(sys.argv[1:])
    try:
        outcome = run_sweep(spec, executor, output=args.output, progress=progress, command=command)
    finally:
        if bar is not None:
            bar.close()
    per_run = outcome.wall_time / outcome.finished if outcome.finished else 0.0
    print(
        f"sweep {spec.name}: {outcome.total} runs, {outcome.skipped} already done, "
        f"{outcome.finished} finished, {outcome.failed} failed, {outcome.wall_time:.1f} s "
        f"({per_run:.2f} s per run with {args.jobs} jobs)"
    )
    print(f"results: {outcome.folder / 'runs.parquet'}")
    if outcome.failed:
        print(f"failures: {outcome.folder / 'failures'} (rerun the command to retry them)", file=sys.stderr)
        return 1
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    """``report RESULTS``: Markdown, CSV tables and PNG figures from a sweep's dataset."""
    from patrol_sumo.report.study import write_report

    out = write_report(args.results, args.output)
    print(f"report: {out / 'report.md'}")
    return 0


def cmd_fetch_routes(args: argparse.Namespace) -> int:
    """``fetch-routes POIS``: a travel-time profile of every patrol edge and slot of a future day."""
    import datetime as dt
    import os

    from patrol_sumo.graph.poi_graph import poi_edges
    from patrol_sumo.graph.sumo_net import default_cache_dir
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


def cmd_plot_graph(args: argparse.Namespace) -> int:
    """``plot-graph DIR``: the patrol graph over its vertices."""
    from patrol_sumo.atomic import atomic_path
    from patrol_sumo.report.plots import plot_patrol_graph

    sc = _load(args.scenario)
    graph = sc.graph.load(sc.vehicle.max_speed).graph
    out: Path = args.output or Path("graph.png")
    with atomic_path(out) as tmp:
        plot_patrol_graph(
            graph, tmp, title=f"{sc.name}: {graph.n} vertices, {len(graph.edges)} directed edges"
        )
    print(f"plot: {out}")
    return 0


def cmd_plot_travel_times(args: argparse.Namespace) -> int:
    """``plot-travel-times``: edges' travel times over the day."""
    from patrol_sumo.atomic import atomic_path
    from patrol_sumo.report.plots import plot_travel_times
    from patrol_sumo.run import build_plan
    from patrol_sumo.travel.table import TravelTimeTable, mean_pairwise_correlation

    src: Path = args.source
    if src.is_dir():
        sc = _load(src)
        table = build_plan(sc).table  # the table exactly as a run replays it
        if table is None:
            problem = Problem(
                str(src / "scenario.toml"), "dynamics.source", "expected synthetic-city or travel-times"
            )
            raise InputError([problem])
        label = sc.name
    else:
        table, label = TravelTimeTable.load(src), src.name
    all_edges = table.edges
    if args.edges:
        edges = [(int(a), int(b)) for a, b in (part.split("-") for part in args.edges.split(","))]
    else:
        edges = [all_edges[i] for i in np.linspace(0, len(all_edges) - 1, 4).round().astype(int)]
    out: Path = args.output or Path("travel-times.png")
    with atomic_path(out) as tmp:
        plot_travel_times(table, edges, tmp, title=label)
    _, d = table.matrix("duration_s")
    m = table.frame["duration_s"] / table.frame["static_duration_s"]
    print(
        f"{label}: {len(all_edges)} edges x {table.slots} slots; mean x free flow {m.mean():.3f}; "
        f"mean inter-edge correlation {mean_pairwise_correlation(d):.3f}; "
        f"source {table.meta.get('source', '?')}"
    )
    print(f"plot: {out}")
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
