"""The report of any sweep: every factor it varies, each level against a baseline, with their spread.

Whatever a sweep varies (strategies and beliefs of its own or plug-ins, team sizes, dynamics,
networks), this part of the report gives, from the dataset alone, the mean and 95 % confidence
interval of the main metrics by each factor and by all of them together; a paired comparison of
every level against a baseline level (the ``[report] baseline`` of ``sweep.toml``, or the factor's
first level) over runs equal in every other factor (Wilcoxon signed-rank); and the figures that
show both: box plots of the paired ratios, and idleness over time as a mean with its band over
the replications (start sets, seeds).
"""

from __future__ import annotations

import itertools
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from patrol_sumo.atomic import atomic_path
from patrol_sumo.report.tables import markdown_table

#: What a report tabulates unless ``[report] metrics`` says otherwise (those a dataset has).
METRICS = (
    "mean_idleness",
    "max_idleness",
    "worst_vertex_interval",
    "mean_trip_time",
    "traffic_mean_travel_time",
)
#: Factors that replicate a run (what a comparison pairs over) rather than change what is compared.
REPLICATIONS = ("start_set", "seed")
#: Columns that, in a dataset whose manifest does not list its factors (older sweeps), may be factors.
CANDIDATES = ("scenario", "strategy", "belief", "dynamics", "dynamics_seed", "agents", "prior_noise",
              "start_set", "seed")  # fmt: skip
#: At most this many runs' idleness series are read per level for a figure (evenly spread).
SERIES_PER_LEVEL = 60


@dataclass(frozen=True)
class Factor:
    """A factor as the report sees it.

    Attributes:
        key: Its ``sweep.toml`` key (``belief.name``, ``dynamics``), or its column.
        columns: Its dataset columns (a table-valued factor has several).
        levels: Its levels in the sweep's order, each a tuple of its columns' values.
        baseline: The level every other is compared with.
    """

    key: str
    columns: tuple[str, ...]
    levels: tuple[tuple[Any, ...], ...]
    baseline: tuple[Any, ...] = ()

    @property
    def name(self) -> str:
        """The factor's label in tables (its first column: ``belief``, ``agents``)."""
        return self.columns[0]

    def label(self, level: tuple[Any, ...]) -> str:
        """``"blockages (seed 1)"`` for a table factor's level, the value for the rest."""
        shown = [_show(v) for v in level]
        pairs = zip(self.columns[1:], shown[1:], strict=True)
        rest = [f"{c.split('_', 1)[-1]} {v}" for c, v in pairs if v != "–"]
        return f"{shown[0]} ({', '.join(rest)})" if rest else shown[0]


@dataclass
class Settings:
    """What the report compares: ``[report]`` of the sweep, as its manifest keeps it.

    Attributes:
        baseline: Factor key (or column) -> the baseline level's value.
        metrics: The metrics to tabulate.
        factors: The sweep's factors from its manifest (key -> columns and levels), if it lists them.
        within: ``[report] within``: groups of factors (keys) within each of whose level
            combinations every other factor's levels are compared with its baseline again.
    """

    baseline: dict[str, Any] = field(default_factory=dict)
    metrics: tuple[str, ...] = METRICS
    factors: dict[str, Any] = field(default_factory=dict)
    within: tuple[tuple[str, ...], ...] = ()

    @classmethod
    def of(cls, manifest: dict[str, Any]) -> Settings:
        """The settings a sweep's manifest holds (defaults for an older one)."""
        report = manifest.get("report") or {}
        within = tuple(
            (entry,) if isinstance(entry, str) else tuple(entry) for entry in report.get("within", [])
        )
        return cls(
            dict(report.get("baseline", {})),
            tuple(report.get("metrics") or METRICS),
            dict(manifest.get("factors") or {}),
            within,
        )


