"""The study report's figures and profile statistics (matplotlib, headless)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from patrol_sumo.atomic import atomic_path
from patrol_sumo.report import paper_values as paper
from patrol_sumo.report.tables import ALL_METHODS, markdown_table


def profile_statistics(df: pd.DataFrame, results: Path, profiles: list[str]) -> list[str]:
    """E[1/s] and the mean inter-edge correlation of each profile instance the study used."""
    from patrol_sumo.dynamics import SpeedProfile
    from patrol_sumo.travel.table import mean_pairwise_correlation

    rows = []
    for (m, p), g in df[df["dynamics"].isin(profiles)].groupby(["map", "dynamics"]):
        row = g.iloc[0]
        f = results / "runs" / str(row["scenario"]) / str(row["run_id"]) / "profile.parquet"
        if not f.exists():
            continue
        prof = SpeedProfile.load(f)
        corr = mean_pairwise_correlation(1.0 / prof.factors)  # travel time ∝ 1 / factor
        rows.append([str(m), str(p), f"{prof.inverse_mean():.3f}", f"{corr:.3f}", prof.digest()])
    if not rows:
        return []
    note = (
        f" The paper's real-world profile: {paper.REAL_CORRELATION}."
        if set(profiles) & set(paper.CITY_PROFILES)
        else ""
    )
    return [
        "## Profiles used",
        "",
        "Mean slow-down E[1/s] over edges and time, and the mean Pearson correlation between the edges' "
        f"travel-time series.{note}",
        "",
        markdown_table(["map", "profile", "E[1/s]", "mean inter-edge correlation", "digest"], rows),
        "",
    ]


def figures(dyn: pd.DataFrame, df: pd.DataFrame, results: Path, out: Path, profiles: list[str]) -> list[str]:
    """Write the report's figures under ``out/figures/``; return the Markdown that shows them."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    md = ["## Figures", ""]
    # relative idleness per method, one panel per profile
    fig, axes = plt.subplots(
        1, len(profiles), figsize=(4.5 * len(profiles), 4.0), dpi=110, squeeze=False, sharey=True
    )
    methods = [m for m in ALL_METHODS if m in set(dyn["belief"])]
    for ax, p in zip(axes[0], profiles, strict=True):
        data = [dyn[(dyn["dynamics"] == p) & (dyn["belief"] == m)]["ratio"].to_numpy() for m in methods]
        ax.boxplot(data, showfliers=False)
        ax.set_xticks(range(1, len(methods) + 1), methods, rotation=30 if len(methods) > 3 else 0, fontsize=8)
        ax.axhline(1.0, color="0.5", linewidth=0.8, linestyle="--")
        ax.set_title(p, fontsize=9)
        ax.grid(alpha=0.3, axis="y")
    axes[0, 0].set_ylabel("mean idleness / lazy (matched runs)")
    fig.tight_layout()
    with atomic_path(out / "figures" / "relative_idleness.png") as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    md += ["![relative idleness per method](figures/relative_idleness.png)", ""]

    # idleness over time for one matched scenario, every method: mean and band over its start sets
    pick = _representative(dyn, "map", "starts")
    curves: dict[str, pd.DataFrame] = {}
    if not pick.empty:
        first = pick.iloc[0]
        profile = profiles[0] if profiles else first["dynamics"]
        same = matched_runs(df, first, profile)
        for belief, runs in same.groupby("belief", sort=True):
            files = [
                results / "runs" / str(r.scenario) / str(r.run_id) / "idleness.parquet"
                for r in runs.itertuples()
            ]
            if not all(f.exists() for f in files):  # every run of every method, or the picture misleads
                curves.clear()
                break
            series = [pd.read_parquet(f).groupby("time")["idleness"].mean() for f in files]
            curves[str(belief)] = pd.concat(series, axis=1)
    if not curves:
        md += [f"Idleness over time not drawn: the runs' folders are not in {results / 'runs'} "
               "(rerun the sweep: it resumes and writes them).", ""]  # fmt: skip
    else:
        fig, ax = plt.subplots(figsize=(9, 4), dpi=110)
        sets = 0
        for belief, wide in curves.items():
            mean = wide.mean(axis=1)
            half = 1.96 * wide.std(axis=1, ddof=1) / np.sqrt(wide.shape[1]) if wide.shape[1] > 1 else 0 * mean
            line = ax.plot(mean.index, mean.to_numpy(), linewidth=1.0, label=belief)
            ax.fill_between(mean.index, (mean - half).to_numpy(), (mean + half).to_numpy(),
                            color=line[0].get_color(), alpha=0.15, linewidth=0)  # fmt: skip
            sets = max(sets, wide.shape[1])
        ax.set_xlabel("time since the run's begin (s)")
        ax.set_ylabel("mean idleness over vertices (s)")
        ax.set_title(
            f"{first['map']}, {first['strategy']}, n = {first['agents']}, {profile}: "
            f"mean over {sets} start sets, band: 95 % CI",
            fontsize=9,
        )
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend()
        fig.tight_layout()
        with atomic_path(out / "figures" / "idleness_over_time.png") as tmp:
            fig.savefig(tmp, format="png")
        plt.close(fig)
        md += ["![idleness over time](figures/idleness_over_time.png)", ""]

    # example profiles: the instance each profile used on the first map
    from patrol_sumo.dynamics import SpeedProfile
    from patrol_sumo.report.plots import plot_profile

    for p in profiles:
        rows = df[(df["dynamics"] == p)].sort_values(["map", "run_id"])
        rows = rows[rows["map"] == rows["map"].iloc[0]] if not rows.empty else rows
        # the first map's runs of a profile share its instance (where the seed does): any run held
        first_instance = rows.iloc[0].get("profile_digest") if not rows.empty else None
        found = [
            (row, f)
            for _, row in rows.iterrows()
            if row.get("profile_digest") == first_instance
            and (f := results / "runs" / f"{row['scenario']}/{row['run_id']}/profile.parquet").exists()
        ][:1]
        if not found:
            continue
        row, f = found[0]
        prof = SpeedProfile.load(f)
        edges = [prof.edges[i] for i in np.linspace(0, len(prof.edges) - 1, 3).round().astype(int)]
        name = f"profile_{p}.png"
        with atomic_path(out / "figures" / name) as tmp:
            plot_profile(prof, edges, tmp, title=f"{row['map']}: {p}")
        md += [f"![{p} profile](figures/{name})", ""]
    return md


