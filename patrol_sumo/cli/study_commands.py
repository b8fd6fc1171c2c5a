"""Studies: ``sweep`` (many runs, resumable) and ``report`` (tables and figures)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any


def cmd_sweep(args: argparse.Namespace) -> int:
    """``sweep DIR``: run a sweep's unfinished runs; exit 1 if any failed."""
    import dataclasses

    from tqdm import tqdm

    from patrol_sumo.sweep import load_sweep, prepare, run_sweep, sweep_folder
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
    executor = _executor(args, spec.timeout, spec.plugins)
    bar: Any = None

    def progress(ok: int, failed: int, total: int) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, unit="run", disable=args.no_progress or None, leave=False)
        bar.update(1)
        bar.set_postfix(failed=failed)

    command = "patrol-sumo " + " ".join(sys.argv[1:])
    where = [""]

    def started(total: int, todo: int, workers: str) -> None:
        where[0] = workers
        print(f"sweep {spec.name}: {total} runs, {total - todo} finished before, {todo} to do on {workers}")

    try:
        outcome = run_sweep(
            spec, executor, output=args.output, progress=progress, command=command, on_start=started
        )
    finally:
        if bar is not None:
            bar.close()
    per_run = outcome.wall_time / outcome.finished if outcome.finished else 0.0
    print(
        f"sweep {spec.name}: {outcome.total} runs, {outcome.skipped} already done, "
        f"{outcome.finished} finished, {outcome.failed} failed, {outcome.wall_time:.1f} s "
        f"({per_run:.2f} s per run on {where[0]})"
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


def cmd_plan(args: argparse.Namespace) -> int:
    """``plan DIR --target``: the smallest team meeting the target; exit 2 if no size in the range does."""
    from tqdm import tqdm

    from patrol_sumo.cli.main import parse_setting
    from patrol_sumo.errors import InputError, Problem
    from patrol_sumo.planning import plan

    bar: Any = None

    def on_round(total: int, todo: int, workers: str) -> None:
        nonlocal bar
        if bar is not None:
            bar.close()
        bar = tqdm(
            total=todo, unit="run", disable=True if args.no_progress or not todo else None, leave=False
        )
        bar.set_description(f"{todo} runs on {workers}")

    def progress(ok: int, failed: int, total: int) -> None:
        bar.update(1)

    def line(text: str) -> None:
        if bar is not None and not bar.disable:
            bar.write(text)
        else:
            print(text, flush=True)  # as it goes, also into a pipe or a log file

    try:
        result = plan(
            args.folder, args.target, teams=args.teams, strategies=args.strategies,
            replications=args.replications, confidence=args.confidence, output=args.output,
            executor=_executor(args, None, _given_plugins(args)), plugins=_given_plugins(args),
            overrides=dict(parse_setting(item) for item in args.set),
            on_line=line, progress=progress, on_round=on_round,
            command="patrol-sumo " + " ".join(sys.argv[1:]),
        )  # fmt: skip
    finally:
        if bar is not None:
            bar.close()
    for sentence in result.sentences.values():
        print(sentence + ".")
    if result.comparison:
        print(result.comparison)
    print(
        f"runs: {result.runs} for the search, {result.baseline_runs} without the fleet "
        f"({result.runs_now} run now; every size would take {result.brute_force_runs})"
    )
    print(f"plan: {result.folder / 'plan.md'}  {result.folder / 'plan.csv'}  {result.folder / 'plan.png'}")
    if not result.met:  # the target is out of reach in the range: say the best bound each strategy reached
        why = "; ".join(result.sentences.values())
        raise InputError([Problem("--target", args.target, why)])
    return 0


def _given_plugins(args: argparse.Namespace) -> tuple[str, ...]:
    """``--plugin`` as workers import it: a file by its absolute path (a worker may start elsewhere)."""
    return tuple(str(Path(p).resolve()) if p.endswith(".py") else p for p in args.plugin)


def _executor(args: argparse.Namespace, timeout: float | None, plugins: tuple[str, ...]) -> Any:
    """The executor ``--executor``, ``--jobs`` and ``--address`` ask for."""
    from patrol_sumo.sweep import EXECUTORS, RayExecutor

    cls = EXECUTORS[args.executor]
    if cls is RayExecutor:
        return RayExecutor(args.jobs, timeout, plugins, address=args.address)
    return cls(args.jobs, timeout, plugins)


def cmd_train(args: argparse.Namespace) -> int:
    """``train DIR``: CMA-ES over MNS's or SUNS's weights on the folder's runs; writes the weight file."""
    from tqdm import tqdm

    from patrol_sumo.train import Trainer, TrainingConfig, load_training_set

    world = {"graph": "graph", "libsumo": "sumo", "scenario": None}[args.backend]
    training = load_training_set(args.folder, world)
    config = TrainingConfig(
        network=args.strategy,
        out=args.out,
        budget=args.budget,
        seed=args.seed,
        population=args.population,
        sigma=args.sigma,
        start=args.start,
        folder=args.work,
    )
    bar = tqdm(unit="run", disable=args.no_progress or None, leave=False)

    def progress(done: int, batch: int) -> None:
        bar.update(1)

    executor = _executor(args, None, tuple(dict.fromkeys(training.plugins + _given_plugins(args))))
    trainer = Trainer(config, training, executor, progress)
    bar.total = trainer.planned_runs(args.resume)
    batch = trainer.population * len(training.runs)
    print(
        f"train {args.strategy}: {len(training.runs)} training runs per candidate, "
        f"{trainer.population} candidates per generation, budget {args.budget}, "
        f"on {executor.describe(batch)}"
    )
    try:
        outcome = trainer.run(resume=args.resume)
    finally:
        bar.close()
    from patrol_sumo.report.plots import training_curve

    png = training_curve(outcome.curve, config.work / "curve.png", args.strategy)
    resumed = f", resumed after generation {outcome.resumed_at}" if outcome.resumed_at else ""
    print(
        f"trained {args.strategy}: fitness {outcome.fitness:.4f} (1 = the starting weights) after "
        f"{outcome.evaluations} evaluations in {len(outcome.curve)} generations, "
        f"{outcome.wall_time_s:.0f} s{resumed}"
    )
    print(f'weights: {outcome.weights}  (strategy.params.weights = "{outcome.weights}")')
    print(f"curve: {png}")
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    """``report RESULTS``: Markdown, CSV tables and PNG figures from a sweep's dataset."""
    import json

    from patrol_sumo.errors import InputError
    from patrol_sumo.report.study import write_report
    from patrol_sumo.sweep.spec import SWEEP_FILE, load_sweep

    # [report] as sweep.toml says it now: an edited baseline needs no new run (the manifest's copy
    # is the sweep's as it last ran, for a sweep folder that is gone)
    report, report_from = None, ""
    manifest = args.results / "manifest.json"
    try:
        folder = json.loads(manifest.read_text(encoding="utf-8")).get("sweep_folder")
    except (OSError, ValueError, AttributeError):  # no manifest, or not one: the report says so itself
        folder = None
    if folder and (Path(folder) / SWEEP_FILE).is_file():
        try:
            report = load_sweep(Path(folder)).report
            report_from = f"from {Path(folder) / SWEEP_FILE} as it is now"
        except InputError as exc:  # a sweep.toml that no longer loads: the manifest's copy, and why
            report_from = f"from the manifest (as the sweep last ran): {exc.problems[0]}"
    elif folder:
        report_from = f"from the manifest (as the sweep last ran; {folder} is gone)"
    out = write_report(args.results, args.output, report, report_from)
    print(f"report: {out / 'report.md'}")
    return 0


def cmd_diagnose(args: argparse.Namespace) -> int:
    """``diagnose DIR``: a lazy pilot's statistics and each belief layer's predicted gain over lazy."""
    import json

    from tqdm import tqdm

    from patrol_sumo.cli.main import parse_setting
    from patrol_sumo.diagnosis import diagnose
    from patrol_sumo.plugins import import_plugins
    from patrol_sumo.scenario import load_scenario

    import_plugins(args.plugin)
    overrides = dict(parse_setting(item) for item in args.set)
    sc = load_scenario(args.scenario, overrides, origins={k: ("--set", k) for k in overrides})
    pilot = args.duration or sc.duration
    bar = tqdm(total=pilot, unit="s", disable=args.no_progress or args.json or None, leave=False)
    bar.set_description(f"pilot of {sc.name}")

    def progress(t: float) -> None:
        bar.update(min(t, pilot) - bar.n)

    try:
        found = diagnose(sc, args.duration, backend=args.backend, progress=progress)
    finally:
        bar.close()
    if args.json:
        print(json.dumps(found.as_dict(), indent=2))
        return 0
    if not found.dynamics:
        print(f"{sc.name}: {' '.join(found.sentences)}")
        return 0
    s = found.statistics
    print(
        f"{sc.name}: a {s.pilot_seconds:,.0f} s pilot ({sc.strategy.name}, {sc.team.size} agents, lazy) "
        f"took {found.wall_seconds:.1f} s"
    )
    rows = [
        (
            "mean_edge_correlation",
            f"{s.mean_edge_correlation:.3f}",
            "mean pairwise correlation of edge times",
        ),
        ("dynamics_timescale", f"{s.dynamics_timescale:,.0f} s", "lag where autocorrelation falls below 1/e"),
        ("revisit_interval", f"{s.revisit_interval:,.0f} s", "between the team's trips over one edge"),
        ("timescale_to_revisit", f"{s.timescale_to_revisit:.2f}", "above 1: a sighting outlives the revisit"),
        ("rank_stability", f"{s.rank_stability:.2f}", "Kendall tau of edge times one revisit apart"),
        ("route_spread", f"{s.route_spread:.2f}", "coefficient of variation of free-flow times"),
        (
            "revisit_autocorrelation",
            f"{s.revisit_autocorrelation:.2f}",
            "an edge's autocorrelation one revisit on",
        ),
        ("dynamics_amplitude", f"{s.dynamics_amplitude:.2f}", "an edge's coefficient of variation over time"),
    ]
    for name, value, what in rows:
        print(f"  {name:<23} {value:>9}   {what}")
    print(
        "predicted gain over lazy (share of lazy's mean idleness saved; range: the model's held-out errors):"
    )
    for layer, g in found.predicted_gain.items():
        print(f"  {layer:<16} {g.gain:+7.1%}  [{g.low:+.1%}, {g.high:+.1%}]")
    print(f"recommended belief: {found.recommended_belief}")
    for sentence in found.sentences:
        print(f"- {sentence}")
    return 0
