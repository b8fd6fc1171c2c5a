"""Fit the model behind ``patrol-sumo diagnose`` on the committed studies' runs.

For every configuration (map × profile instance × strategy × team size) of the constructed study
(``results/paper-constructed/runs.csv``) and of Bristol (``results/bristol/runs.csv``), it reruns
the configuration's first lazy run as the pilot (the same run id as the committed row), measures
its statistics, pairs them with the gains the committed runs measured for ``simple``, ``decay`` and
``kalman-adaptive``, and fits :class:`patrol_sumo.diagnosis.GainModel`.

    .venv/bin/python tools/fit_diagnose.py [--jobs 2]

Writes ``patrol_sumo/data/diagnose_model.json`` (the model) and ``results/diagnose/training.csv``
(each configuration's statistics, measured and held-out predicted gains).
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parent.parent
STUDIES = (
    (
        "constructed",
        REPO / "scenarios/synthetic/paper-constructed",
        REPO / "results/paper-constructed/runs.csv",
    ),
    ("bristol", REPO / "scenarios/bristol", REPO / "results/bristol/runs.csv"),
)


def _pilot(job: tuple[str, dict[str, Any], str]) -> tuple[str, dict[str, Any], float]:
    from patrol_sumo.diagnosis import run_pilot
    from patrol_sumo.run.runner import run_id
    from patrol_sumo.scenario import load_scenario

    folder, overrides, expected = job
    sc = load_scenario(Path(folder), overrides)
    if run_id(sc) != expected:  # the committed row is the pilot's run: same configuration
        raise SystemExit(f"{folder}: pilot {run_id(sc)} is not the committed run {expected}")
    record = run_pilot(sc)
    return expected, record.statistics().as_dict(), record.wall_seconds


def training_table(jobs: int) -> pd.DataFrame:
    """Every configuration's statistics beside its measured gains (one row per configuration)."""
    from patrol_sumo.diagnosis.gains import CONFIG, measured_gains
    from patrol_sumo.sweep import load_sweep, prepare

    tables = []
    for study, folder, runs_csv in STUDIES:
        gains = measured_gains(pd.read_csv(runs_csv))
        wide = gains.pivot_table(index=[*CONFIG, "scenario", "run_id"], columns="belief", values="gain")
        wide = wide.reset_index()
        wanted = set(wide["run_id"])
        todo = [
            (str(pr.task.folder), pr.overrides, pr.run_id)
            for pr in prepare(load_sweep(folder))
            if pr.run_id in wanted
        ]
        missing = wanted - {t[2] for t in todo}
        if missing:
            raise SystemExit(f"{study}: {len(missing)} committed lazy runs are not in the sweep now")
        print(f"{study}: {len(todo)} pilots", file=sys.stderr)
        with ProcessPoolExecutor(jobs) as pool:
            done = {rid: (s, w) for rid, s, w in pool.map(_pilot, todo)}
        stats = pd.DataFrame([{"run_id": rid, **s, "pilot_wall_s": w} for rid, (s, w) in done.items()])
        tables.append(wide.merge(stats, on="run_id").assign(study=study))
    return pd.concat(tables, ignore_index=True)


#: The feature sets tried; the one with the smallest held-out error (grouped CV) is shipped.
CANDIDATES = (
    ("log_timescale_to_revisit", "mean_edge_correlation", "rank_stability", "route_spread"),
    ("log_timescale_to_revisit", "mean_edge_correlation", "rank_stability", "route_spread",
     "revisit_autocorrelation"),
    ("log_timescale_to_revisit", "mean_edge_correlation", "rank_stability", "route_spread",
     "dynamics_amplitude"),
    ("log_timescale_to_revisit", "mean_edge_correlation", "rank_stability", "route_spread",
     "revisit_autocorrelation", "dynamics_amplitude"),
)  # fmt: skip


def main() -> int:
    from scipy.stats import spearmanr

    from patrol_sumo.diagnosis.diagnosis import DRIVEN_TWICE
    from patrol_sumo.diagnosis.model import LAYERS, MODEL_FILE, GainModel, features
    from patrol_sumo.diagnosis.statistics import Statistics

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--alpha", type=float, default=1.0, help="ridge penalty (standardised features)")
    p.add_argument("--reuse", action="store_true", help="refit on results/diagnose/training.csv's statistics")
    args = p.parse_args()
    out = REPO / "results" / "diagnose"
    table = pd.read_csv(out / "training.csv") if args.reuse else training_table(args.jobs)
    # a pilot too short for diagnose (half the edges not driven twice: one agent on a big map) is
    # not a configuration it would be asked about: left out, as diagnose refuses it
    short = (table["edges_driven"] == 0) | (
        table["edges_driven_twice"] < DRIVEN_TWICE * table["edges_driven"]
    )
    table = table[~short].reset_index(drop=True)
    fields = list(Statistics.__dataclass_fields__)
    stats = [
        Statistics(**{f: (np.nan if pd.isna(r[f]) else r[f]) for f in fields}) for _, r in table.iterrows()
    ]
    groups = (table["map"] + "/" + table["dynamics"] + "/" + table["profile_digest"].astype(str)).to_numpy()
    gains = {layer: table[layer].to_numpy(dtype=float) for layer in LAYERS}
    tried = {}
    for names in CANDIDATES:
        x = np.array([features(s, names) for s in stats])
        _, held_out = GainModel.fit(x, gains, groups, args.alpha, names=names)
        tried[", ".join(names)] = float(np.mean([np.nanmean(np.abs(gains[k] - held_out[k])) for k in LAYERS]))
    best = min(CANDIDATES, key=lambda names: tried[", ".join(names)])
    fitted_on = {
        "studies": [f"{s}: {c.relative_to(REPO)}" for s, _, c in STUDIES],
        "configurations": len(table),
        "left_out_too_short": int(short.sum()),
        "groups": int(len(set(groups))),
        "alpha": args.alpha,
        "how": "ridge per layer on standardised features; range = 10th/90th percentile of the "
        "errors with each map x profile instance left out; features: the set of the smallest such error",
        "held_out_mae_by_features": tried,
    }
    x = np.array([features(s, best) for s in stats])
    model, held_out = GainModel.fit(x, gains, groups, args.alpha, fitted_on, names=best)
    MODEL_FILE.write_text(model.to_json(), encoding="utf-8")
    out.mkdir(parents=True, exist_ok=True)
    for layer in LAYERS:
        table[f"{layer}_held_out"] = held_out[layer]
    table.to_csv(out / "training.csv", index=False)
    for name, mae in tried.items():
        print(f"features {name}: held-out MAE {mae:.4f}")
    for layer in LAYERS:
        y, yhat = gains[layer], held_out[layer]
        ok = np.isfinite(y) & np.isfinite(yhat)
        rho = spearmanr(y[ok], yhat[ok]).statistic
        print(
            f"{layer}: held-out MAE {np.abs(y[ok] - yhat[ok]).mean():.4f}, Spearman {rho:.3f}, "
            f"mean measured {y[ok].mean():+.4f}, n {ok.sum()}"
        )
    print(json.dumps(fitted_on))
    print(f"model: {MODEL_FILE}\ntable: {out / 'training.csv'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
