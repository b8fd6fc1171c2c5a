"""Plots of run results (matplotlib, no display needed)."""

from __future__ import annotations

from pathlib import Path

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
    fig.savefig(path)
    plt.close(fig)