def _show(value: Any) -> str:
    if value is None or (isinstance(value, float) and np.isnan(value)):
        return "–"
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def _key(value: Any) -> Any:
    """A cell as a comparable key (NaN and None alike)."""
    if value is None or (isinstance(value, float) and np.isnan(value)):
        return None
    if isinstance(value, np.generic):
        return value.item()
    return value


def factors_of(df: pd.DataFrame, settings: Settings) -> tuple[list[Factor], list[Factor]]:
    """The factors the dataset varies, and the replications among them (start sets, seeds)."""
    found: list[Factor] = []
    if settings.factors:
        for key, entry in settings.factors.items():
            named = list(entry.get("columns", [key]))
            keep = [i for i, c in enumerate(named) if c in df.columns]
            levels = [[lv[i] for i in keep] if isinstance(lv, list) else lv for lv in entry.get("levels", [])]
            if keep:
                cols = tuple(named[i] for i in keep)
                found.append(_factor(df, key, cols, levels, settings.baseline))
    else:  # an older sweep: the columns that vary, a table factor's columns together
        present = [c for c in CANDIDATES if c in df.columns]
        grouped = [("dynamics", ("dynamics", *[c for c in present if c.startswith("dynamics_")]))]
        grouped += [(c, (c,)) for c in present if not c.startswith("dynamics")]
        found = [_factor(df, k, tuple(c for c in cs if c in df.columns), [], settings.baseline)
                 for k, cs in grouped if any(c in df.columns for c in cs)]  # fmt: skip
    varied = [f for f in found if len(f.levels) > 1]
    reps = [f for f in varied if f.name in REPLICATIONS]
    return [f for f in varied if f.name not in REPLICATIONS], reps


def _factor(
    df: pd.DataFrame, key: str, cols: tuple[str, ...], order: list[Any], baseline: dict[str, Any]
) -> Factor:
    present = list(
        dict.fromkeys(tuple(_key(v) for v in row) for row in df[list(cols)].itertuples(index=False))
    )
    wanted = [_level_of(v, cols) for v in order]
    levels = [lv for lv in wanted if lv in present] + [lv for lv in present if lv not in wanted]
    chosen = baseline.get(key, baseline.get(cols[0]))
    base = _level_of(chosen, cols) if chosen is not None else (levels[0] if levels else ())
    if base not in levels and levels:
        base = levels[0]
    return Factor(key, cols, tuple(levels), base)


def _level_of(value: Any, cols: tuple[str, ...]) -> tuple[Any, ...]:
    """A level as the tuple of its columns' values: a manifest's list of them, or one value."""
    if isinstance(value, list):
        return tuple(_key(v) for v in value[: len(cols)])
    return (_key(value), *([None] * (len(cols) - 1)))


def level_column(df: pd.DataFrame, factor: Factor) -> pd.Series:
    """Each run's level of ``factor`` (a tuple per row)."""
    rows = df[list(factor.columns)].itertuples(index=False)
    return pd.Series([tuple(_key(v) for v in row) for row in rows], index=df.index)


