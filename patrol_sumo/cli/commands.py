"""The core subcommands of ``patrol-sumo``: run, validate, doctor and the catalogues; each only prints."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any


def _load(
    folder: Path, overrides: dict[str, Any] | None = None, origins: dict[str, tuple[str, str]] | None = None
) -> Any:
    from patrol_sumo.scenario import load_scenario

    return load_scenario(folder, overrides, origins=origins)


def cmd_validate(args: argparse.Namespace) -> int:
    """``validate DIR``: every problem at once, or a one-line OK."""
    from patrol_sumo.cli.main import parse_setting
    from patrol_sumo.plugins import import_plugins

    import_plugins(args.plugin)
    overrides = dict(parse_setting(item) for item in args.set)
    if _is_sweep_folder(args.scenario):
        return _validate_sweep(args.scenario, overrides)
    sc = _load(args.scenario, overrides, {key: ("--set", key) for key in overrides})
    for line in scenario_notes(sc):
        print(f"note: {line}")
    for line in coverage_warnings(sc):
        print(f"warning: {line}")
    print(
        f"ok: {args.scenario} ({sc.name}: {sc.strategy.name}/{sc.belief.name}, {sc.team.size} agents, "
        f"{sc.duration:g} s{_window(sc)})"
    )
    return 0


def _is_sweep_folder(folder: Path) -> bool:
    from patrol_sumo.scenario.validate import SCENARIO_FILE
    from patrol_sumo.sweep.spec import SWEEP_FILE

    return (folder / SWEEP_FILE).is_file() and not (folder / SCENARIO_FILE).is_file()


def _validate_sweep(folder: Path, overrides: dict[str, Any]) -> int:
    """``validate`` of a sweep folder: every run checked against its scenario (its plug-ins loaded)."""
    from patrol_sumo.errors import InputError, Problem
    from patrol_sumo.sweep import load_sweep, prepare
    from patrol_sumo.sweep.spec import SWEEP_FILE

    if overrides:  # a sweep's settings are its own file's; --set would be silently dropped
        raise InputError(
            [Problem("--set", ", ".join(overrides), f"applies to a scenario folder; {folder} is a sweep's "
                     f"(set it in its {SWEEP_FILE}'s [fixed], or a [[part]]'s fixed)")]
        )  # fmt: skip
    spec = load_sweep(folder)
    runs = prepare(spec)
    scenarios = sorted({r.task.scenario for r in runs})
    plugins = f"; plug-ins {', '.join(Path(p).name for p in spec.plugins)}" if spec.plugins else ""
    print(
        f"ok: {folder / SWEEP_FILE} ({spec.name}: {len(runs)} runs over {len(scenarios)} "
        f"scenario{'s' if len(scenarios) != 1 else ''}, {', '.join(scenarios)}{plugins})"
    )
    return 0


def _window(sc: Any) -> str:
    """`` from 07:00:00`` for a run that begins at a time of day."""
    from patrol_sumo.clock import format_clock

    return f" from {format_clock(sc.begin)}" if sc.begin else ""


def coverage_warnings(sc: Any) -> list[str]:
    """What the team cannot cover in the run, from the patrol edges' nominal times (one line each)."""
    from patrol_sumo.graph.coverage import coverage

    graph = sc.patrol_graph().graph
    return coverage(graph, sc.team.size).warnings(sc.duration, graph)


