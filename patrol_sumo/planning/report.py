"""A plan's outputs: the tidy table (``plan.csv``), the answer in sentences (``plan.md``), the figure."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from patrol_sumo.atomic import atomic_path, write_text_atomic
from patrol_sumo.planning.search import TeamSearch
from patrol_sumo.planning.target import Target

if TYPE_CHECKING:
    from patrol_sumo.planning.runner import Curve, PlanResult, _Rounds, _Source

#: The cost columns of ``plan.csv``: the other vehicles' (paired with runs without the fleet), the fleet's.
COST_COLUMNS = (
    "traffic_mean_travel_time_s",
    "baseline_mean_travel_time_s",
    "added_travel_time_s",
    "added_travel_time_pct",
    "traffic_teleports",
    "added_teleports",
    "fleet_km_per_h",
    "fleet_co2_kg_per_h",
    "fleet_fuel_kg_per_h",
)


def _mean(xs: Sequence[float | None]) -> float | None:
    vals = [float(x) for x in xs if x is not None and math.isfinite(float(x))]
    return float(np.mean(vals)) if vals else None


def _per_hour(summaries: list[dict[str, Any]], key: str, scale: float) -> float | None:
    return _mean(
        [s[key] * scale / (s["duration"] / 3600) if s.get(key) is not None else None for s in summaries]
    )


def costs(summaries: list[dict[str, Any]], baselines: list[dict[str, Any]] | None) -> dict[str, float | None]:
    """The cost columns of one size: its runs' summaries, each paired with its run without the fleet."""
    out: dict[str, float | None] = dict.fromkeys(COST_COLUMNS)
    out["fleet_km_per_h"] = _per_hour(summaries, "patrol_distance", 1e-3)
    out["fleet_co2_kg_per_h"] = _per_hour(summaries, "patrol_co2", 1e-3)
    out["fleet_fuel_kg_per_h"] = _per_hour(summaries, "patrol_fuel", 1e-3)
    if baselines is None:
        return out
    tt = [s.get("traffic_mean_travel_time") for s in summaries]
    base = [b.get("traffic_mean_travel_time") for b in baselines]
    pairs = [(a, b) for a, b in zip(tt, base, strict=True) if a is not None and b is not None]
    out["traffic_mean_travel_time_s"] = _mean(tt)
    out["baseline_mean_travel_time_s"] = _mean(base)
    if pairs:
        added = _mean([a - b for a, b in pairs])
        out["added_travel_time_s"] = added
        b_mean = _mean([b for _, b in pairs])
        out["added_travel_time_pct"] = 100 * added / b_mean if added is not None and b_mean else None
    out["traffic_teleports"] = _mean([s.get("traffic_teleports") for s in summaries])
    out["added_teleports"] = _mean(
        [
            s["traffic_teleports"] - b["traffic_teleports"]
            for s, b in zip(summaries, baselines, strict=True)
            if s.get("traffic_teleports") is not None and b.get("traffic_teleports") is not None
        ]
    )
    return out


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


def plan_table(curves: list[Curve], searches: dict[str, TeamSearch], rounds: _Rounds) -> pd.DataFrame:
    """One row per curve and size tried: the metric's mean and bounds, the verdict, and the costs."""
    rows = []
    for c in curves:
        search = searches[c.label]
        answer = search.answer
        for size in sorted(search.values):
            b = search.bound(size)
            verdict = search.verdict(size)
            summaries = rounds.summaries(c.label, size, b.n)
            rows.append(
                {
                    "strategy": c.strategy,
                    "curve": c.label,
                    "team_size": size,
                    "metric": search.target.name,
                    "target": search.target.value,
                    "confidence": search.confidence,
                    "replications": b.n,
                    "mean": _finite(b.mean),
                    "ci_low": _finite(b.low),
                    "ci_high": _finite(b.high),
                    "met": bool(verdict.met),
                    "verdict": verdict.value,
                    "answer": size == answer,
                    **costs(summaries, rounds.baseline_summaries(c.label, b.n)),
                }
            )
    return pd.DataFrame(rows)


