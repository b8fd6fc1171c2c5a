"""Write a run's results folder atomically: ``<root>/<scenario>/<run-id>/``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from patrol_sumo.atomic import atomic_directory
from patrol_sumo.run.runner import RunResult


def _json(data: Any) -> str:
    return json.dumps(data, indent=2, sort_keys=True, default=str) + "\n"


def write_run(result: RunResult, root: Path, *, plot: bool = False) -> Path:
    """Write ``config.json``, ``manifest.json``, ``summary.json``, ``visits.parquet``, ``idleness.parquet``.

    The folder is filled beside its final place and renamed into it, so a reader never sees a
    half-written run; an earlier run with the same id is replaced whole.

    Args:
        result: The run.
        root: Results root (``results``).
        plot: Also write ``idleness.png``.

    Returns:
        The run folder.
    """
    final = root / result.scenario.name / result.run_id
    with atomic_directory(final) as tmp:
        (tmp / "config.json").write_text(_json(result.scenario.to_dict()), encoding="utf-8")
        (tmp / "manifest.json").write_text(_json(result.manifest), encoding="utf-8")
        (tmp / "summary.json").write_text(_json(result.summary), encoding="utf-8")
        result.visits.to_parquet(tmp / "visits.parquet", index=False)
        result.idleness.to_parquet(tmp / "idleness.parquet", index=False)
        if result.profile is not None:
            result.profile.save(tmp / "profile.parquet")
        if len(result.weights):
            result.weights.to_parquet(tmp / "weights.parquet", index=False)
        if plot and len(result.weights):
            from patrol_sumo.report.plots import plot_weights

            plot_weights(
                result.weights, tmp / "weights.png", title=f"{result.scenario.name} · {result.run_id}"
            )
        if plot:
            from patrol_sumo.report.plots import plot_idleness

            plot_idleness(
                result.idleness, tmp / "idleness.png", title=f"{result.scenario.name} · {result.run_id}"
            )
    return final
