"""Run a sweep: skip what is finished, stream each result to disk, record failures, build the dataset."""

from __future__ import annotations

import json
import logging
import re
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import pandas as pd

import patrol_sumo
from patrol_sumo.atomic import atomic_path, write_text_atomic
from patrol_sumo.plugins import recorded_from
from patrol_sumo.run.manifest import environment_manifest
from patrol_sumo.run.results import write_run
from patrol_sumo.run.runner import RunResult
from patrol_sumo.sweep.executors import Executor, LocalExecutor
from patrol_sumo.sweep.spec import SweepSpec, column_of, flat_value
from patrol_sumo.sweep.work import PreparedRun, RunWritten, prepare, results_folder

log = logging.getLogger("patrol_sumo.sweep")

DATASET = "runs.parquet"


@dataclass
class SweepOutcome:
    """What a sweep invocation did.

    Attributes:
        folder: The sweep's results folder.
        total: Runs in the sweep.
        skipped: Runs already finished before this invocation.
        finished: Runs finished now.
        failed: Runs that failed now (recorded in ``failures/``, each with its traceback).
        wall_time: Seconds this invocation took.
        errors: Each failed run's one-line error, by run key.
    """

    folder: Path
    total: int
    skipped: int
    finished: int
    failed: int
    wall_time: float
    errors: dict[str, str] = field(default_factory=dict)


def sweep_folder(spec: SweepSpec, output: Path | None = None) -> Path:
    """``<output>/<sweep name>``."""
    return (output if output is not None else spec.output) / spec.name


def _clean_partial(runs_dir: Path) -> None:
    """Remove what an interrupted write left (hidden temp folders of :func:`atomic_directory`)."""
    if not runs_dir.exists():
        return
    for d in runs_dir.glob("*/.*.tmp"):
        shutil.rmtree(d, ignore_errors=True)
    for d in runs_dir.glob("*/.*.old"):
        shutil.rmtree(d, ignore_errors=True)


def run_sweep(
    spec: SweepSpec,
    executor: Executor,
    *,
    output: Path | None = None,
    progress: Callable[[int, int, int], None] | None = None,
    command: str = "",
    on_start: Callable[[int, int, str], None] | None = None,
    runs: list[PreparedRun] | None = None,
) -> SweepOutcome:
    """Run every unfinished run of ``spec`` and rebuild the sweep's dataset.

    Args:
        spec: The sweep.
        executor: Where runs execute.
        output: Results root (default: the sweep's ``output``).
        progress: Called with (done, failed, to do) after each run of this invocation.
        command: The command line, for the manifest.
        on_start: Called once the runs are known, before any starts: with the runs in the sweep,
            the runs to do and where they go (``"8 local workers"``, ``"24 Ray actors on 3 nodes"``).
        runs: The sweep's runs, prepared already (:func:`~patrol_sumo.sweep.work.prepare`); default:
            prepared here.

    Returns:
        Counts and wall time of this invocation.
    """
    t0 = time.perf_counter()
    started = datetime.now(UTC)
    folder = sweep_folder(spec, output)
    runs_dir, fail_dir = folder / "runs", folder / "failures"
    runs = prepare(spec) if runs is None else runs
    _clean_partial(runs_dir)
    todo = [r for r in runs if not (results_folder(runs_dir, r) / "summary.json").exists()]
    skipped = len(runs) - len(todo)
    log.info("sweep %s: %d runs, %d finished before, %d to do", spec.name, len(runs), skipped, len(todo))
    counts = {"ok": 0, "failed": 0}
    errors: dict[str, str] = {}

    def on_done(run: PreparedRun, result: RunResult | RunWritten | None, error: str | None) -> None:
        record = fail_dir / f"{run.name}--{run.run_id}.json"
        if result is not None:
            if not isinstance(result, RunWritten):  # a worker that cannot reach our disk sent it
                write_run(result, runs_dir)
            record.unlink(missing_ok=True)
            counts["ok"] += 1
        else:
            line, _, trace = (error or "failed").partition("\n")
            if not line.startswith(f"run {run.key}"):  # every failed run's line says which run it was
                line = f"run {run.key}: {line}"
            errors[run.key] = line
            doc = {
                "key": run.key,
                "factors": run.task.factors,
                "error": line,
                "at": datetime.now(UTC).isoformat(),
                **({"traceback": trace} if trace else {}),
            }
            write_text_atomic(record, json.dumps(doc, indent=2, default=str))
            counts["failed"] += 1
        if progress is not None:
            progress(counts["ok"], counts["failed"], len(todo))

    with executor:  # connected (a Ray cluster) once, for the count and the runs
        workers = executor.workers_for(len(todo))
        if on_start is not None:
            on_start(len(runs), len(todo), executor.describe(len(todo)))
        if todo:
            if isinstance(executor, LocalExecutor):  # workers on this machine write their own folders
                executor.write_to = runs_dir
            executor.run(todo, on_done)
    write_dataset(runs, runs_dir, fail_dir, folder)
    wall = time.perf_counter() - t0
    manifest = environment_manifest() | {
        "sweep": spec.name,
        "sweep_folder": str(spec.folder),
        "command": command,
        "package_version": patrol_sumo.__version__,
        "executor": type(executor).__name__,
        "jobs": workers,
        "runs": len(runs),
        "skipped": skipped,
        "finished": counts["ok"],
        "failed": counts["failed"],
        "started_at": started.isoformat(),
        "finished_at": datetime.now(UTC).isoformat(),
        "wall_time_s": wall,
        "factors": spec.factors(),  # what the report compares, and in which order
        "report": spec.report,
        "plugins": recorded_from(spec.plugins, folder),  # relative to the results folder
    }
    write_text_atomic(folder / "manifest.json", json.dumps(manifest, indent=2, default=str))
    return SweepOutcome(folder, len(runs), skipped, counts["ok"], counts["failed"], wall, errors)