def replications_table(curves: list[Curve], searches: dict[str, TeamSearch], rounds: _Rounds) -> pd.DataFrame:
    """One row per run of the search: its curve, size and replication, the metric, and its costs."""
    rows = []
    for c in curves:
        search = searches[c.label]
        for size in sorted(search.values):
            values = search.values[size]
            summaries = rounds.summaries(c.label, size, len(values))
            baselines = rounds.baseline_summaries(c.label, len(values))
            for i, (value, summary) in enumerate(zip(values, summaries, strict=True)):
                rows.append(
                    {
                        "strategy": c.strategy,
                        "curve": c.label,
                        "team_size": size,
                        "replication": i + 1,
                        c.replicate.rsplit(".", 1)[-1]: c.levels[i],
                        "run_id": summary["run_id"],
                        search.target.name: _finite(value),
                        **costs([summary], None if baselines is None else [baselines[i]]),
                    }
                )
    return pd.DataFrame(rows)


def _cars(n: int) -> str:
    return f"{n} car{'s' * (n != 1)}"


def answer_sentence(label: str, search: TeamSearch, confidence: float, teams: tuple[int, int]) -> str:
    """``6 cars (sebs) keep p95_vertex_interval <= 900 s with 95 % confidence; 5 cars do not: …``."""
    tgt, lo, hi = search.target, *teams
    side = "lower" if tgt.higher_is_better else "upper"
    conf = f"{100 * confidence:g} %"
    answer = search.answer
    if answer is None:
        best = search.best()
        tail = ""
        if best is not None:
            size, b = best
            tail = f": the best {side} bound reached is {tgt.shown(search.judged_by(b))}, with {_cars(size)}"
        return f"no team of {lo}..{hi} cars ({label}) keeps {tgt.describe()} with {conf} confidence{tail}"
    verb = "keeps" if answer == 1 else "keep"
    out = f"{_cars(answer)} ({label}) {verb} {tgt.describe()} with {conf} confidence"
    below = answer - 1
    if below in search.values:
        b = search.bound(below)
        verb = "does" if below == 1 else "do"
        out += f"; {_cars(below)} {verb} not: {side} bound {tgt.shown(search.judged_by(b))}"
    else:
        out += f" (the smallest team asked for, {lo}..{hi})"
    return out


def paired(
    a: Sequence[float], b: Sequence[float], confidence: float
) -> tuple[float, float, float, int] | None:
    """Mean of ``a - b`` over the replications both have, with its two-sided ``confidence`` interval."""
    from scipy import stats

    n = min(len(a), len(b))
    d = np.asarray(a[:n], dtype=float) - np.asarray(b[:n], dtype=float)
    if n < 2 or not np.all(np.isfinite(d)):
        return None
    half = float(stats.t.ppf((1 + confidence) / 2, n - 1) * d.std(ddof=1) / math.sqrt(n))
    m = float(d.mean())
    return m, m - half, m + half, n


def answer_sentences(
    curves: list[Curve],
    searches: dict[str, TeamSearch],
    target: Target,
    confidence: float,
    teams: tuple[int, int],
) -> tuple[dict[str, str], str | None]:
    """Each curve's sentence, and which curve needs the fewest cars (paired at its size on a tie)."""
    sentences = {c.label: answer_sentence(c.label, searches[c.label], confidence, teams) for c in curves}
    answered: dict[str, int] = {}
    for c in curves:
        n = searches[c.label].answer
        if n is not None:
            answered[c.label] = n
    if len(curves) < 2 or not answered:
        return sentences, None
    fewest = min(answered.values())
    tied = [label for label, n in answered.items() if n == fewest]
    if len(tied) == 1:
        others = ", ".join(f"{label} {n}" for label, n in answered.items() if label != tied[0])
        missing = [c.label for c in curves if c.label not in answered]
        if missing:
            others += (", " if others else "") + ", ".join(
                f"{m} none in {teams[0]}..{teams[1]}" for m in missing
            )
        return sentences, f"{tied[0]} needs the fewest cars: {fewest} (against {others})."
    sign = -1 if target.higher_is_better else 1
    best = min(tied, key=lambda label: sign * searches[label].bound(fewest).mean)
    line = f"{' and '.join(tied)} each need {_cars(fewest)}; at {fewest}, {best} does best"
    for other in tied:
        d = paired(searches[best].values[fewest], searches[other].values[fewest], confidence)
        if other == best or d is None:
            continue
        m, lo, hi, n = d
        scale = 100.0 if target.higher_is_better else 1.0
        unit = (
            " points" if target.higher_is_better else (" s" if target.metric != "unvisited_vertices" else "")
        )
        better = "higher" if target.higher_is_better else "lower"
        line += (
            f": its {target.name} is {abs(m) * scale:,.1f}{unit} {better} than {other}'s (paired over {n} "
            f"replications; {100 * confidence:g} % interval of the difference {lo * scale:+,.1f} to "
            f"{hi * scale:+,.1f}{unit})"
        )
    return sentences, line + "."


