"""Plots of run results (matplotlib, no display needed)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd


def plot_idleness(idleness: pd.DataFrame, path: Path, title: str = "") -> None:
    """Idleness over time: every vertex faintly, the graph mean and maximum in bold.

    Args:
        idleness: Long table with columns time, vertex, idleness.
        path: PNG to write.
        title: Figure title.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    wide = idleness.pivot(index="time", columns="vertex", values="idleness")
    fig, ax = plt.subplots(figsize=(9, 4.5), dpi=120)
    ax.plot(wide.index, wide.to_numpy(), color="0.75", linewidth=0.5)
    ax.plot(wide.index, wide.mean(axis=1), color="tab:blue", linewidth=2, label="mean over vertices")
    ax.plot(wide.index, wide.max(axis=1), color="tab:red", linewidth=1.5, label="max over vertices")
    ax.set_xlabel("simulation time (s)")
    ax.set_ylabel("idleness (s)")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(path, format="png")
    plt.close(fig)


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_weights(weights: pd.DataFrame, path: Path, title: str = "") -> None:
    """True and believed travel time of each recorded edge over time, one panel per edge.

    Args:
        weights: Long table: time, agent, from_vertex, to_vertex, believed, true.
        path: PNG to write.
        title: Figure title.
    """
    plt = _pyplot()
    groups = list(weights.groupby(["from_vertex", "to_vertex"]))
    fig, axes = plt.subplots(len(groups), 1, figsize=(9, 2.2 * len(groups) + 0.6), dpi=120, squeeze=False)
    for ax, ((u, v), g) in zip(axes[:, 0], groups, strict=True):
        truth = g.drop_duplicates("time").sort_values("time")
        ax.step(truth["time"], truth["true"], where="post", color="black", linewidth=1.5, label="true")
        for agent, a in g.groupby("agent"):
            ax.step(a["time"], a["believed"], where="post", linewidth=0.8, alpha=0.8, label=f"agent {agent}")
        ax.set_ylabel(f"edge {u}→{v} (s)")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="upper right", fontsize=7, ncol=min(6, weights["agent"].nunique() + 1))
    axes[-1, 0].set_xlabel("simulation time (s)")
    fig.suptitle(title or "true and believed travel times", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, format="png")
    plt.close(fig)


def plot_profile(
    profile: Any, edges: list[tuple[int, int]], path: Path, title: str = "", horizon: float | None = None
) -> None:
    """Speed factor of some edges over time, one panel per edge (like the paper's profile figures).

    Args:
        profile: A :class:`~patrol_sumo.dynamics.SpeedProfile`.
        edges: The edges to draw.
        path: PNG to write.
        title: Figure title.
        horizon: Last time to draw (default: the last sample).
    """
    import numpy as np

    plt = _pyplot()
    end = float(horizon if horizon is not None else profile.times[-1])
    keep = profile.times <= end
    t = np.append(profile.times[keep], end)
    index = profile.index
    top = max(1.05, float(profile.factors.max()) * 1.05)
    fig, axes = plt.subplots(
        len(edges), 1, figsize=(9, 1.5 * len(edges) + 0.8), dpi=120, sharex=True, squeeze=False
    )
    for k, (ax, e) in enumerate(zip(axes[:, 0], edges, strict=True)):
        f = profile.factors[index[e], keep]
        f = np.append(f, f[-1])
        colour = f"C{k % 10}"
        if profile.interpolation == "hold":
            ax.step(t, f, where="post", color=colour, linewidth=0.9)
        else:
            ax.plot(t, f, color=colour, linewidth=0.9)
        ax.set_ylim(0, top)
        ax.set_ylabel(f"{e[0]}→{e[1]}", rotation=0, ha="right", va="center")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("simulation time (s)")
    fig.suptitle(f"{title} · speed factor per edge" if title else "speed factor per edge", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, format="png")
    plt.close(fig)


def plot_patrol_graph(graph: Any, path: Path, title: str = "") -> None:
    """The patrol graph over its vertices: labelled points and the edges between them.

    Args:
        graph: A :class:`~patrol_sumo.graph.PatrolGraph`.
        path: PNG to write.
        title: Figure title.
    """
    import numpy as np

    plt = _pyplot()
    pos = np.asarray(graph.positions)
    fig, ax = plt.subplots(figsize=(7.5, 6.5), dpi=120)
    for u, v in graph.undirected_edges():
        ax.plot(*pos[[u, v]].T, color="0.55", linewidth=1.0, zorder=1)
    ax.scatter(pos[:, 0], pos[:, 1], s=40, color="tab:red", zorder=2)
    for v in graph.vertices:
        ax.annotate(f"{v} {graph.label(v)}", pos[v], fontsize=7, xytext=(4, 3), textcoords="offset points")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(alpha=0.3)
    ax.set_title(title or graph.name, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, format="png")
    plt.close(fig)