def summary_tables(
    df: pd.DataFrame, factors: list[Factor], metrics: list[str], out: Path
) -> tuple[list[str], list[Path]]:
    """Mean and 95 % CI of ``metrics`` by each factor and by all of them; Markdown and the CSVs written."""
    from scipy.stats import t as student

    def stats(groups: pd.core.groupby.DataFrameGroupBy) -> pd.DataFrame:
        rows = []
        for key, g in groups:
            row: dict[str, Any] = dict(zip(names, key if isinstance(key, tuple) else (key,), strict=True))
            row["runs"] = len(g)
            for m in metrics:
                x = g[m].dropna().to_numpy(dtype=float)
                mean = float(x.mean()) if len(x) else np.nan
                half = (
                    float(student.ppf(0.975, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x)))
                    if len(x) > 1
                    else np.nan
                )
                row |= {f"{m}_mean": mean, f"{m}_ci95_low": mean - half, f"{m}_ci95_high": mean + half}
            rows.append(row)
        return pd.DataFrame(rows)

    md: list[str] = []
    written: list[Path] = []
    labelled = df.copy()
    for f in factors:
        labelled[f"_{f.name}"] = [f.label(lv) for lv in level_column(df, f)]
    groupings = [[f] for f in factors]
    if len(factors) > 1:
        groupings += [list(c) for c in itertools.combinations(factors, 2)] if len(factors) > 2 else []
        groupings.append(list(factors))
    main = metrics[0]
    for group in groupings:
        names = [f.name for f in group]
        order = {f.name: [f.label(lv) for lv in f.levels] for f in group}
        table = stats(labelled.groupby([f"_{n}" for n in names], sort=False))
        for n in names:
            table[n] = pd.Categorical(table[n], categories=order[n], ordered=True)
        table = table.sort_values(names).reset_index(drop=True)
        file = out / "tables" / f"by_{'_'.join(names)}.csv"
        with atomic_path(file) as tmp:
            table.to_csv(tmp, index=False)
        written.append(file)
        if len(group) == 1 or group == factors:
            title = " × ".join(names)
            if len(table) > 60:
                md += [f"By {title}: {len(table)} groups, in `tables/{file.name}`.", ""]
                continue
            head = [*names, "runs", *[_metric_label(m) for m in metrics]]
            rows = [
                [*(str(r[n]) for n in names), str(r["runs"]),
                 *(_mean_ci(r[f"{m}_mean"], r[f"{m}_ci95_low"], r[f"{m}_ci95_high"]) for m in metrics)]
                for _, r in table.iterrows()
            ]  # fmt: skip
            md += [
                f"By {title} (mean, 95 % CI over its runs; `tables/{file.name}`):",
                "",
                markdown_table(head, rows),
                "",
            ]
    if len(groupings) > len(factors) + 1:
        md += ["Pairs of factors: `tables/by_<a>_<b>.csv`.", ""]
    return md or [f"Only one level of every factor: no table by factor ({main} over the runs: "
                  f"{df[main].mean():.2f})", ""], written  # fmt: skip


def _metric_label(m: str) -> str:
    return m.replace("_", " ")


def _mean_ci(mean: float, low: float, high: float) -> str:
    if not np.isfinite(mean):
        return "–"
    if not np.isfinite(low):
        return f"{mean:.2f}"
    return f"{mean:.2f} ± {(high - low) / 2:.2f}"


def pairing_keys(df: pd.DataFrame, factor: Factor, others: list[Factor]) -> list[str]:
    """The columns a level's run and its baseline run share: every other factor and replication.

    Runs pair across the sweep's parts (a part's runs against the baseline level's runs of another
    part, e.g. extra profile instances against no dynamics) unless baseline runs equal in all of
    those differ in something only their part says (a fixed value): then they pair within parts.
    """
    keys = [c for f in others for c in f.columns]
    if "part" in df.columns and keys:
        base = df[level_column(df, factor) == factor.baseline]
        if base.duplicated(keys).any():
            keys.append("part")
    return keys