def scenario_notes(sc: Any) -> list[str]:
    """What a user should know of how the scenario was read: POIs moved or spread, a SUMO configuration."""
    from patrol_sumo.graph.road_net import MOVED_NOTE
    from patrol_sumo.scenario.demand import describe_demand
    from patrol_sumo.scenario.validate import SUMO_DEFAULT

    notes = []
    if sc.origins:
        name = sc.sumo.config.name
        taken = sorted(k for k, v in sc.origins.items() if v.startswith(name))
        notes.append(f"from {name}: {', '.join(taken) or 'nothing'}")
        defaults = sorted(k for k, v in sc.origins.items() if v == SUMO_DEFAULT)
        if defaults:
            notes.append(f"SUMO's defaults ({name} leaves them unset): {', '.join(defaults)}")
        notes += [f"{name} changed: {change}" for change in sc.sumo_config_changes()]
    demand_files = [*sc.sumo.route_files, *getattr(sc.dynamics, "route_files", ()), *sc.sumo.additional]
    demand = describe_demand(demand_files, sc.begin, sc.begin + sc.duration)
    if demand is not None:
        notes.append(f"demand: {demand}")
    road = sc.patrol_graph().road
    if road is None:
        return notes
    if road.generated:
        notes.append(
            f"{road.graph.n} POIs spread over {road.net_file.name} (graph.seed {sc.graph.seed}); "
            "each run writes them to its pois.csv"
        )
    for v, snap in road.moved(MOVED_NOTE):
        stop = road.stops[v]
        why = f": {snap.note}" if snap.note else ""
        notes.append(f"POI {snap.label} (vertex {v}) moved {snap.moved:.0f} m to road {stop.edge}{why}")
    return notes


def cmd_run(args: argparse.Namespace) -> int:
    """``run DIR``: one run with a progress bar, a summary, and a results folder."""
    started = time.perf_counter()
    from tqdm import tqdm

    from patrol_sumo.cli.main import gui_options_from, overrides_from
    from patrol_sumo.plugins import import_plugins
    from patrol_sumo.run import patrol_warnings, run_scenario, write_run

    import_plugins(args.plugin)
    if args.scenario is None:  # the README's first command: the shipped grid, results here
        from patrol_sumo.shipped import DEFAULT_EXAMPLE, examples_root

        args.scenario = examples_root() / DEFAULT_EXAMPLE
        print(f"running the shipped example {DEFAULT_EXAMPLE} ({args.scenario})")
    sc = _load(args.scenario, *overrides_from(args))
    for line in coverage_warnings(sc):  # before the run, so that a run that cannot patrol is not waited for
        print(f"warning: {line}")
    gui = (
        gui_options_from(args, sc.output.dir / sc.name / "screenshots")
        if args.gui or args.screenshot_at
        else False
    )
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
        backend = "auto" if args.backend == "graph" else args.backend  # the world is in the scenario
        result = run_scenario(sc, backend=backend, gui=gui, progress=progress)
    finally:
        bar.close()
    sc = result.scenario  # --backend graph runs the scenario in the graph world
    folder = write_run(result, sc.output.dir, plot=args.plot or sc.output.plot)
    s = result.summary
    print(
        f"{sc.name}: {s['strategy']}/{s['belief']}, {s['agents']} agents, seed {s['seed']}, {sc.duration:g} s"
        f"{_window(sc)}{' (graph world)' if s['world'] == 'graph' else ''}"
    )
    trip = s["mean_trip_time"]
    if not s["agents"]:
        print("  baseline: no patrol (team.size = 0), the scenario's traffic alone")
    elif trip is None:  # every idleness is just the time since the start: not a patrol's figure
        print(f"  no trip finished: mean idleness {s['mean_idleness']:.2f} s is the time since t = 0")
    else:
        print(f"  mean idleness  {s['mean_idleness']:.2f} s   max idleness {s['max_idleness']:.2f} s")
        print(f"  visits {s['visits']}   trips {s['trips']}   mean trip {trip:.2f} s")
    for warning in patrol_warnings(s):
        print(f"  warning: {warning}")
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
    if s["traffic_departed"]:
        mean = s["traffic_mean_travel_time"]
        print(
            f"  traffic {s['traffic_departed']} departed, {s['traffic_arrived']} arrived"
            + (f", mean travel time {mean:.1f} s" if mean is not None else "")
            + (f", {s['traffic_teleports']} teleports" if s["traffic_teleports"] else "")
        )
    if s["patrol_distance"] is not None:
        print(
            f"  patrol fleet {s['patrol_distance'] / 1000:.1f} km, waiting {s['patrol_waiting_time']:.0f} s, "
            f"CO2 {s['patrol_co2'] / 1000:.2f} kg, fuel {s['patrol_fuel'] / 1000:.2f} kg"
            + (f", {s['patrol_insertion_wait']:.0f} s waiting to enter" if s["patrol_insertion_wait"] else "")
        )
    if s["teleports"] or s["collisions"]:
        print(f"  teleports {s['teleports']} (patrol {s['patrol_teleports']})   collisions {s['collisions']}")
    if s.get("agents_lost") or sc.faults:
        down = ", ".join(f"{t:.0f}" for t in s.get("agent_downtime", []))
        print(f"  agents lost {s['agents_lost']} {s.get('lost_agents', [])}; downtime per agent (s): {down}")
    took = time.perf_counter() - started
    print(
        f"  wall time {result.manifest['wall_time_s']:.1f} s building the network, starting SUMO and "
        f"simulating ({took:.1f} s for the whole command, results written)"
    )
    print(f"results: {folder}")
    for picture in ("idleness.png", "weights.png"):
        if (folder / picture).is_file():
            print(f"plot: {folder / picture}")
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


