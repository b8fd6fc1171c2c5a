"""Maps of a finished run: the road network, the patrol graph, vertices coloured by idleness, agents.

Works headless (matplotlib's Agg). On a road network each patrol edge is drawn along the roads it
drives, over the network. Idleness at a time ``T`` is ``T`` minus the vertex's last visit
at or before ``T`` (``T`` itself if it was never visited); over the run, the time-mean and the
longest gap. An agent's position at ``T`` is between the vertex it last reached and the one it
reached next, by the fraction of that trip's time gone: along the patrol edge's roads where the map
has them (by length: the trip's own speeds are not recorded), else on the straight line.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from patrol_sumo.atomic import atomic_path
from patrol_sumo.monitor import IdlenessMonitor

if TYPE_CHECKING:
    from patrol_sumo.graph.road_model import RoadModel
    from patrol_sumo.graph.road_net import RoadNetwork

#: The live view's scale: green at 0, yellow at half the scale, red at the scale.
COLOURS = ("#00aa00", "#ffd200", "#dc0000")


@dataclass(frozen=True)
class RunMap:
    """What a map of one run shows.

    Attributes:
        name: A title (scenario and run).
        positions: Vertex positions ``(n, 2)`` in network metres.
        labels: Vertex labels.
        edges: Patrol edges ``(u, v)``.
        visits: The run's visits (``time, agent, vertex, from_vertex``).
        duration: The run's length (s).
        roads: Road polylines of the SUMO network (may be empty).
        paths: Per patrol edge (in ``edges`` order), the polyline along the roads it drives, from
            one POI's stop to the other's; empty where the patrol graph is its own network (each
            patrol edge is then one straight road).
    """

    name: str
    positions: NDArray[np.float64]
    labels: tuple[str, ...]
    edges: tuple[tuple[int, int], ...]
    visits: pd.DataFrame
    duration: float
    roads: tuple[NDArray[np.float64], ...] = ()
    paths: tuple[NDArray[np.float64], ...] = ()

    @property
    def by_edge(self) -> dict[tuple[int, int], NDArray[np.float64]]:
        """Each patrol edge's road path (none where the map has no paths)."""
        return dict(zip(self.edges, self.paths, strict=True)) if self.paths else {}


def road_shapes(model: RoadModel) -> tuple[NDArray[np.float64], ...]:
    """Every road's centre line (no junction-internal lanes) of a SUMO network."""
    return tuple(np.asarray(model.edge_shape(e, junctions=False), dtype=float) for e in range(len(model.ids)))


def patrol_paths(road: RoadNetwork, model: RoadModel) -> tuple[NDArray[np.float64], ...]:
    """Each patrol edge's route over the roads as a polyline, from the origin's stop to the target's.

    Args:
        road: The patrol graph on its road network (stops and routes).
        model: That network's roads (their shapes).
    """
    out = []
    for u, v in road.graph.edges:
        route = road.routes[(u, v)]
        start, end = road.stops[u], road.stops[v]
        pieces = []
        for k, rid in enumerate(route):
            e = model.index[rid]
            shape = np.asarray(model.edge_shape(e, junctions=False), dtype=float)
            length = float(model.length[e]) or 1.0
            lo = start.pos / length if k == 0 else 0.0
            hi = end.pos / length if k == len(route) - 1 else 1.0
            pieces.append(_part(shape, lo, min(max(hi, lo), 1.0)))
        out.append(np.concatenate(pieces))
    return tuple(out)


def _part(shape: NDArray[np.float64], lo: float, hi: float) -> NDArray[np.float64]:
    """The stretch of a polyline between two fractions of its drawn length."""
    seg = np.hypot(*np.diff(shape, axis=0).T) if len(shape) > 1 else np.zeros(0)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    total = float(cum[-1])
    if total <= 0:
        return shape[:1]
    a, b = lo * total, hi * total
    inner = shape[(cum > a) & (cum < b)]
    ends = [np.interp(x, cum, shape[:, 0]) for x in (a, b)], [np.interp(x, cum, shape[:, 1]) for x in (a, b)]
    first, last = np.array([ends[0][0], ends[1][0]]), np.array([ends[0][1], ends[1][1]])
    return np.vstack([first, inner, last])


def _monitor(visits: pd.DataFrame, n: int) -> IdlenessMonitor:
    """The run's ground-truth monitor again, from its visits."""
    return IdlenessMonitor.from_visits(n, visits[["time", "vertex", "agent"]].itertuples(index=False))


def idleness_at(visits: pd.DataFrame, n: int, t: float) -> NDArray[np.float64]:
    """Idleness of every vertex at ``t`` (since time 0 if never visited by then)."""
    return _monitor(visits, n).idleness_at(t)