def paired(
    df: pd.DataFrame, factor: Factor, others: list[Factor], metric: str
) -> tuple[pd.DataFrame, dict[tuple[Any, ...], np.ndarray]]:
    """Every level of ``factor`` against its baseline, on runs equal in every other factor.

    Returns one row per level (pairs, mean ratio and its 95 % CI, the share of pairs below 1,
    Wilcoxon p two-sided and one-sided (the level lower), rank-biserial effect) and each level's
    ratios (for the box plots).
    """
    from scipy.stats import t as student
    from scipy.stats import wilcoxon

    keys = pairing_keys(df, factor, others)
    frame = df.assign(_level=level_column(df, factor))
    base = frame[frame["_level"] == factor.baseline]
    base_idx = base.set_index(keys)[metric] if keys else base[metric]
    rows, ratios = [], {}
    for level in factor.levels:
        if level == factor.baseline:
            continue
        this = frame[frame["_level"] == level]
        if keys:
            joined = this.join(base_idx.rename("_base"), on=keys, how="inner")
            x, y = joined[metric].to_numpy(float), joined["_base"].to_numpy(float)
        else:  # nothing else varies: the runs pair by position (one each)
            x, y = this[metric].to_numpy(float)[: len(base)], base[metric].to_numpy(float)[: len(this)]
        ok = np.isfinite(x) & np.isfinite(y) & (y > 0)
        x, y = x[ok], y[ok]
        r = x / y
        ratios[level] = r
        row: dict[str, Any] = {factor.name: factor.label(level), "baseline": factor.label(factor.baseline),
                               "pairs": len(r)}  # fmt: skip
        if len(r) == 0:
            rows.append(row)
            continue
        half = (
            float(student.ppf(0.975, len(r) - 1) * r.std(ddof=1) / np.sqrt(len(r))) if len(r) > 1 else np.nan
        )
        d = x - y
        row |= {"mean_ratio": float(r.mean()), "ratio_ci95_low": float(r.mean() - half),
                "ratio_ci95_high": float(r.mean() + half), "lower_share": float((d < 0).mean())}  # fmt: skip
        nz = d[d != 0]
        if len(nz) >= 2:
            ranks = pd.Series(np.abs(nz)).rank().to_numpy()
            row |= {
                "p_two_sided": float(wilcoxon(x, y, alternative="two-sided").pvalue),
                "p_one_sided_lower": float(wilcoxon(x, y, alternative="less").pvalue),
                "rank_biserial": float((ranks[nz < 0].sum() - ranks[nz > 0].sum()) / ranks.sum()),
            }
        rows.append(row)
    return pd.DataFrame(rows), ratios


def write_factor_report(df: pd.DataFrame, results: Path, out: Path, manifest: dict[str, Any]) -> list[str]:
    """The factor part of a sweep's report (Markdown lines); its CSV tables and figures go under ``out``."""
    settings = Settings.of(manifest)
    factors, reps = factors_of(df, settings)
    metrics = [m for m in settings.metrics if m in df.columns and df[m].notna().any()]
    md = ["## What the sweep varies", ""]
    if not metrics:
        return [*md, f"Not made: the dataset has none of the metrics {', '.join(settings.metrics)}.", ""]
    if not factors:
        shown = ", ".join(f.name for f in reps)
        return [*md, "Not made: the sweep varies no factor but its replications"
                + (f" ({shown})" if shown else "") + f": {len(df)} runs, {metrics[0]} "
                f"{df[metrics[0]].mean():.2f} on average.", ""]  # fmt: skip
    rep_text = ", ".join(f"{f.name} ({len(f.levels)})" for f in reps) or "none"
    md += [
        f"Factors: {', '.join(f'{f.name} ({len(f.levels)} levels)' for f in factors)}; "
        f"replications: {rep_text}. {len(df)} finished runs.",
        "",
    ]
    md += by_part(df, factors, metrics, out)
    tables, _ = summary_tables(df, factors, metrics, out)
    md += ["## All parts pooled", ""] if "part" in df and df["part"].nunique() > 1 else []
    md += tables
    main = metrics[0]
    md += [
        f"## Each level against a baseline ({_metric_label(main)})",
        "",
        "Ratio = the level's run / the baseline's run equal in every other factor and replication "
        "(the pairing); mean of the ratios with its 95 % CI; Wilcoxon signed-rank test on the pairs "
        "(one-sided: the level lower); effect: matched-pairs rank-biserial correlation (positive = the "
        "level lower). Baselines: `[report] baseline` in sweep.toml, else the factor's first level.",
        "",
    ]
    all_ratios: dict[str, dict[tuple[Any, ...], np.ndarray]] = {}
    for f in factors:
        others = [g for g in [*factors, *reps] if g is not f]
        table, ratios = paired(df, f, others, main)
        file = out / "tables" / f"paired_{f.name}.csv"
        with atomic_path(file) as tmp:
            table.to_csv(tmp, index=False)
        if table.empty or not table["pairs"].any():
            md += [f"{f.name}: not compared: no run of another level is matched by a baseline run "
                   f"({f.label(f.baseline)}) equal in every other factor.", ""]  # fmt: skip
            continue
        all_ratios[f.name] = ratios
        pairing = ", ".join(pairing_keys(df, f, others)) or "nothing else varies"
        md += [f"**{f.name}** against {f.label(f.baseline)} (paired by {pairing}; `tables/{file.name}`):", ""]
        unpaired = table[table["pairs"] == 0]
        md += [_paired_table(table[table["pairs"] > 0], f.name), ""]
        md += few_pairs_warning(table[table["pairs"] > 0], f.name)
        if len(unpaired):
            md += [f"Not compared (no baseline run equal in every other factor): "
                   f"{', '.join(str(v) for v in unpaired[f.name])}.", ""]  # fmt: skip
    for group in settings.within:
        md += _within(df, out, factors, reps, group, main)
    md += _figures(df, results, out, factors, reps, all_ratios, main)
    return md