def _catalogue(args: argparse.Namespace, registry: Any, params_of: Any = lambda cls: cls.Params) -> int:
    from patrol_sumo.catalog import describe_params
    from patrol_sumo.plugins import import_plugins

    import_plugins(args.plugin)

    from patrol_sumo.cli.main import plain

    for name, cls in registry:
        print(f"{name:<12} {plain(cls.summary)}")
        for pname, ptype, default, doc in describe_params(params_of(cls)):
            shown = "unset" if default is None else json.dumps(default)
            print(f"    {pname} ({ptype}, default {shown}): {plain(doc)}")
    return 0


def cmd_strategies(args: argparse.Namespace) -> int:
    """``strategies``: the catalogue of registered strategies."""
    from patrol_sumo.strategies import STRATEGIES

    return _catalogue(args, STRATEGIES)


def cmd_beliefs(args: argparse.Namespace) -> int:
    """``beliefs``: the catalogue of registered beliefs."""
    from patrol_sumo.beliefs import BELIEFS

    return _catalogue(args, BELIEFS)


def cmd_dynamics(args: argparse.Namespace) -> int:
    """``dynamics``: the catalogue of dynamics sources."""
    from patrol_sumo.dynamics import DYNAMICS

    return _catalogue(args, DYNAMICS, params_of=lambda cls: cls)


def cmd_watch(args: argparse.Namespace) -> int:
    """``watch RUN_DIR``: re-run a finished run in sumo-gui and check that it reproduces its summary."""
    from patrol_sumo.cli.main import gui_options_from
    from patrol_sumo.errors import read_text
    from patrol_sumo.run import run_scenario
    from patrol_sumo.scenario.config import load_run_scenario

    sc = load_run_scenario(args.run)
    stored_file = args.run / "summary.json"
    stored = json.loads(read_text(stored_file)) if stored_file.is_file() else None
    print(
        f"watching {args.run} in sumo-gui ({sc.name}: {sc.strategy.name}/{sc.belief.name}, {sc.duration:g} s)"
    )
    result = run_scenario(sc, gui=gui_options_from(args, args.run / "screenshots"))
    if stored is None:
        print(f"no summary.json in {args.run} to compare with")
        return 0
    ours = json.loads(json.dumps(result.summary, default=str))
    differ = sorted(k for k in set(stored) | set(ours) if stored.get(k) != ours.get(k))
    if differ:
        shown = ", ".join(f"{k}: {stored.get(k)!r} -> {ours.get(k)!r}" for k in differ[:4])
        print(f"DIFFERS from the stored summary in {len(differ)} key(s): {shown}")
        return 1
    print(f"reproduced: the summary equals {stored_file} (mean idleness {ours['mean_idleness']:.2f} s)")
    return 0
