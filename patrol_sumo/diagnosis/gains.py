"""Measured gains over lazy, per scenario configuration: what a diagnosis predicts, from a study's runs."""

from __future__ import annotations

import numpy as np
import pandas as pd

from patrol_sumo.diagnosis.model import LAYERS

#: What makes one configuration: its map, dynamics instance, strategy, team and length.
CONFIG = ["map", "dynamics", "profile_digest", "strategy", "agents", "duration"]

#: A layer's run and the lazy run it is paired with share all of these (the report pairs alike).
PAIRED = [*CONFIG, "starts"]


def paired_with_lazy(df: pd.DataFrame) -> pd.DataFrame:
    """Every run of a belief other than lazy, with the lazy run it pairs with (``PAIRED`` equal).

    Adds ``lazy_idleness`` and ``ratio`` (its mean idleness over lazy's); runs with a noisy prior
    are another study and left out.
    """
    exact = df[df["prior_noise"] == 0]
    lazy = exact[exact["belief"] == "lazy"].set_index(PAIRED)["mean_idleness"].rename("lazy_idleness")
    out = exact[exact["belief"] != "lazy"].join(lazy, on=PAIRED, how="inner")
    return out.assign(ratio=out["mean_idleness"] / out["lazy_idleness"])


def measured_gains(df: pd.DataFrame, layers: tuple[str, ...] = LAYERS) -> pd.DataFrame:
    """One row per configuration × layer: 1 − the mean of (layer / lazy) over matched runs, with its CI.

    Args:
        df: A study's runs (``runs.parquet`` or ``runs.csv``), lazy runs and the layers' matched ones.
        layers: The layers to measure.

    Returns:
        Columns ``CONFIG``, ``belief``, ``gain``, ``low``, ``high`` (95 % t interval over the pairs),
        ``pairs``, and the configuration's first lazy run (``scenario``, ``run_id``): its pilot.
    """
    from scipy import stats

    if df.empty or "belief" not in df:
        return pd.DataFrame()
    rel = paired_with_lazy(df)
    rel = rel[rel["belief"].isin(layers) & (rel["dynamics"] != "none")]
    if "part" in rel:
        rel = rel[rel["part"] != "noise"]
    lazy = df[(df["belief"] == "lazy") & (df["prior_noise"] == 0)]
    lazy = lazy.sort_values([c for c in ("start_set", "starts", "run_id") if c in lazy])
    first = lazy.groupby(CONFIG, dropna=False)[["scenario", "run_id"]].first()
    rows = []
    for key, g in rel.groupby([*CONFIG, "belief"], dropna=False):
        r = 1.0 - g["ratio"].to_numpy()
        n = len(r)
        half = float(stats.t.ppf(0.975, n - 1) * r.std(ddof=1) / np.sqrt(n)) if n > 1 else float("nan")
        rows.append([*key, float(r.mean()), float(r.mean()) - half, float(r.mean()) + half, n])
    out = pd.DataFrame(rows, columns=[*CONFIG, "belief", "gain", "low", "high", "pairs"])
    return out.join(first, on=CONFIG)
