"""The report's "Does handling dynamics pay here?" section: each configuration diagnosed beside its gains."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from patrol_sumo.report.tables import markdown_table


def _pct(x: float) -> str:
    return "–" if not math.isfinite(x) else f"{100 * x:+.1f} %"


def diagnose_section(df: pd.DataFrame, results: Path, out: Path) -> tuple[list[str], list[str]]:
    """The section's Markdown (it writes tables/diagnose.csv and figures/diagnose.png), what is not made."""
    from patrol_sumo.diagnosis.compare import accuracy, compare
    from patrol_sumo.diagnosis.model import LAYERS
    from patrol_sumo.report.plots import plot_diagnose

    if "belief" not in df or not ({"lazy"} <= set(df["belief"])) or not (set(LAYERS) & set(df["belief"])):
        return [], []
    if set(df["dynamics"]) <= {"none"}:
        return [], []
    table = compare(df, results)
    if table.empty or "predicted" not in table:
        why = sorted(set(table["note"])) if "note" in table else ["no lazy run's folder is in runs/"]
        return [], [f"diagnose: {why[0]}"]
    table.to_csv(out / "tables" / "diagnose.csv", index=False)
    acc = accuracy(table)
    rows = []
    # a source swept with several settings: each instance by its profile's digest
    instances = table.groupby(["map", "dynamics"])["profile_digest"].transform("nunique")
    table["instance"] = table["dynamics"].where(
        instances <= 1, table["dynamics"] + " " + table["profile_digest"].astype(str).str[:6]
    )
    for key, g in table[table["note"] == ""].groupby(["map", "instance", "strategy", "agents"], dropna=False):
        first = g.iloc[0]
        by = {r["belief"]: r for r in g.to_dict("records")}
        cells = [f"{_pct(by[b]['predicted'])} / {_pct(by[b]['gain'])}" if b in by else "–" for b in LAYERS]
        stats = [
            f"{first[k]:.2f}" for k in ("mean_edge_correlation", "timescale_to_revisit", "rank_stability")
        ]
        rows.append(
            [*map(str, key), *stats, f"{first['route_spread']:.2f}", *cells, str(first["recommended"])]
        )
    png = plot_diagnose(table, out / "figures" / "diagnose.png", "this study: predicted against measured")
    notes = sorted({n for n in table["note"] if n})
    md = [
        "## Does handling dynamics pay here? (diagnose)",
        "",
        "Each configuration's first lazy run read as `patrol-sumo diagnose` reads its pilot (the truth "
        "from its profile, the revisit interval from its trips); predicted gain over lazy / measured "
        "(1 − the mean of layer / lazy over matched runs). `tables/diagnose.csv` has every statistic.",
        "",
        markdown_table(
            [
                "map",
                "dynamics",
                "strategy",
                "n",
                "correlation",
                "timescale / revisit",
                "rank τ",
                "spread",
                *[f"{b} pred. / meas." for b in LAYERS],
                "recommended",
            ],
            rows,
        ),  # fmt: skip
        "",
        f"Over {acc['rows']} configuration × layer pairs: Spearman ρ {acc['spearman']:.2f} between "
        f"predicted and measured, mean absolute error {100 * acc['mae']:.1f} points, predictions "
        f"{100 * acc['bias']:+.1f} points off on average, measured gain inside the predicted range "
        f"{100 * acc['in_range']:.0f} %; the recommended layer was the best or within the best's 95 % "
        f"interval in {100 * acc['hit_rate']:.0f} % of {acc['configurations']} configurations.",
        "",
        f"![diagnose: predicted against measured](figures/{png.name})",
        "",
    ]
    return md, [f"diagnose: {n}" for n in notes]