def by_part(df: pd.DataFrame, factors: list[Factor], metrics: list[str], out: Path) -> list[str]:
    """Each ``[[part]]`` of a sweep on its own, first: its own products are what it was made to compare.

    The pooled tables mix parts that hold different things fixed (a team that fails, one that never
    does); each part's tables go to ``parts/<part>/tables/``.
    """
    if "part" not in df or df["part"].nunique() < 2:
        return []
    md = ["## By part", "", "Each `[[part]]` of `sweep.toml` on its own, over the factors it varies.", ""]
    for part, sub in df.groupby("part", sort=False):
        varied = [f for f in factors if level_column(sub, f).nunique() > 1]
        folder = out / "parts" / re.sub(r"[^A-Za-z0-9_.-]+", "_", str(part))
        (folder / "tables").mkdir(parents=True, exist_ok=True)
        md += [f"### Part {part} ({len(sub)} runs)", ""]
        if not varied:
            md += [
                f"Only replications vary: {_metric_label(metrics[0])} "
                f"{sub[metrics[0]].mean():.2f} on average.",
                "",
            ]
            continue
        tables, _ = summary_tables(sub, varied, metrics, folder)
        md += [line.replace("`tables/", f"`parts/{folder.name}/tables/") for line in tables]
    return md


#: Pairs a Wilcoxon signed-rank test needs before its exact p can be below 0.05 (all pairs one way:
#: p = 2^-n one-sided, 2^(1-n) two-sided).
PAIRS_FOR_5_PERCENT = {"one-sided": 5, "two-sided": 6}


def few_pairs_warning(table: pd.DataFrame, name: str) -> list[str]:
    """A warning for the levels whose pairs are too few for their test to reach p < 0.05."""
    few = table[table["pairs"] < PAIRS_FOR_5_PERCENT["two-sided"]]
    if few.empty:
        return []
    n = int(few["pairs"].min())
    levels = ", ".join(str(v) for v in few[name])
    return [
        f"Too few pairs for the tests to show much ({levels}): with {n} pairs the smallest p a Wilcoxon "
        f"signed-rank test can give is {2.0 ** (1 - n):.3g} two-sided and {2.0**-n:.3g} one-sided, even "
        f"when every pair goes one way; p < 0.05 needs {PAIRS_FOR_5_PERCENT['two-sided']} pairs two-sided "
        f"({PAIRS_FOR_5_PERCENT['one-sided']} one-sided). More replications (start sets, seeds) give more.",
        "",
    ]