def _representative(rows: pd.DataFrame, *then: str) -> pd.DataFrame:
    """``rows`` with the representative ones first: SEBS, then team sizes nearest 4, then ``then``."""
    order = rows.assign(_s=(rows["strategy"] != "sebs").astype(int), _n=(rows["agents"] - 4).abs())
    return order.sort_values(["_s", "_n", *then])


def run_maps(df: pd.DataFrame, results: Path, out: Path, why: list[str] | None = None) -> list[str]:
    """One map per map of the study: a run's vertices by mean and worst idleness on the road network.

    Args:
        df: The dataset.
        results: The sweep's results folder.
        out: The report's folder.
        why: Collects why a map could not be drawn (a run's inputs moved, its plug-in missing).
    """
    from patrol_sumo.errors import InputError
    from patrol_sumo.report.maps import load_run_map, plot_run_map

    md: list[str] = []
    for name, rows in df.groupby("map"):
        lazy_first = rows.assign(_lazy=(rows["belief"] != "lazy").astype(int))
        for row in _representative(lazy_first, "_lazy", "run_id").itertuples():
            folder = results / "runs" / str(row.scenario) / str(row.run_id)
            if not (folder / "visits.parquet").exists():
                continue
            try:
                m = load_run_map(folder)
            except InputError as exc:  # the run's inputs moved, or its plug-in is not here: no map
                if why is not None:
                    why.append(f"map of {name}: {exc.problems[0]}")
                break
            file = f"map_{name}.png"
            plot_run_map(m, out / "figures" / file)
            title = m.name if m.name.startswith(f"{name}:") else f"{name}: {m.name}"  # not "grid: grid: …"
            md += [f"![map of {title}](figures/{file})", ""]
            break
    return ["## Maps", "", *md] if md else []


def matched_runs(df: pd.DataFrame, first: pd.Series, profile: str) -> pd.DataFrame:
    """The runs matched to ``first`` but for their start set and method (map, strategy, team, ``profile``).

    No prior noise; with several instances of the profile (a robustness part), the instance with
    the most methods, so that every method's runs share it.
    """
    same = df[
        (df["map"] == first["map"])
        & (df["strategy"] == first["strategy"])
        & (df["agents"] == first["agents"])
        & (df["dynamics"] == profile)
        & (df["prior_noise"] == 0)
    ]
    if "profile_digest" in same and same["profile_digest"].nunique() > 1:
        digest = same.groupby("profile_digest", sort=False)["belief"].nunique().idxmax()
        same = same[same["profile_digest"] == digest]
    return same.drop_duplicates(["belief", "starts"])