def plot_travel_times(table: Any, edges: list[tuple[int, int]], path: Path, title: str = "") -> None:
    """Travel time of some edges over the day, relative to free flow, from a travel-time table.

    Args:
        table: A :class:`~patrol_sumo.travel.TravelTimeTable`.
        edges: The edges to draw.
        path: PNG to write.
        title: Figure title.
    """
    plt = _pyplot()
    df = table.frame
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), dpi=120, sharex=True)
    for u, v in edges:
        g = df[(df["origin"] == u) & (df["destination"] == v)].sort_values("time_s")
        hours = g["time_s"] / 3600
        ax1.step(hours, g["duration_s"], where="post", linewidth=0.9, label=f"{u}→{v}")
        ax2.step(hours, g["duration_s"] / g["static_duration_s"], where="post", linewidth=0.9)
    mean = (df["duration_s"] / df["static_duration_s"]).groupby(df["time_s"]).mean()
    ax2.plot(mean.index / 3600, mean.to_numpy(), color="black", linewidth=2, label="mean over edges")
    ax1.set_ylabel("travel time (s)")
    ax2.set_ylabel("× free flow")
    ax2.set_xlabel("time of day (h)")
    ax1.legend(fontsize=7, ncol=4)
    ax2.legend(fontsize=7)
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    label = " (SYNTHETIC)" if table.meta.get("synthetic") else ""
    fig.suptitle((title or "travel times over the day") + label, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, format="png")
    plt.close(fig)


def training_curve(curve: list[Any], path: Path, network: str = "") -> Path:
    """A training's fitness by candidate evaluations: the best so far, each generation's best and mean.

    Args:
        curve: :class:`~patrol_sumo.train.Generation` rows.
        path: PNG to write (atomically).
        network: The network's name, for the title.

    Returns:
        ``path``.
    """
    from patrol_sumo.atomic import atomic_path

    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 4), dpi=120)
    evals = [g.evaluations for g in curve]
    ax.plot(evals, [g.generation_mean for g in curve], color="0.6", linewidth=1, label="generation mean")
    ax.plot(
        evals,
        [g.generation_best for g in curve],
        "o",
        color="tab:blue",
        markersize=3,
        label="generation best",
    )
    ax.plot(evals, [g.best for g in curve], color="tab:red", linewidth=2, label="best so far")
    ax.axhline(1.0, color="black", linewidth=0.8, linestyle="--", label="starting weights")
    means, low = [g.generation_mean for g in curve], min((g.best for g in curve), default=1.0)
    top = max(1.05, min(max(means, default=1.0), 1.25))  # a few wild candidates must not flatten the rest
    ax.set_ylim(min(low, 1.0) - 0.02, top + 0.02)
    if max(means, default=1.0) > top:
        ax.text(0.01, 0.98, "generation means above the frame are cut", transform=ax.transAxes,
                fontsize=7, va="top", color="0.4")  # fmt: skip
    ax.set_xlabel("candidate evaluations")
    ax.set_ylabel("fitness: mean idleness / the starting weights'")
    ax.set_title(f"training {network.upper()} with CMA-ES", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    return path


def plot_diagnose(table: pd.DataFrame, path: Path, title: str = "", by: str = "belief") -> Path:
    """Predicted against measured gain over lazy: one point per configuration × layer, with both ranges.

    Args:
        table: :func:`patrol_sumo.diagnosis.compare.compare`'s rows (``gain``, ``low``, ``high``,
            ``predicted``, ``predicted_low``, ``predicted_high``, ``belief``).
        path: PNG to write.
        title: Figure title.
        by: The column whose values get a colour each.
    """
    import numpy as np

    from patrol_sumo.atomic import atomic_path

    plt = _pyplot()
    ok = table[np.isfinite(table["predicted"])]
    fig, ax = plt.subplots(figsize=(6.0, 5.4), dpi=120)
    colours = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")
    for (label, g), color in zip(ok.groupby(by), colours, strict=False):
        xerr = np.abs(np.vstack([g["predicted"] - g["predicted_low"], g["predicted_high"] - g["predicted"]]))
        yerr = np.abs(np.vstack([g["gain"] - g["low"], g["high"] - g["gain"]]))
        ax.errorbar(
            100 * g["predicted"], 100 * g["gain"], xerr=100 * xerr, yerr=np.nan_to_num(100 * yerr),
            fmt="o", color=color, ecolor=color, alpha=0.7, elinewidth=0.4, markersize=4, label=str(label),
        )  # fmt: skip
    values = np.concatenate([100 * ok["predicted"].to_numpy(), 100 * ok["gain"].to_numpy()])
    lo, hi = (float(np.nanmin(values)), float(np.nanmax(values))) if len(values) else (-1.0, 1.0)
    pad = 0.1 * (hi - lo or 1.0)
    ax.plot([lo - pad, hi + pad], [lo - pad, hi + pad], color="0.5", linewidth=0.8, linestyle="--")
    ax.axhline(0, color="0.8", linewidth=0.6)
    ax.axvline(0, color="0.8", linewidth=0.6)
    ax.set_xlabel("predicted gain over lazy (%)")
    ax.set_ylabel("measured gain over lazy (%, 95 % CI)")
    ax.set_title(title or "diagnose: predicted against measured", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    return path
