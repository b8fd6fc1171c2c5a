"""What a sweep runs: tasks resolved into scenarios with stable ids, and the code a worker executes."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from patrol_sumo.catalog import default_catalog
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.run import run_scenario
from patrol_sumo.run.runner import RunResult, run_id
from patrol_sumo.scenario import load_scenario
from patrol_sumo.sweep.spec import SweepSpec, Task, expand, resolve_start_set

log = logging.getLogger("patrol_sumo.sweep")


@dataclass(frozen=True)
class PreparedRun:
    """A task checked against its scenario, with the run's stable id.

    Attributes:
        task: The task.
        overrides: The final scenario overrides (start sets resolved).
        name: The scenario's name (its results folder).
        run_id: The run's stable id (its config hash).
    """

    task: Task
    overrides: dict[str, Any]
    name: str
    run_id: str

    @property
    def key(self) -> str:
        """``<scenario name>/<run id>``: where the run's results go, unique in a sweep."""
        return f"{self.name}/{self.run_id}"


def import_plugins(modules: tuple[str, ...]) -> None:
    """Import plug-in modules (they register strategies, beliefs or dynamics sources)."""
    from patrol_sumo.plugins import import_plugins as load

    load(modules, where="sweep.plugins")


def prepare(spec: SweepSpec) -> list[PreparedRun]:
    """Expand, validate and identify every run; duplicates (same resolved config) are kept once.

    Raises:
        InputError: Every problem of every run, each prefixed with its factor values.
    """
    runs: dict[str, PreparedRun] = {}
    for pr in identify(expand(spec), spec.plugins):
        if pr.key in runs:
            log.info(
                "runs %s and %s are the same configuration; kept once",
                runs[pr.key].task.factors,
                pr.task.factors,
            )
            continue
        runs[pr.key] = pr
    return list(runs.values())


def identify(tasks: list[Task], plugins: tuple[str, ...] = ()) -> list[PreparedRun]:
    """Validate each task against its scenario and give it its run id (one per task, duplicates too).

    Raises:
        InputError: Every problem of every task, each prefixed with its factor values.
    """
    import_plugins(plugins)
    cat = default_catalog()  # once for every run
    out: list[PreparedRun] = []
    problems: list[Problem] = []
    for task in tasks:
        try:
            task = _with_starts(task, cat)
            sc = load_scenario(task.folder, task.overrides, origins=task.origins, catalog=cat)
        except InputError as exc:
            where = ", ".join(f"{k}={v}" for k, v in task.factors.items())
            problems += [
                Problem(p.file, p.key, f"{p.message}{_hint(p)} (in the run {where})") for p in exc.problems
            ]
            continue
        out.append(PreparedRun(task, task.overrides, sc.name, run_id(sc)))
    if problems:
        raise InputError(grouped_problems(problems))
    return out


def _hint(problem: Problem) -> str:
    """What to do about a problem a sweep's ``fixed`` key made in some of its runs."""
    key = problem.key.split("fixed.", 1)[-1] if "fixed." in problem.key else ""
    if key.startswith(("strategy.params.", "belief.params.")) and "unknown parameter" in problem.message:
        return (
            "; a fixed key reaches every run: give one strategy's or belief's parameter a [[part]] of its own"
        )
    return ""


#: How many problems a sweep's refusal lists before it says how many more there are.
SHOWN_PROBLEMS = 50


def grouped_problems(problems: list[Problem], limit: int = SHOWN_PROBLEMS) -> list[Problem]:
    """Problems that differ only in the run they were found in, once each with a count; cut at ``limit``.

    A factor's typo is in every run with it: said once, ``(in 24 runs, e.g. the run …)``.
    """
    groups: dict[tuple[str, str, str], list[str]] = {}
    for p in problems:
        message, sep, run = p.message.rpartition(" (in the run ")
        groups.setdefault((p.file, p.key, message if sep else p.message), []).append(
            run.removesuffix(")") if sep else ""
        )
    out = []
    for (file, key, message), runs in groups.items():
        if len(runs) == 1:
            out.append(Problem(file, key, f"{message} (in the run {runs[0]})" if runs[0] else message))
        else:
            out.append(Problem(file, key, f"{message} (in {len(runs)} runs, e.g. the run {runs[0]})"))
    if len(out) > limit:
        rest = len(out) - (limit - 1)
        out = [*out[: limit - 1], Problem(out[0].file, "", f"and {rest} more problems")]
    return out


def _with_starts(task: Task, cat: Any) -> Task:
    if "start_set" not in task.factors:
        return task
    sc = load_scenario(task.folder, task.overrides | {"team.starts": None}, origins=task.origins, catalog=cat)
    graph = sc.patrol_graph().graph
    return resolve_start_set(task, graph.name, graph.n, sc.team.size)


@dataclass(frozen=True)
class RunWritten:
    """A run a worker finished and wrote itself (the driver then only counts it).

    Attributes:
        folder: Its results folder.
    """

    folder: Path


def execute(
    run: PreparedRun, plugins: tuple[str, ...] = (), write_to: Path | None = None
) -> RunResult | RunWritten:
    """Run one prepared run (in a worker process); with ``write_to``, write its folder there too.

    Writing in the worker spares the driver (one process for the whole sweep) the results of every
    run, and the pipe their tables; the folder is written atomically, as the driver would.
    """
    import_plugins(plugins)
    sc = load_scenario(run.task.folder, run.overrides, origins=run.task.origins)
    result = run_scenario(sc)
    if write_to is None:
        return result
    from patrol_sumo.run.results import write_run

    return RunWritten(write_run(result, write_to))


def results_folder(root: Path, run: PreparedRun) -> Path:
    """Where a finished run's folder is."""
    return root / run.name / run.run_id
