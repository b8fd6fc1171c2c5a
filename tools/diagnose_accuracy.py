"""How well ``patrol-sumo diagnose`` predicts, on studies it was not fitted to, and what it costs.

Reads the ``tables/diagnose.csv`` that ``patrol-sumo report`` writes for each held-out study, and
the fitting table ``results/diagnose/training.csv``; prints the Markdown tables of
``results/diagnose/README.md`` and writes its figure, ``results/diagnose/heldout.png``.

    .venv/bin/python tools/diagnose_accuracy.py results/diagnose-heldout results/roads-peak-diagnose
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parent.parent
LAYERS = ("simple", "decay", "kalman-adaptive")


def _rule_hits(table: pd.DataFrame, pick: str) -> float:
    """Share of configurations where always choosing ``pick`` is the best or within the best's CI."""
    from patrol_sumo.diagnosis.compare import is_hit

    keys = ["study", "map", "dynamics", "profile_digest", "strategy", "agents"]
    return float(np.mean([is_hit(g, pick) for _, g in table.groupby(keys)]))


def main() -> int:
    from patrol_sumo.diagnosis.compare import accuracy
    from patrol_sumo.report.plots import plot_diagnose

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results", type=Path, nargs="+", help="held-out studies' results folders, reported")
    args = p.parse_args()
    tables = []
    for folder in args.results:
        t = pd.read_csv(folder / "report" / "tables" / "diagnose.csv")
        runs = pd.read_csv(folder / "runs.csv")
        t["study"] = folder.name
        for frame in (t, runs):  # a traffic run has no profile: its digest is empty
            frame["profile_digest"] = frame["profile_digest"].astype(object).fillna("-").astype(str)
        # what the diagnosis replaces: every run of the configuration (lazy and the three layers)
        keys = ["map", "dynamics", "profile_digest", "strategy", "agents"]
        cost = runs.groupby(keys, dropna=False)["wall_time_s"].sum().rename("study_wall_s")
        tables.append(t.join(cost, on=keys))
    table = pd.concat(tables, ignore_index=True)
    table = table[np.isfinite(table["predicted"])]
    print("## Held-out accuracy\n")
    print("| held-out set | pairs | configurations | Spearman ρ | MAE (points) | bias (points) | in range | "
          "recommendation hit |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    table["family"] = table["study"] + " / " + table["dynamics"]
    groups = [("all", table), *[(k, g) for k, g in table.groupby("family")]]
    for name, g in groups:
        a = accuracy(g)
        print(
            f"| {name} | {a['rows']} | {a['configurations']} | {a['spearman']:.2f} | {100 * a['mae']:.1f} | "
            f"{100 * a['bias']:+.1f} | {100 * a['in_range']:.0f} % | {100 * a['hit_rate']:.0f} % |"
        )
    print("\n## Against fixed rules (recommendation hit rate)\n")
    print("| rule | hit rate |\n|---|---|")
    print(f"| diagnose's recommendation | {100 * accuracy(table)['hit_rate']:.0f} % |")
    for pick in ("lazy", *LAYERS):
        print(f"| always {pick} | {100 * _rule_hits(table, pick):.0f} % |")
    print("\n## Mean measured and predicted gain by held-out profile\n")
    print("| set / profile | layer | measured | predicted | amplitude | timescale / revisit | correlation |")
    print("|---|---|---|---|---|---|---|")
    for (fam, layer), g in table.groupby(["family", "belief"]):
        print(
            f"| {fam} | {layer} | {100 * g['gain'].mean():+.1f} % | {100 * g['predicted'].mean():+.1f} % | "
            f"{g['dynamics_amplitude'].mean():.2f} | {g['timescale_to_revisit'].mean():.2f} | "
            f"{g['mean_edge_correlation'].mean():.2f} |"
        )
    one = table.drop_duplicates(["study", "map", "dynamics", "profile_digest", "strategy", "agents"])
    for study, g in one.groupby("study"):
        print(
            f"{study}: the configurations' studies took {g['study_wall_s'].sum():.0f} s of runs in all, "
            f"{g['study_wall_s'].median():.1f} s per configuration (median)",
            file=sys.stderr,
        )
    train = pd.read_csv(REPO / "results" / "diagnose" / "training.csv")
    print("\n## Training configurations: the paper's profiles on both maps, and Bristol (n = 4)\n")
    print("| map | profile | correlation | timescale (s) | revisit (s) | rank τ | spread | amplitude | "
          "simple | decay | kalman-adaptive |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    four = train[(train["agents"] == 4) & train["profile_digest"].isin(_main_digests(train))]
    for (m, d), g in four.groupby(["map", "dynamics"]):
        print(
            f"| {m} | {d} | {g['mean_edge_correlation'].mean():.3f} | {g['dynamics_timescale'].mean():.0f} | "
            f"{g['revisit_interval'].mean():.0f} | {g['rank_stability'].mean():.2f} | "
            f"{g['route_spread'].mean():.2f} | {g['dynamics_amplitude'].mean():.2f} | "
            + " | ".join(f"{100 * g[k].mean():+.1f} %" for k in LAYERS)
            + " |"
        )
    print(
        f"\npilots of the training configurations: median {train['pilot_wall_s'].median():.2f} s, "
        f"max {train['pilot_wall_s'].max():.2f} s",
        file=sys.stderr,
    )
    png = REPO / "results" / "diagnose" / "heldout.png"
    plot_diagnose(table, png, "held out: predicted against measured, by profile", by="family")
    print(f"\nfigure: {png}", file=sys.stderr)
    return 0


def _main_digests(train: pd.DataFrame) -> set[str]:
    """The profile instances of the studies' main parts (seed 1): the most common digest per map × profile."""
    counts = train.groupby(["map", "dynamics", "profile_digest"]).size().reset_index(name="n")
    return set(counts.sort_values("n").groupby(["map", "dynamics"]).tail(1)["profile_digest"])


if __name__ == "__main__":
    raise SystemExit(main())