def _within(
    df: pd.DataFrame,
    out: Path,
    factors: list[Factor],
    reps: list[Factor],
    group: tuple[str, ...],
    metric: str,
) -> list[str]:
    """Each other factor against its baseline within every level combination of ``group``'s factors."""
    by = [f for key in group for f in factors if key in (f.key, f.name)]
    title = " × ".join(group)
    md = [f"## Each level against a baseline within each {title} ({_metric_label(metric)})", ""]
    if len(by) != len(group):
        missing = [key for key in group if not any(key in (f.key, f.name) for f in factors)]
        return [*md, f"Not made: the sweep does not vary {', '.join(missing)}.", ""]
    for f in factors:
        if f in by:
            continue
        others = [g for g in [*factors, *reps] if g is not f]
        parts = []
        for combo in itertools.product(*[g.levels for g in by]):
            mask = np.ones(len(df), dtype=bool)
            for g, level in zip(by, combo, strict=True):
                mask &= (level_column(df, g) == level).to_numpy()
            if not mask.any():
                continue
            table, _ = paired(df[mask], f, others, metric)
            for g, level in reversed(list(zip(by, combo, strict=True))):
                table.insert(0, g.name, g.label(level))
            parts.append(table)
        table = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()
        name = f"paired_{f.name}_within_{'_'.join(g.name for g in by)}.csv"
        with atomic_path(out / "tables" / name) as tmp:
            table.to_csv(tmp, index=False)
        if table.empty or not table["pairs"].any():
            md += [f"{f.name}: not compared within {title}: no pairs.", ""]
            continue
        shown = table[table["pairs"] > 0]
        md += [f"**{f.name}** against {f.label(f.baseline)} within each {title} (`tables/{name}`):", ""]
        md += [_paired_table(shown, f.name, [g.name for g in by]), ""]
    return md


def _paired_table(table: pd.DataFrame, name: str, lead: list[str] | None = None) -> str:
    def cell(r: pd.Series, k: str, fmt: str) -> str:
        v = r.get(k)
        return format(v, fmt) if v is not None and np.isfinite(v) else "–"

    lead = lead or []
    rows = [
        [*(str(r[c]) for c in lead), str(r[name]), str(int(r["pairs"])),
         f"{cell(r, 'mean_ratio', '.3f')} "
         f"[{cell(r, 'ratio_ci95_low', '.3f')}, {cell(r, 'ratio_ci95_high', '.3f')}]",
         f"{100 * r['lower_share']:.0f}%" if np.isfinite(r.get("lower_share", np.nan)) else "–",
         cell(r, "p_two_sided", ".3g"), cell(r, "p_one_sided_lower", ".3g"), cell(r, "rank_biserial", "+.3f")]
        for _, r in table.iterrows()
    ]  # fmt: skip
    head = [*lead, name, "pairs", "mean ratio [95 % CI]", "lower", "p two-sided", "p one-sided", "effect"]
    return markdown_table(head, rows)