def grouped_errors(errors: dict[str, str], show: int = 3) -> list[str]:
    """One line per kind of failure: the first run's error, and how many runs failed alike.

    Errors alike differ only in their numbers (times, vertices, run ids), e.g. the same plug-in
    bug in every run of a sweep.
    """
    groups: dict[str, list[tuple[str, str]]] = {}
    for key, line in errors.items():
        shape = re.sub(r"[0-9a-f]{8}\b|\d+(\.\d+)?", "#", line)
        groups.setdefault(shape, []).append((key, line))
    out = []
    for items in sorted(groups.values(), key=len, reverse=True):
        first = items[0][1]
        if len(items) == 1:
            out.append(first)
            continue
        keys = [k for k, _ in items[1:]]
        more = f" and {len(keys) - show} more" if len(keys) > show else ""
        out.append(f"{first} (and {len(keys)} more runs alike: {', '.join(keys[:show])}{more})")
    return out


_flat = flat_value  # the dataset's cells (tools/check_study.py matches rows with it)


def write_dataset(runs: list[PreparedRun], runs_dir: Path, fail_dir: Path, folder: Path) -> pd.DataFrame:
    """One row per run: part, scenario, every factor, the seed, status, metrics and wall time.

    Written as ``runs.parquet`` with ``runs.csv`` beside it (both atomically).
    """
    rows = []
    for r in runs:
        row: dict[str, Any] = {"part": r.task.part, "scenario": r.name, "run_id": r.run_id}
        row |= {column_of(k): _flat(v) for k, v in r.task.factors.items()}
        summary_file = results_folder(runs_dir, r) / "summary.json"
        failure = fail_dir / f"{r.name}--{r.run_id}.json"
        if summary_file.exists():
            summary = json.loads(summary_file.read_text(encoding="utf-8"))
            manifest = json.loads((summary_file.parent / "manifest.json").read_text(encoding="utf-8"))
            row |= {"status": "ok", "error": None}
            row |= {k: _flat(v) for k, v in summary.items() if k not in row or k in ("strategy", "belief")}
            row["wall_time_s"] = manifest.get("wall_time_s")
        elif failure.exists():
            row |= {"status": "failed", "error": json.loads(failure.read_text(encoding="utf-8"))["error"]}
        else:
            row |= {"status": "missing", "error": None}
        rows.append(row)
    df = pd.DataFrame(rows)
    with atomic_path(folder / DATASET) as tmp:
        df.to_parquet(tmp, index=False)
    with atomic_path(folder / "runs.csv") as tmp:
        df.to_csv(tmp, index=False)
    return df