def _fmt(x: Any, digits: int = 0) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:,.{digits}f}"
    return str(x)


def _markdown(result: PlanResult, src: _Source) -> str:
    tgt, table = result.target, result.table
    share = tgt.higher_is_better
    scale, unit = (100.0, " %") if share else (1.0, " s" if tgt.metric != "unvisited_vertices" else "")
    lines = [
        f"# Plan: {src.name}",
        "",
        f"Target **{tgt.describe()}** with {100 * result.confidence:g} % one-sided confidence over "
        f"{result.replications} replications (paired: replication r has the same seed or start set at every "
        f"size), team sizes {result.teams[0]}..{result.teams[1]}.",
        "",
        "## Answer",
        "",
        *[f"- {s}." for s in result.sentences.values()],
        "",
        *([result.comparison, ""] if result.comparison else []),
        f"Runs: {result.runs} (and {result.baseline_runs} without the fleet, for the cost to traffic); "
        f"a sweep of every size would take {result.brute_force_runs}.",
        "",
        "![plan](plan.png)",
        "",
        "## Sizes tried",
        "",
    ]
    has_traffic = table["added_travel_time_s"].notna().any() if len(table) else False
    head = [
        "curve",
        "cars",
        "reps",
        f"mean{unit}",
        f"bound{unit}",
        "verdict",
        "fleet km/h",
        "CO2 kg/h",
        "fuel kg/h",
    ]
    if has_traffic:
        head += ["traffic +s", "traffic +%", "teleports"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in table.itertuples(index=False):
        judged = row.ci_low if share else row.ci_high
        cells = [
            row.curve + (" **(answer)**" if row.answer else ""),
            str(row.team_size),
            str(row.replications),
            _fmt(row.mean * scale if row.mean is not None else None, 1),
            _fmt(judged * scale if judged is not None and not pd.isna(judged) else None, 1),
            row.verdict,
            _fmt(row.fleet_km_per_h, 1),
            _fmt(row.fleet_co2_kg_per_h, 2),
            _fmt(row.fleet_fuel_kg_per_h, 2),
        ]
        if has_traffic:
            cells += [
                _fmt(row.added_travel_time_s, 1),
                _fmt(row.added_travel_time_pct, 2),
                _fmt(row.traffic_teleports, 1),
            ]
        lines.append("| " + " | ".join(cells) + " |")
    lines += [
        "",
        "`bound` is the one-sided confidence bound the target is judged by (upper for a ceiling, lower "
        "for a share); a size first runs "
        f"{min(result.replications, next(iter(result.searches.values())).first) if result.searches else 0} "
        "replications and stops there when that already decides it (`clearly met`, `clearly not met`); "
        "the answer and the size below it have every replication.",
    ]
    if has_traffic:
        lines += [
            "`traffic +s` and `+%` are the other vehicles' mean travel time against the same windows and "
            "seeds without the fleet (paired by replication); `teleports` are theirs (SUMO's jams resolved).",
        ]
    lines.append("")
    return "\n".join(lines)


def plot_plan(result: PlanResult, path: Any) -> None:
    """The metric against team size with its band and the target, one curve per strategy; and the cost."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    table, tgt, per_run = result.table, result.target, result.runs_table
    share = tgt.higher_is_better
    scale = 100.0 if share else 1.0
    has_traffic = bool(len(table)) and table["added_travel_time_s"].notna().any()
    fig, (ax, cost) = plt.subplots(1, 2, figsize=(11, 4.2))
    for i, (label, rows) in enumerate(table.groupby("curve", sort=False)):
        colour = f"C{i}"
        rows = rows.sort_values("team_size")
        x = rows["team_size"].to_numpy()
        mean = rows["mean"].to_numpy(dtype=float) * scale
        low = rows["ci_low"].to_numpy(dtype=float) * scale
        high = rows["ci_high"].to_numpy(dtype=float) * scale
        ax.plot(x, mean, "o-", color=colour, label=label)
        runs = per_run[per_run["curve"] == label] if len(per_run) else per_run
        if len(runs):  # each replication, so a spread (or one run's outlier) shows
            ax.scatter(runs["team_size"], runs[tgt.name] * scale, s=9, color=colour, alpha=0.35, linewidths=0)
        ax.fill_between(x, low, high, color=colour, alpha=0.18, linewidth=0)
        for size in rows.loc[rows["answer"], "team_size"]:
            ax.axvline(size, color=colour, linestyle=":", linewidth=1)
        if has_traffic:
            cost.plot(x, rows["added_travel_time_pct"].to_numpy(dtype=float), "o-", color=colour, label=label)
            if len(runs):
                cost.scatter(
                    runs["team_size"],
                    runs["added_travel_time_pct"],
                    s=9,
                    color=colour,
                    alpha=0.35,
                    linewidths=0,
                )
        else:
            cost.plot(x, rows["fleet_km_per_h"].to_numpy(dtype=float), "o-", color=colour, label=label)
    ax.axhline(
        tgt.value * scale, color="black", linestyle="--", linewidth=1, label=f"target {tgt.describe()}"
    )
    unit = "%" if share else ("vertices" if tgt.metric == "unvisited_vertices" else "s")
    ax.set_xlabel("team size (cars)")
    ax.set_ylabel(f"{tgt.name} ({unit})")
    ax.set_title(f"{tgt.name}: mean, one-sided {100 * result.confidence:g} % bounds, each run")
    ax.legend(fontsize=8)
    cost.set_xlabel("team size (cars)")
    if has_traffic:
        cost.axhline(0, color="grey", linewidth=0.8)
        cost.set_ylabel("other vehicles' mean travel time (+%)")
        cost.set_title("cost to traffic (mean; dots: each replication against no fleet)")
    else:
        cost.set_ylabel("fleet distance (km per hour)")
        cost.set_title("cost: the fleet's distance (no background traffic)")
    drawn = (
        table["added_travel_time_pct" if has_traffic else "fleet_km_per_h"].notna().any()
        if len(table)
        else False
    )
    if not drawn:  # robots (no fleet figures unless output.fleet_figures) on a map without traffic
        cost.text(
            0.5, 0.5, "no cost figures: no background traffic,\nand no fleet figures (output.fleet_figures)",
            ha="center", va="center", transform=cost.transAxes, color="grey",
        )  # fmt: skip
        cost.set_yticks([])
    for a in (ax, cost):
        a.xaxis.get_major_locator().set_params(integer=True)
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110, format="png")
    plt.close(fig)


def write_plan(result: PlanResult, src: _Source) -> None:
    """``plan.csv``, ``plan_runs.csv``, ``plan.md`` and ``plan.png`` in the plan folder, each atomically."""
    folder = result.folder
    folder.mkdir(parents=True, exist_ok=True)
    with atomic_path(folder / "plan.csv") as tmp:
        result.table.to_csv(tmp, index=False)
    with atomic_path(folder / "plan_runs.csv") as tmp:
        result.runs_table.to_csv(tmp, index=False)
    write_text_atomic(folder / "plan.md", _markdown(result, src))
    with atomic_path(folder / "plan.png") as tmp:
        plot_plan(result, tmp)
