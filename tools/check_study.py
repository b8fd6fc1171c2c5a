"""Re-run runs of a committed study and compare their metrics with its ``runs.csv``.

Runs are matched to rows by their part, scenario and factor values (not by run id, which changes
when an input's path or content does), re-run in this process, and every metric of the row except
the wall time is compared exactly. It exits 1 if any metric differs.

    .venv/bin/python tools/check_study.py scenarios/synthetic/paper-constructed \\
        results/paper-constructed/runs.csv --sample 20 --seed 1
    .venv/bin/python tools/check_study.py SWEEP_DIR RUNS_CSV --all --jobs 2
"""

from __future__ import annotations

import argparse
import math
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

NOT_COMPARED = {"wall_time_s", "run_id", "status", "error"}


def _row_of(table: pd.DataFrame, part: str, scenario: str, factors: dict[str, Any]) -> pd.Series | None:
    """The one row of ``table`` with this part, scenario and factor values, or ``None``."""
    from patrol_sumo.sweep.runner import _flat
    from patrol_sumo.sweep.spec import column_of

    mask = (table["part"] == part) & (table["scenario"] == scenario)
    for k, v in factors.items():
        col = column_of(k)
        if col not in table.columns:
            return None
        mask &= table[col].astype(str).str.removesuffix(".0") == str(_flat(v))
    found = table[mask]
    return found.iloc[0] if len(found) == 1 else None


def _run(run: Any) -> dict[str, Any]:
    """Re-run one prepared run (in a worker process) and return its summary."""
    from patrol_sumo.sweep.work import execute

    result = execute(run)  # no write_to: the result comes back
    return dict(result.summary)  # type: ignore[union-attr]


def _parsed(text: str) -> Any:
    """A dataset cell read back as the number it holds (text otherwise; empty as ``None``)."""
    if text == "":
        return None
    try:
        return float(text)
    except ValueError:
        return text


def _same(ours: Any, stored: str) -> bool:
    """Whether a re-run summary value equals the dataset's text for it (CSV: empty for none)."""
    if ours is None or (isinstance(ours, float) and math.isnan(ours)):
        return stored in ("", "nan")
    if isinstance(ours, list | tuple):
        return ",".join(str(x) for x in ours) == stored
    if isinstance(ours, bool):
        return str(ours) == stored
    if isinstance(ours, int | float):
        return stored != "" and float(stored) == float(ours)
    return str(ours) == stored


def main(argv: list[str] | None = None) -> int:
    """Compare re-run metrics with a study's dataset."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", type=Path, help="the folder holding sweep.toml")
    ap.add_argument("runs_csv", type=Path, help="the study's runs.csv")
    which = ap.add_mutually_exclusive_group(required=True)
    which.add_argument("--sample", type=int, help="re-run this many runs drawn at random")
    which.add_argument("--all", action="store_true", help="re-run every run")
    which.add_argument(
        "--dataset",
        type=Path,
        help="compare a finished sweep's runs.parquet instead of re-running (every row)",
    )
    ap.add_argument("--seed", type=int, default=1, help="seed of the sample draw")
    ap.add_argument(
        "--new-runs-ok",
        action="store_true",
        help="the sweep has grown since runs.csv: compare the runs it has rows for (every row must match)",
    )
    ap.add_argument("--jobs", type=int, default=1, help="worker processes")
    args = ap.parse_args(argv)

    from patrol_sumo.sweep.spec import load_sweep
    from patrol_sumo.sweep.work import prepare

    runs = prepare(load_sweep(args.sweep))
    table = pd.read_csv(args.runs_csv, dtype=str, keep_default_na=False)
    indices = list(range(len(runs)))
    if args.sample is not None:
        rng = np.random.default_rng(np.random.SeedSequence(args.seed))
        indices = sorted(rng.choice(len(runs), size=min(args.sample, len(runs)), replace=False).tolist())
    rows = {i: _row_of(table, runs[i].task.part, runs[i].name, runs[i].task.factors) for i in indices}
    unmatched = [i for i, row in rows.items() if row is None]
    if unmatched and args.new_runs_ok:
        indices = [i for i in indices if rows[i] is not None]
        new = len(unmatched)
        print(
            f"{new} runs of the sweep are new (no row in {args.runs_csv}); comparing the other {len(indices)}"
        )
        if args.sample is None and len(indices) != len(table):
            print(f"error: {args.runs_csv}: {len(table) - len(indices)} rows match no run", file=sys.stderr)
            return 2
    elif unmatched:
        print(f"error: {args.runs_csv}: {len(unmatched)} runs have no single matching row", file=sys.stderr)
        return 2
    if args.dataset is not None:
        done = pd.read_parquet(args.dataset)
        done = done.astype(str).replace({"None": "", "nan": ""})
        summaries = []
        for i in indices:
            row = _row_of(done, runs[i].task.part, runs[i].name, runs[i].task.factors)
            if row is None:
                print(f"error: {args.dataset}: no row for run {runs[i].key}", file=sys.stderr)
                return 2
            summaries.append({k: _parsed(v) for k, v in row.items()})
    else:
        with ProcessPoolExecutor(max_workers=args.jobs) as pool:
            summaries = list(pool.map(_run, [runs[i] for i in indices]))
    bad = 0
    for i, summary in zip(indices, summaries, strict=True):
        r, row = runs[i], rows[i]
        assert row is not None
        diffs = [
            f"{c}: {summary[c]!r} != {row[c]!r}"
            for c in table.columns
            if c in summary and c not in NOT_COMPARED and not _same(summary[c], row[c])
        ]
        where = ", ".join(f"{k}={v}" for k, v in r.task.factors.items())
        status = "same" if not diffs else "DIFFERS " + "; ".join(diffs[:3])
        print(f"{r.name} {r.task.part} [{where}] mean_idleness={summary['mean_idleness']!r}: {status}")
        bad += bool(diffs)
    print(f"{len(indices) - bad} of {len(indices)} runs identical (every metric but wall time)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
