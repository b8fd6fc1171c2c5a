"""Studies: ``sweep`` (many runs, resumable) and ``report`` (tables and figures)."""

from __future__ import annotations

import argparse
import sys
from typing import Any


def cmd_sweep(args: argparse.Namespace) -> int:
    """``sweep DIR``: run a sweep's unfinished runs; exit 1 if any failed."""
    import dataclasses

    from tqdm import tqdm

    from patrol_sumo.sweep import EXECUTORS, RayExecutor, load_sweep, prepare, run_sweep, sweep_folder
    from patrol_sumo.sweep.spec import in_the_graph_world
    from patrol_sumo.sweep.work import results_folder

    spec = load_sweep(args.folder)
    if args.backend == "graph":
        spec = in_the_graph_world(spec)
    if args.timeout is not None:
        spec = dataclasses.replace(spec, timeout=args.timeout)
    folder = sweep_folder(spec, args.output)
    if args.dry_run:
        runs = prepare(spec)
        done = sum((results_folder(folder / "runs", r) / "summary.json").exists() for r in runs)
        for r in runs:
            print(f"{r.key}  " + " ".join(f"{k}={v}" for k, v in r.task.factors.items()))
        print(f"{len(runs)} runs, {done} finished, {len(runs) - done} to do -> {folder}")
        return 0
    cls = EXECUTORS[args.executor]
    executor = (
        RayExecutor(args.jobs, spec.timeout, spec.plugins, address=args.address)
        if cls is RayExecutor
        else cls(args.jobs, spec.timeout, spec.plugins)
    )
    bar: Any = None

    def progress(ok: int, failed: int, total: int) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, unit="run", disable=args.no_progress or None, leave=False)
        bar.update(1)
        bar.set_postfix(failed=failed)

    command = "patrol-sumo " + " ".join(sys.argv[1:])
    try:
        outcome = run_sweep(spec, executor, output=args.output, progress=progress, command=command)
    finally:
        if bar is not None:
            bar.close()
    per_run = outcome.wall_time / outcome.finished if outcome.finished else 0.0
    print(
        f"sweep {spec.name}: {outcome.total} runs, {outcome.skipped} already done, "
        f"{outcome.finished} finished, {outcome.failed} failed, {outcome.wall_time:.1f} s "
        f"({per_run:.2f} s per run with {args.jobs} jobs)"
    )
    print(f"results: {outcome.folder / 'runs.parquet'}")
    if outcome.failed:
        from patrol_sumo.sweep.runner import grouped_errors

        for line in grouped_errors(outcome.errors):
            print(f"failed: {line}", file=sys.stderr)
        print(
            f"failures: {outcome.folder / 'failures'} (each with its traceback; rerun to retry them)",
            file=sys.stderr,
        )
        return 1
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    """``report RESULTS``: Markdown, CSV tables and PNG figures from a sweep's dataset."""
    from patrol_sumo.report.study import write_report

    out = write_report(args.results, args.output)
    print(f"report: {out / 'report.md'}")
    return 0
