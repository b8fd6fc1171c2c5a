"""A study's configurations diagnosed beside their measured gains, and how well the one predicts the other."""

from __future__ import annotations

import logging
import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from patrol_sumo.diagnosis.diagnosis import Diagnosis, PilotTooShortError, diagnose, diagnose_record
from patrol_sumo.diagnosis.gains import CONFIG, measured_gains
from patrol_sumo.diagnosis.model import Gain, GainModel, recommend
from patrol_sumo.diagnosis.pilot import recorded_run
from patrol_sumo.errors import InputError

log = logging.getLogger("patrol_sumo.diagnosis")


def _diagnosis(run_dir: Path, model: GainModel, pilots: bool) -> Diagnosis | str:
    """The diagnosis of a lazy run from its folder (a pilot where its truth was not recorded), or why not."""
    from patrol_sumo.scenario.config import load_run_scenario

    try:
        scenario = load_run_scenario(run_dir)
        record = recorded_run(run_dir, scenario)
        if record is not None:
            try:
                return diagnose_record(record, scenario.name, model)
            except PilotTooShortError as short:  # the run was too short to see the team come back
                if not pilots:
                    raise
                needed = short.needed
            for _ in range(3):  # the estimate comes from the pace of a shorter pilot: may need more
                log.info("%s: a pilot of %.0f s (the run was too short)", run_dir.name, needed)
                try:
                    return diagnose(scenario, needed, model=model)
                except PilotTooShortError as again:
                    needed = max(again.needed, 2 * needed)
            return diagnose(scenario, needed, model=model)
        if not pilots:
            return "its truth was SUMO's traffic, not recorded: run patrol-sumo diagnose on its scenario"
        log.info("%s: SUMO's traffic was the truth: a pilot of %.0f s", run_dir.name, scenario.duration)
        return diagnose(scenario, model=model)
    except InputError as exc:
        return str(exc.problems[0])


def compare(
    df: pd.DataFrame, results: Path, model: GainModel | None = None, pilots: bool = True
) -> pd.DataFrame:
    """Every configuration × layer of a study: the predicted gain beside the measured one.

    Args:
        df: The study's runs.
        results: Its results folder (the lazy runs' folders are read for their truth and trips).
        model: The gain model (default: the shipped one).
        pilots: Run a pilot for a configuration whose truth the runs did not record (traffic).

    Returns:
        One row per configuration × layer: ``CONFIG``, ``belief``, the measured ``gain``, ``low``,
        ``high``, ``pairs``; ``predicted``, ``predicted_low``, ``predicted_high``, ``recommended``,
        the statistics, and ``note`` (why a configuration was not diagnosed).
    """
    model = model or GainModel.load()
    gains = measured_gains(df)
    if gains.empty:
        return gains
    rows = []
    for key, g in gains.groupby(["scenario", "run_id"]):
        found = _diagnosis(results / "runs" / str(key[0]) / str(key[1]), model, pilots)
        for r in g.to_dict("records"):
            if isinstance(found, str):
                rows.append(r | {"note": found})
                continue
            p = found.predicted_gain.get(r["belief"])
            rows.append(
                r
                | found.statistics.as_dict()
                | {
                    "predicted": p.gain if p else math.nan,
                    "predicted_low": p.low if p else math.nan,
                    "predicted_high": p.high if p else math.nan,
                    "recommended": found.recommended_belief,
                    "note": "",
                }
            )
    return pd.DataFrame(rows)


def is_hit(configuration: pd.DataFrame, pick: str) -> bool:
    """Whether choosing ``pick`` for a configuration is its best layer or within the best's interval.

    Args:
        configuration: The configuration's rows, one per measured layer (``belief``, ``gain``, ``low``).
        pick: A measured layer, or ``lazy`` (gain 0; the best where no layer gains).
    """
    best = configuration.loc[configuration["gain"].idxmax()]
    best_gain, best_low = (float(best["gain"]), float(best["low"])) if best["gain"] > 0 else (0.0, 0.0)
    got = 0.0 if pick == "lazy" else float(configuration.loc[configuration["belief"] == pick, "gain"].iloc[0])
    return got >= best_gain or got >= best_low


def accuracy(table: pd.DataFrame) -> dict[str, Any]:
    """How well the predictions match: rank correlation, error, and the recommendation's hit rate.

    The recommendation (among the layers the study measured) is a hit where its measured gain
    (lazy's: 0) is the configuration's best or within the best one's 95 % interval.
    """
    from scipy.stats import spearmanr

    ok = table[np.isfinite(table.get("predicted", pd.Series(dtype=float)))] if len(table) else table
    if ok.empty:
        return {"rows": 0}
    rho = spearmanr(ok["gain"], ok["predicted"]).statistic if len(ok) > 2 else math.nan
    hits = []
    for _, g in ok.groupby(CONFIG, dropna=False):
        # the recommendation among the layers the study measured (all of them: the diagnosis's own)
        rec = recommend({r["belief"]: Gain(r["predicted"], r["predicted_low"], r["predicted_high"])
                         for r in g.to_dict("records")})  # fmt: skip
        hits.append(is_hit(g, rec))
    inside = (ok["gain"] >= ok["predicted_low"]) & (ok["gain"] <= ok["predicted_high"])
    return {
        "rows": len(ok),
        "configurations": len(hits),
        "spearman": float(rho),
        "mae": float((ok["gain"] - ok["predicted"]).abs().mean()),
        "bias": float((ok["predicted"] - ok["gain"]).mean()),
        "hit_rate": float(np.mean(hits)),
        "in_range": float(inside.mean()),
    }
