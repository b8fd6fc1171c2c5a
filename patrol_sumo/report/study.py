"""The study report: the paper's tables from a sweep's dataset, tests on matched runs, figures.

Ratios are formed per matched run (same map, strategy, team size, start set, profile instance and
noise, differing only in the factor compared) and then averaged with the arithmetic mean.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from patrol_sumo.atomic import atomic_path, write_text_atomic
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.report import paper_values as paper

log = logging.getLogger("patrol_sumo.report")

METHODS = ("simple", "decay", "omniscient")
#: What identifies a matched scenario besides the factor being compared.
MATCH = ["map", "strategy", "agents", "starts", "duration"]


def load_runs(results: Path) -> pd.DataFrame:
    """The finished runs of a sweep (``runs.parquet``).

    Raises:
        InputError: If there is no dataset or no finished run.
    """
    file = results / "runs.parquet"
    if not file.is_file():
        raise InputError(
            [Problem(str(results), "", "expected a sweep's results folder holding runs.parquet")]
        )
    df = pd.read_parquet(file)
    ok = df[df["status"] == "ok"].copy()
    if ok.empty:
        raise InputError([Problem(str(file), "status", "no finished runs to report on")])
    for col, default in (("dynamics", "none"), ("prior_noise", 0.0)):
        if col not in ok:
            ok[col] = default
        ok[col] = ok[col].fillna(default)
    ok["profile_digest"] = ok.get("profile_digest", pd.Series(index=ok.index, dtype=object)).fillna("-")
    return ok


def relative_to_lazy(df: pd.DataFrame) -> pd.DataFrame:
    """Per matched run under a dynamics profile: each method's mean idleness over lazy's."""
    base = df[(df["prior_noise"] == 0)]
    keys = [*MATCH, "dynamics", "profile_digest"]
    lazy = base[base["belief"] == "lazy"].set_index(keys)["mean_idleness"]
    out = base[base["belief"].isin(METHODS)].join(lazy.rename("lazy_idleness"), on=keys, how="inner")
    out["ratio"] = out["mean_idleness"] / out["lazy_idleness"]
    return out


def relative_to_no_dynamics(df: pd.DataFrame) -> pd.DataFrame:
    """Per matched lazy run: mean idleness under a profile over the same run with no dynamics."""
    lazy = df[(df["belief"] == "lazy") & (df["prior_noise"] == 0)]
    none = lazy[lazy["dynamics"] == "none"].set_index(MATCH)["mean_idleness"]
    out = lazy[lazy["dynamics"] != "none"].join(none.rename("none_idleness"), on=MATCH, how="inner")
    out["ratio"] = out["mean_idleness"] / out["none_idleness"]
    return out


def relative_to_no_noise(df: pd.DataFrame) -> pd.DataFrame:
    """Per matched lazy run with no dynamics: mean idleness with prior noise σ over σ = 0."""
    lazy = df[(df["belief"] == "lazy") & (df["dynamics"] == "none")]
    clean = lazy[lazy["prior_noise"] == 0].set_index(MATCH)["mean_idleness"]
    out = lazy[lazy["prior_noise"] > 0].join(clean.rename("clean_idleness"), on=MATCH, how="inner")
    out["ratio"] = out["mean_idleness"] / out["clean_idleness"]
    return out


def _pivot(rel: pd.DataFrame, rows: str, cols: list[str]) -> pd.DataFrame:
    return rel.pivot_table(index=rows, columns=cols, values="ratio", aggfunc="mean")


def _cell(ours: float | None, theirs: float | None) -> str:
    if ours is None or not np.isfinite(ours):
        return "–"
    return f"{ours:.2f}" + (f" ({theirs:.2f})" if theirs is not None else "")


def _markdown_table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def _paper_index(strategy: str) -> int | None:
    return paper.STRATEGIES.index(strategy) if strategy in paper.STRATEGIES else None


def wilcoxon_tests(rel: pd.DataFrame) -> pd.DataFrame:
    """Signed-rank tests on matched runs: decay vs simple and each method vs lazy.

    Pairs are relative idlenesses (method / lazy) of the same matched run; against lazy that is
    the ratio against 1. The effect size is the matched-pairs rank-biserial correlation
    (positive: the first method has the lower idleness).
    """
    from scipy.stats import wilcoxon

    keys = [*MATCH, "dynamics", "profile_digest"]
    wide = rel.pivot_table(index=keys, columns="belief", values="ratio", aggfunc="first")
    tests = [("decay", "simple")] + [(m, "lazy") for m in METHODS]
    rows = []
    for a, b in tests:
        if a not in wide or (b != "lazy" and b not in wide):
            continue
        pair = wide[[a] + ([b] if b != "lazy" else [])].dropna()
        x = pair[a].to_numpy()
        y = pair[b].to_numpy() if b != "lazy" else np.ones(len(pair))
        d = x - y
        nz = d[d != 0]
        if len(nz) < 2:
            continue
        two = wilcoxon(x, y, alternative="two-sided")
        less = wilcoxon(x, y, alternative="less")
        ranks = pd.Series(np.abs(nz)).rank().to_numpy()
        effect = float((ranks[nz < 0].sum() - ranks[nz > 0].sum()) / ranks.sum())
        rows.append(
            {
                "comparison": f"{a} vs {b}",
                "pairs": len(pair),
                "mean_a": float(x.mean()),
                "mean_b": float(y.mean()),
                "a_lower_fraction": float((d < 0).mean()),
                "p_two_sided": float(two.pvalue),
                "p_one_sided_a_lower": float(less.pvalue),
                "rank_biserial": effect,
            }
        )
    return pd.DataFrame(rows)


def write_report(results: Path, output: Path | None = None) -> Path:
    """Write ``report.md`` with CSV tables and PNG figures for a sweep's results.

    Args:
        results: The sweep's results folder (``runs.parquet``, ``runs/``, ``manifest.json``).
        output: Where to write (default ``results/report``).

    Returns:
        The report folder.
    """
    df = load_runs(results)
    out = output or results / "report"
    (out / "tables").mkdir(parents=True, exist_ok=True)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    manifest = _read_json(results / "manifest.json")
    md: list[str] = [f"# Study report: {manifest.get('sweep', results.name)}", ""]
    md += _header(df, manifest)

    strategies = [s for s in ("sebs", "er", "mns") if s in set(df["strategy"])] or sorted(set(df["strategy"]))
    profiles = [p for p in ("blockages", "fast-walk", "smooth-walk") if p in set(df["dynamics"])]
    profiles += sorted(set(df["dynamics"]) - {"none", *profiles})

    # Table 1
    rel_none = relative_to_no_dynamics(df)
    if not rel_none.empty:
        t1 = _pivot(rel_none, "agents", ["dynamics", "strategy"])
        _save_csv(t1, out / "tables" / "relative_to_no_dynamics.csv")
        rows = []
        for n in t1.index:
            row = [str(n)]
            for p in profiles:
                for s in strategies:
                    k = _paper_index(s)
                    theirs = (
                        paper.REAL_RELATIVE_TO_NO_DYNAMICS.get(int(n))
                        if p in paper.CITY_PROFILES
                        else paper.RELATIVE_TO_NO_DYNAMICS.get(p, {}).get(int(n))
                    )
                    row.append(_cell(_get(t1, n, (p, s)), theirs[k] if theirs and k is not None else None))
            rows.append(row)
        md += [
            "## Lazy baseline: idleness relative to no dynamics (paper Table 1; Table 5 for city profiles)",
            "",
            "Mean over maps and start sets of (mean idleness under the profile) / (same run, no dynamics).",
            "",
            _markdown_table(["n", *[f"{p} {s.upper()}" for p in profiles for s in strategies]], rows),
            "",
        ]

    rel = relative_to_lazy(df)
    dyn = rel[rel["dynamics"] != "none"]
    if not dyn.empty:
        t2 = _pivot(dyn, "dynamics", ["belief", "strategy"])
        _save_csv(t2, out / "tables" / "relative_to_lazy_by_profile.csv")
        rows = []
        for p in profiles:
            row = [p]
            for m in METHODS:
                for s in strategies:
                    k = _paper_index(s)
                    theirs = paper.BY_PROFILE.get(m, {}).get(p)
                    row.append(_cell(_get(t2, p, (m, s)), theirs[k] if theirs and k is not None else None))
            rows.append(row)
        md += [
            "## Idleness relative to lazy by profile (paper Table 2)",
            "",
            "Mean over maps, team sizes and start sets of (method) / (lazy, same run); paper in brackets.",
            "",
            _markdown_table(["profile", *[f"{m} {s.upper()}" for m in METHODS for s in strategies]], rows),
            "",
        ]
        city = set(profiles) <= set(paper.CITY_PROFILES)
        t3 = _pivot(dyn, "agents", ["belief", "strategy"])
        _save_csv(t3, out / "tables" / "relative_to_lazy_by_team_size.csv")
        rows = []
        for n in t3.index:
            row = [str(n)]
            for m in METHODS:
                for s in strategies:
                    k = _paper_index(s)
                    table = paper.REAL_BY_TEAM_SIZE if city else paper.BY_TEAM_SIZE
                    theirs = table.get(m, {}).get(int(n))
                    row.append(_cell(_get(t3, n, (m, s)), theirs[k] if theirs and k is not None else None))
            rows.append(row)
        md += [
            "## Idleness relative to lazy by team size (paper Table 6)"
            if city
            else "## Idleness relative to lazy by team size (paper Table 3)",
            "",
            "Mean over maps, profiles and start sets.",
            "",
            _markdown_table(["n", *[f"{m} {s.upper()}" for m in METHODS for s in strategies]], rows),
            "",
        ]
        grand = dyn.groupby("belief")["ratio"].mean()
        if city:  # the paper gives no grand means for its real-world scenario: average its Table 6
            paper_grand = {m: float(np.mean(list(paper.REAL_BY_TEAM_SIZE[m].values()))) for m in METHODS}
        else:
            paper_grand = dict(paper.GRAND_MEANS)
        by_map = dyn.pivot_table(index="map", columns="belief", values="ratio", aggfunc="mean")
        _save_csv(grand.to_frame("relative_to_lazy"), out / "tables" / "grand_means.csv")
        md += [
            "## Grand means relative to lazy",
            "",
            "Over every profile, strategy, team size, map and start set"
            + (" (paper: the mean of its Table 6)." if city else "."),
            "",
            _markdown_table(
                ["method", "ours", "paper", *[f"ours, {m}" for m in by_map.index]],
                [
                    [m, f"{grand.get(m, np.nan):.3f}", f"{paper_grand[m]:.3f}"]
                    + [f"{by_map.loc[x, m]:.3f}" if m in by_map else "–" for x in by_map.index]
                    for m in METHODS
                    if m in grand
                ],
            ),
            "",
        ]
        tests = wilcoxon_tests(dyn)
        _save_csv(tests, out / "tables" / "wilcoxon.csv", index=False)
        if not tests.empty:
            md += [
                "## Wilcoxon signed-rank tests on matched runs",
                "",
                "Pairs: relative idleness (method / lazy) of the same matched run, all profiles; against "
                "lazy the ratio is tested against 1. One-sided: the first method lower. Effect: "
                "matched-pairs rank-biserial correlation (positive = first lower). "
                + (
                    "The paper reports no test for its real-world scenario."
                    if city
                    else f"Paper: decay vs simple p = {paper.WILCOXON_DECAY_VS_SIMPLE_P}."
                ),
                "",
                _markdown_table(
                    [
                        "comparison",
                        "pairs",
                        "mean A",
                        "mean B",
                        "A lower",
                        "p two-sided",
                        "p one-sided",
                        "effect",
                    ],
                    [
                        [
                            r.comparison,
                            str(r.pairs),
                            f"{r.mean_a:.3f}",
                            f"{r.mean_b:.3f}",
                            f"{100 * r.a_lower_fraction:.0f}%",
                            f"{r.p_two_sided:.3g}",
                            f"{r.p_one_sided_a_lower:.3g}",
                            f"{r.rank_biserial:+.3f}",
                        ]
                        for r in tests.itertuples()
                    ],
                ),
                "",
            ]
    nodyn = rel[rel["dynamics"] == "none"]
    if not nodyn.empty:
        t0 = _pivot(nodyn, "belief", ["strategy"])
        _save_csv(t0, out / "tables" / "relative_to_lazy_no_dynamics.csv")
        md += [
            "## Methods with no dynamics (relative to lazy)",
            "",
            _markdown_table(
                ["method", *[s.upper() for s in strategies]],
                [[m, *[_cell(_get(t0, m, s), None) for s in strategies]] for m in METHODS if m in t0.index],
            ),
            "",
        ]
    rel_noise = relative_to_no_noise(df)
    if not rel_noise.empty:
        t4 = _pivot(rel_noise, "prior_noise", ["strategy"])
        _save_csv(t4, out / "tables" / "noise.csv")
        rows = []
        for sigma in t4.index:
            theirs = paper.NOISE.get(round(float(sigma), 2))
            rows.append(
                [f"{sigma:g}"]
                + [
                    _cell(
                        _get(t4, sigma, s),
                        theirs[k] if theirs and (k := _paper_index(s)) is not None else None,
                    )
                    for s in strategies
                ]
            )
        md += [
            "## Noisy prior: idleness relative to no noise (paper Table 4)",
            "",
            "Lazy, no dynamics; mean over maps, team sizes and start sets.",
            "",
            _markdown_table(["σ", *[s.upper() for s in strategies]], rows),
            "",
        ]
    if not dyn.empty:
        md += _profile_statistics(df, results, profiles)
        md += _figures(dyn, df, results, out, profiles)
    write_text_atomic(out / "report.md", "\n".join(md) + "\n")
    return out


def _get(t: pd.DataFrame, row: Any, col: Any) -> float | None:
    try:
        v = t.loc[row, col]
    except KeyError:
        return None
    return float(v)


def _save_csv(t: pd.DataFrame, path: Path, index: bool = True) -> None:
    with atomic_path(path) as tmp:
        t.to_csv(tmp, index=index)


def _read_json(path: Path) -> dict[str, Any]:
    if not path.exists():
        return {}
    doc: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    return doc


def _header(df: pd.DataFrame, manifest: dict[str, Any]) -> list[str]:
    wall = manifest.get("wall_time_s")
    lines = [
        f"- runs: {len(df)} finished"
        + (
            f" of {manifest['runs']} ({manifest.get('failed', 0)} failed in the last invocation)"
            if "runs" in manifest
            else ""
        ),
        f"- command: `{manifest.get('command', 'patrol-sumo sweep ...')}`",
        f"- SUMO {manifest.get('sumo_version', '?')}, patrol-sumo {manifest.get('package_version', '?')}, "
        f"Python {manifest.get('python_version', '?')}, git {manifest.get('git_commit', '?')}",
    ]
    if wall is not None:
        lines.append(
            f"- wall time of the last invocation: {wall / 60:.1f} min with {manifest.get('jobs', '?')} jobs; "
            f"summed run wall time {df['wall_time_s'].sum() / 60:.1f} min, "
            f"{df['wall_time_s'].mean():.2f} s per run on average"
        )
    lines += [
        "- maps: "
        + ", ".join(sorted(set(df["map"])))
        + "; strategies: "
        + ", ".join(sorted(set(df["strategy"]))),
        "- ratios are formed per matched run (same map, strategy, team size, start set, profile instance), "
        "then averaged (arithmetic mean); paper values in brackets where the paper has one",
        "",
    ]
    return lines


def _profile_statistics(df: pd.DataFrame, results: Path, profiles: list[str]) -> list[str]:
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
        _markdown_table(["map", "profile", "E[1/s]", "mean inter-edge correlation", "digest"], rows),
        "",
    ]


def _figures(dyn: pd.DataFrame, df: pd.DataFrame, results: Path, out: Path, profiles: list[str]) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    md = ["## Figures", ""]
    # relative idleness per method, one panel per profile
    fig, axes = plt.subplots(
        1, len(profiles), figsize=(4 * len(profiles), 3.8), dpi=110, squeeze=False, sharey=True
    )
    for ax, p in zip(axes[0], profiles, strict=True):
        data = [dyn[(dyn["dynamics"] == p) & (dyn["belief"] == m)]["ratio"].to_numpy() for m in METHODS]
        ax.boxplot(data, showfliers=False)
        ax.set_xticks(range(1, len(METHODS) + 1), METHODS)
        ax.axhline(1.0, color="0.5", linewidth=0.8, linestyle="--")
        ax.set_title(p, fontsize=9)
        ax.grid(alpha=0.3, axis="y")
    axes[0, 0].set_ylabel("mean idleness / lazy (matched runs)")
    fig.tight_layout()
    with atomic_path(out / "figures" / "relative_idleness.png") as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    md += ["![relative idleness per method](figures/relative_idleness.png)", ""]

    # idleness over time for one matched scenario, every method
    # a representative matched scenario: SEBS with 4 agents where there is one
    pick = dyn.assign(_s=(dyn["strategy"] != "sebs").astype(int), _n=(dyn["agents"] - 4).abs()).sort_values(
        ["_s", "_n", "map", "starts"]
    )
    if not pick.empty:
        first = pick.iloc[0]
        same = df[
            (df["map"] == first["map"])
            & (df["strategy"] == first["strategy"])
            & (df["agents"] == first["agents"])
            & (df["starts"] == first["starts"])
            & (df["dynamics"] == (profiles[0] if profiles else first["dynamics"]))
            & (df["prior_noise"] == 0)
        ]
        fig, ax = plt.subplots(figsize=(9, 4), dpi=110)
        for row in same.sort_values("belief").itertuples():
            f = results / "runs" / str(row.scenario) / str(row.run_id) / "idleness.parquet"
            if f.exists():
                s = pd.read_parquet(f).groupby("time")["idleness"].mean()
                ax.plot(s.index, s.to_numpy(), linewidth=1.0, label=str(row.belief))
        ax.set_xlabel("simulation time (s)")
        ax.set_ylabel("mean idleness over vertices (s)")
        ax.set_title(
            f"{first['map']}, {first['strategy']}, n = {first['agents']}, starts {first['starts']}, "
            f"{profiles[0] if profiles else ''}",
            fontsize=9,
        )
        ax.grid(alpha=0.3)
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
        if rows.empty:
            continue
        row = rows.iloc[0]
        f = results / "runs" / str(row["scenario"]) / str(row["run_id"]) / "profile.parquet"
        if not f.exists():
            continue
        prof = SpeedProfile.load(f)
        edges = [prof.edges[i] for i in np.linspace(0, len(prof.edges) - 1, 3).round().astype(int)]
        name = f"profile_{p}.png"
        with atomic_path(out / "figures" / name) as tmp:
            plot_profile(prof, edges, tmp, title=f"{row['map']}: {p}")
        md += [f"![{p} profile](figures/{name})", ""]
    return md
