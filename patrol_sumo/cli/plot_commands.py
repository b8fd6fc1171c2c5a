"""``plot-profile``, ``plot-graph`` and ``plot-travel-times``: figures of a scenario's inputs."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from patrol_sumo.cli.commands import _load
from patrol_sumo.errors import InputError, Problem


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


def cmd_plot_graph(args: argparse.Namespace) -> int:
    """``plot-graph DIR``: the patrol graph over its vertices."""
    from patrol_sumo.atomic import atomic_path
    from patrol_sumo.report.plots import plot_patrol_graph

    sc = _load(args.scenario)
    graph = sc.patrol_graph().graph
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


def cmd_plot_map(args: argparse.Namespace) -> int:
    """``plot-map RUN_DIR``: the network with vertices coloured by idleness, and the agents."""
    from patrol_sumo.report.maps import animate_run_map, load_run_map, plot_run_map, run_net

    net = run_net(args.run)
    if net is None and (args.run / "config.json").is_file():  # the cached network is gone: build it again
        from patrol_sumo.run.setup import build_layout
        from patrol_sumo.scenario.config import load_run_scenario

        net = build_layout(load_run_scenario(args.run)).net_file
    m = load_run_map(args.run, net)
    if args.animate:
        out = args.output or args.run / "map.gif"
        try:
            animate_run_map(m, out, frames=args.frames)
        except RuntimeError as exc:
            raise InputError([Problem(str(out), "--animate", str(exc))]) from None
    else:
        out = plot_run_map(m, args.output or args.run / "map.png", times=args.time)
    print(f"plot: {out}")
    return 0