def idleness_over_run(
    visits: pd.DataFrame, n: int, horizon: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Time-mean and largest idleness of every vertex over ``[0, horizon]``."""
    return _monitor(visits, n).per_vertex(horizon)


def agent_positions(
    visits: pd.DataFrame,
    positions: NDArray[np.float64],
    t: float,
    paths: dict[tuple[int, int], NDArray[np.float64]] | None = None,
) -> NDArray[np.float64]:
    """Where every agent is at ``t``: between its last vertex and its next, by the trip's elapsed share.

    Along the trip's patrol edge's road path where ``paths`` has it (by the share of its length),
    else on the straight line between the two vertices.
    """
    out = []
    for _, own in visits.sort_values("time").groupby("agent"):
        times, verts = own["time"].to_numpy(), own["vertex"].to_numpy(dtype=int)
        k = int(np.searchsorted(times, t + 1e-9, side="right")) - 1
        if k < 0:
            out.append(positions[verts[0]])
        elif k + 1 >= len(times) or times[k + 1] <= times[k]:
            out.append(positions[verts[k]])
        else:
            w = (t - times[k]) / (times[k + 1] - times[k])
            path = (paths or {}).get((int(verts[k]), int(verts[k + 1])))
            if path is not None:
                out.append(_part(path, w, w)[0])
            else:
                out.append((1 - w) * positions[verts[k]] + w * positions[verts[k + 1]])
    return np.array(out).reshape(-1, 2)


def _draw(
    ax: Any, m: RunMap, values: NDArray[np.float64], scale: float, agents: NDArray[np.float64] | None
) -> Any:
    from matplotlib.collections import LineCollection
    from matplotlib.colors import LinearSegmentedColormap

    cmap = LinearSegmentedColormap.from_list("idleness", COLOURS)
    if m.roads:
        ax.add_collection(LineCollection(m.roads, colors="0.75", linewidths=0.8, zorder=1))
    p = m.positions
    lines = list(m.paths) if m.paths else [(p[u], p[v]) for u, v in m.edges]  # along the roads, if any
    ax.add_collection(LineCollection(lines, colors="#4a6fa5", linewidths=1.0 if m.paths else 0.8,
                                     alpha=0.6, zorder=2))  # fmt: skip
    extent = float(np.ptp(p, axis=0).max()) or 1.0
    size = min(max(3000.0 / max(len(p), 1), 18.0), 90.0)  # many vertices: smaller dots
    dots = ax.scatter(p[:, 0], p[:, 1], c=values, cmap=cmap, vmin=0.0, vmax=scale, s=size, edgecolors="k",
                      linewidths=0.5, zorder=3)  # fmt: skip
    font = 6 if len(p) <= 40 else 4.5
    for (x, y), label in zip(p, m.labels, strict=True):
        ax.annotate(label, (x, y), xytext=(3, 3), textcoords="offset points", fontsize=font, zorder=4)
    if agents is not None and len(agents):
        ax.scatter(agents[:, 0], agents[:, 1], marker="^", s=70, c=[f"C{i % 10}" for i in range(len(agents))],
                   edgecolors="k", linewidths=0.6, zorder=5)  # fmt: skip
        for i, (x, y) in enumerate(agents):
            ax.annotate(
                str(i), (x, y), xytext=(-8, -10), textcoords="offset points", fontsize=7, weight="bold"
            )
    margin = 0.06 * extent
    ax.set_xlim(p[:, 0].min() - margin, p[:, 0].max() + margin)
    ax.set_ylim(p[:, 1].min() - margin, p[:, 1].max() + margin)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return dots


def plot_run_map(m: RunMap, output: Path, times: Sequence[float] = (), scale: float | None = None) -> Path:
    """One panel per time in ``times`` (idleness and agents then), or mean and max idleness over the run."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    monitor = _monitor(m.visits, len(m.positions))
    panels: list[tuple[NDArray[np.float64], str, NDArray[np.float64] | None]]
    if times:
        along = m.by_edge
        panels = [(monitor.idleness_at(t), f"t = {t:g} s", agent_positions(m.visits, m.positions, t, along))
                  for t in times]  # fmt: skip
    else:
        mean, worst = monitor.per_vertex(m.duration)
        panels = [
            (mean, "time-mean idleness over the run", None),
            (worst, "longest idleness (max gap)", None),
        ]
    # panels at times share one scale; the mean and the worst idleness differ in kind: one scale each
    shared = bool(times)
    top = max(float(max(v.max() for v, _, _ in panels)), 1.0)
    span = np.ptp(m.positions, axis=0)
    wide = span[0] > 1.6 * max(span[1], 1e-9)  # a wide map: panels one under the other
    k = len(panels)
    shape, size = ((k, 1), (9.0, 3.6 * k + 0.6)) if wide else ((1, k), (5.6 * k + 0.8, 5.2))
    fig, grid = plt.subplots(*shape, figsize=size, dpi=120, squeeze=False)
    axes = grid.reshape(1, -1)
    dots = None
    for ax, (values, title, agents) in zip(axes[0], panels, strict=True):
        vmax = scale if scale is not None else top if shared else max(float(values.max()), 1.0)
        dots = _draw(ax, m, values, vmax, agents)
        ax.set_title(f"{title}: mean {values.mean():.1f} s", fontsize=9)
        if not shared:
            fig.colorbar(dots, ax=ax, shrink=0.75, label="idleness (s)")
    fig.suptitle(m.name, fontsize=10)
    if shared and dots is not None:
        fig.colorbar(dots, ax=axes[0].tolist(), shrink=0.8, label="idleness (s)")
    with atomic_path(output) as tmp:
        fig.savefig(tmp, format="png", bbox_inches="tight")
    plt.close(fig)
    return output


def animate_run_map(m: RunMap, output: Path, frames: int = 40, scale: float | None = None) -> Path:
    """An animation of idleness and agents over the run: GIF (pillow), or MP4 if ``output`` ends so (ffmpeg).

    Raises:
        RuntimeError: If matplotlib has no writer for the format.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import animation

    mp4 = output.suffix.lower() == ".mp4"
    writer_name = "ffmpeg" if mp4 else "pillow"
    if not animation.writers.is_available(writer_name):
        raise RuntimeError(
            f"no {writer_name} writer for {output.name}: install {'ffmpeg' if mp4 else 'pillow'}"
        )
    monitor = _monitor(m.visits, len(m.positions))
    times = np.linspace(0.0, m.duration, max(frames, 2))
    top = scale if scale is not None else max(float(monitor.per_vertex(m.duration)[1].max()), 1.0)
    fig, ax = plt.subplots(figsize=(6.4, 5.6), dpi=100)

    def frame(i: int) -> list[Any]:
        ax.clear()
        t = float(times[i])
        values = monitor.idleness_at(t)
        _draw(ax, m, values, top, agent_positions(m.visits, m.positions, t, m.by_edge))
        ax.set_title(
            f"{m.name}\nt = {t:.0f} s   mean idleness {values.mean():.1f} s (red = {top:.0f} s)", fontsize=9
        )
        return []

    anim = animation.FuncAnimation(fig, frame, frames=len(times), blit=False)
    output.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=output.parent, prefix=f".{output.name}.") as tmp:
        staged = Path(tmp) / output.name  # the writer picks the format from the name
        anim.save(str(staged), writer=animation.writers[writer_name](fps=8))
        os.replace(staged, output)
    plt.close(fig)
    return output


def run_net(run_dir: Path) -> Path | None:
    """The SUMO network a run drove on, from its ``manifest.json``, if that file still exists."""
    import json

    manifest = run_dir / "manifest.json"
    if not manifest.is_file():
        return None
    command = json.loads(manifest.read_text(encoding="utf-8")).get("sumo_command", [])
    for flag, value in zip(command, command[1:], strict=False):
        if flag in ("-n", "--net-file") and Path(value).is_file():
            return Path(value)
    return None


def load_run_map(run_dir: Path, net_file: Path | None = None) -> RunMap:
    """A :class:`RunMap` of a run's results folder (roads from ``net_file`` or the run's own network).

    Raises:
        InputError: If the folder is not a finished run's.
    """
    from patrol_sumo.errors import InputError, Problem
    from patrol_sumo.scenario.config import load_run_scenario

    sc = load_run_scenario(run_dir)
    visits_file = run_dir / "visits.parquet"
    if not visits_file.is_file():
        raise InputError([Problem(str(run_dir), "", "expected a finished run holding visits.parquet")])
    visits = pd.read_parquet(visits_file)
    loaded = sc.patrol_graph()
    graph = loaded.graph
    net = net_file or run_net(run_dir)
    agents = int(visits["agent"].nunique()) if len(visits) else 0
    paths: tuple[NDArray[np.float64], ...] = ()
    roads: tuple[NDArray[np.float64], ...] = ()
    if net is not None:
        from patrol_sumo.graph.road_model import read_road_model

        model = read_road_model(net)
        roads = road_shapes(model)
        road = loaded.road
        if road is not None and all(r in model.index for route in road.routes.values() for r in route):
            paths = patrol_paths(road, model)
    return RunMap(
        name=f"{sc.name}: {sc.strategy.name}/{sc.belief.name}, {agents} agents, {sc.duration:g} s",
        positions=graph.positions,
        labels=tuple(graph.label(v) for v in graph.vertices),
        edges=graph.edges,
        visits=visits,
        duration=sc.duration,
        roads=roads,
        paths=paths,
    )