def _figures(
    df: pd.DataFrame,
    results: Path,
    out: Path,
    factors: list[Factor],
    reps: list[Factor],
    ratios: dict[str, dict[tuple[Any, ...], np.ndarray]],
    metric: str,
) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    md: list[str] = []
    shown = [f for f in factors if f.name in ratios]
    if shown:
        most = max(len(f.levels) for f in shown)
        width = min(9.0, max(4.0, 1.5 + 0.6 * most))  # a panel per factor, in rows of two or three
        cols = min(len(shown), 2 if most > 6 else 3)
        rows = -(-len(shown) // cols)
        fig, axes = plt.subplots(rows, cols, figsize=(width * cols, 3.8 * rows), dpi=110, squeeze=False)
        for ax in axes.flat[len(shown) :]:
            ax.set_visible(False)
        for ax, f in zip(axes.flat, shown, strict=False):
            levels = [lv for lv in f.levels if lv in ratios[f.name] and len(ratios[f.name][lv])]
            ax.boxplot([ratios[f.name][lv] for lv in levels], showfliers=False)
            ax.set_xticks(range(1, len(levels) + 1), [f.label(lv) for lv in levels], rotation=30, fontsize=8)
            ax.axhline(1.0, color="0.5", linewidth=0.8, linestyle="--")
            ax.set_title(f"{f.name} / {f.label(f.baseline)}", fontsize=9)
            ax.grid(alpha=0.3, axis="y")
        for ax in axes[:, 0]:
            ax.set_ylabel(f"{_metric_label(metric)}: level / baseline")
        fig.tight_layout()
        with atomic_path(out / "figures" / "paired_ratios.png") as tmp:
            fig.savefig(tmp, format="png")
        plt.close(fig)
        md += ["![paired ratios against each baseline](figures/paired_ratios.png)", ""]
    missing: list[str] = []
    for f in factors:
        many = len(f.levels) > 6  # the legend goes beside the plot, and colours from a longer cycle
        fig, ax = plt.subplots(figsize=(11.5 if many else 9, 4), dpi=110)
        if len(f.levels) > 10:
            ax.set_prop_cycle(color=[plt.get_cmap("tab20")(i) for i in range(20)])
        drew = False
        levels = level_column(df, f)
        rep_cols = [c for r in reps for c in r.columns]
        for lv in f.levels:
            runs = df[levels == lv]
            spread = np.linspace(0, len(runs) - 1, min(len(runs), SERIES_PER_LEVEL)).astype(int)
            by_rep: dict[Any, list[pd.Series]] = {}
            chosen = list(runs.iloc[np.unique(spread)].itertuples())
            files = [results / "runs" / str(r.scenario) / str(r.run_id) / "idleness.parquet" for r in chosen]
            if not all(f.exists() for f in files):  # a level drawn from some of its runs would mislead
                missing.append(f.name)
                drew = False
                break
            for row, file in zip(chosen, files, strict=True):
                rep = tuple(getattr(row, c) for c in rep_cols) if rep_cols else row.Index
                by_rep.setdefault(rep, []).append(pd.read_parquet(file).groupby("time")["idleness"].mean())
            if not by_rep:
                continue
            # one curve per replication (its runs' mean over the other factors): the band is theirs
            wide = pd.concat([pd.concat(v, axis=1).mean(axis=1) for v in by_rep.values()], axis=1)
            mean = wide.mean(axis=1)
            sem = wide.std(axis=1, ddof=1) / np.sqrt(wide.count(axis=1)) if wide.shape[1] > 1 else mean * 0
            n_runs = sum(len(v) for v in by_rep.values())
            line = ax.plot(mean.index, mean.to_numpy(), linewidth=1.2, label=f"{f.label(lv)} ({n_runs} runs)")
            ax.fill_between(mean.index, (mean - 1.96 * sem).to_numpy(), (mean + 1.96 * sem).to_numpy(),
                            color=line[0].get_color(), alpha=0.18, linewidth=0)  # fmt: skip
            drew = True
        if drew:
            over = ", ".join(r.name for r in reps) or "runs"
            ax.set_xlabel("time since the run's begin (s)")
            ax.set_ylabel("mean idleness over vertices (s)")
            ax.set_title(
                f"by {f.name}: mean over its runs; band: 95 % CI over {over} (each its runs' mean)",
                fontsize=9,
            )
            ax.grid(alpha=0.3)
            if many:
                ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
            else:
                ax.legend(fontsize=8)
            fig.tight_layout()
            name = f"idleness_over_time_by_{f.name}.png"
            with atomic_path(out / "figures" / name) as tmp:
                fig.savefig(tmp, format="png")
            md += [f"![idleness over time by {f.name}](figures/{name})", ""]
        plt.close(fig)
    if missing:
        md += [f"Idleness over time by {', '.join(missing)} not drawn: some of the runs' folders are not in "
               f"{results / 'runs'} (rerun the sweep: it resumes and writes them).", ""]  # fmt: skip
    return md


def read_manifest(results: Path) -> dict[str, Any]:
    """A sweep's ``manifest.json`` (empty if it has none)."""
    file = results / "manifest.json"
    if not file.exists():
        return {}
    doc: dict[str, Any] = json.loads(file.read_text(encoding="utf-8"))
    return doc
