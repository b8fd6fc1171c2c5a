"""Matched-run ratios and tests: the numbers of a study report, from a sweep's dataset.

Ratios are formed per matched run (same map, strategy, team size, start set, profile instance and
noise, differing only in the factor compared) and then averaged with the arithmetic mean.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from patrol_sumo.errors import InputError, Problem
from patrol_sumo.report import paper_values as paper

METHODS = ("simple", "decay", "omniscient")
#: Our layers beyond the paper, and the bound every layer is measured against.
OURS = ("decay-prior", "kalman", "kalman-adaptive")
BOUND = "oracle"
#: Every non-lazy layer a report knows, in the order tables show them.
ALL_METHODS = (*METHODS, *OURS, BOUND)
#: The sweep part of extra profile instances (robustness), kept out of the main tables.
ROBUSTNESS = "robustness"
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
    try:
        df = pd.read_parquet(file)
    except Exception as exc:  # pyarrow's ArrowInvalid and friends: not a Parquet table
        raise InputError(
            [Problem(str(file), "", f"not a readable runs table ({type(exc).__name__})")]
        ) from None
    need = {"status", "mean_idleness", "strategy", "belief"}
    if not need <= set(df.columns):
        missing = ", ".join(sorted(need - set(df.columns)))
        raise InputError([Problem(str(file), "", f"missing columns {missing}: expected a sweep's dataset")])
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
    from patrol_sumo.diagnosis.gains import paired_with_lazy

    return paired_with_lazy(df)  # the one pairing, which a diagnosis's measured gains use too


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


def _paper_index(strategy: str) -> int | None:
    return paper.STRATEGIES.index(strategy) if strategy in paper.STRATEGIES else None


def main_part(rel: pd.DataFrame) -> pd.DataFrame:
    """The rows outside the robustness part (all of them for a dataset without parts)."""
    return rel[rel["part"] != ROBUSTNESS] if "part" in rel else rel


def wilcoxon_tests(rel: pd.DataFrame, tests: list[tuple[str, str]] | None = None) -> pd.DataFrame:
    """Signed-rank tests on matched runs: by default decay vs simple and each paper method vs lazy.

    Pairs are relative idlenesses (method / lazy) of the same matched run; against lazy that is
    the ratio against 1. The effect size is the matched-pairs rank-biserial correlation
    (positive: the first method has the lower idleness).
    """
    from scipy.stats import wilcoxon

    keys = [*MATCH, "dynamics", "profile_digest"]
    wide = rel.pivot_table(index=keys, columns="belief", values="ratio", aggfunc="first")
    if tests is None:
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


def markdown_table(header: list[str], rows: list[list[str]]) -> str:
    """A Markdown table of ``rows`` under ``header``."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)
