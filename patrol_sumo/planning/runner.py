"""``plan``: the smallest team meeting a target, searched with ordinary sweep runs.

Each round asks every strategy's :class:`~patrol_sumo.planning.search.TeamSearch` for its next team
size and replications, runs them as one sweep (``<OUT>/runs/…``, ``<OUT>/runs.parquet``: the same
run ids, folders and dataset as ``patrol-sumo sweep``), and tells the searches the metric of each
run. A run already done (by this plan, a killed one, or another plan into the same folder) is
not run again, so a plan resumes where it stopped. With background traffic the same windows and
seeds run once more without the fleet (``team.size = 0``) for the cost to the other vehicles.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from patrol_sumo.errors import InputError, Problem, SimulationError
from patrol_sumo.planning.search import FIRST_REPLICATIONS, TeamSearch
from patrol_sumo.planning.target import Target, check_confidence, parse_target, parse_teams, run_value
from patrol_sumo.scenario import load_scenario
from patrol_sumo.sweep.executors import Executor, LocalExecutor
from patrol_sumo.sweep.runner import grouped_errors, run_sweep
from patrol_sumo.sweep.spec import Part, SweepSpec, column_of, expand, load_sweep
from patrol_sumo.sweep.work import PreparedRun, identify, results_folder

log = logging.getLogger("patrol_sumo.planning")

#: Replications of a size unless asked otherwise.
REPLICATIONS = 5
#: One-sided confidence of the bound unless asked otherwise.
CONFIDENCE = 0.95
#: A sweep's factors the plan sets itself: the team, and what makes a replication.
PLAN_KEYS = ("team.size", "team.starts", "start_set", "scenario.seed")


class PlanRunsError(SimulationError):
    """Runs of a plan failed: the plan stops (exit status 1, as a sweep; a rerun retries them and goes on)."""


@dataclass(frozen=True)
class Curve:
    """One answer a plan gives: a strategy, and the other factors of a sweep at one level each.

    Attributes:
        label: How tables name it (``"sebs"``, ``"sebs, belief=decay"``).
        strategy: The strategy's name.
        factors: Dotted scenario keys (and ``scenario``) set for every run of it.
        fixed: The sweep part's fixed keys.
        replicate: The factor that makes replication r: ``start_set`` or ``scenario.seed``.
        levels: That factor's value for replication 1, 2, …
    """

    label: str
    strategy: str
    factors: dict[str, Any]
    fixed: dict[str, Any]
    replicate: str
    levels: tuple[Any, ...]

    def part(self, size: int, reps: int) -> Part:
        """The sweep part of ``reps`` replications of ``size`` cars."""
        factors = {k: [v] for k, v in self.factors.items()} | {
            "team.size": [size],
            self.replicate: list(self.levels[:reps]),
        }
        return Part(f"{self.label} n={size}", factors, self.fixed | self._starts)

    def baseline(self) -> Part:
        """The same windows and seeds with no fleet (one run per seed; one run if only starts vary)."""
        factors = {k: [v] for k, v in self.factors.items() if k != "strategy.name"} | {"team.size": [0]}
        if self.replicate == "scenario.seed":
            factors["scenario.seed"] = list(self.levels)
        return Part(f"baseline {self.baseline_key}", factors, self.fixed | {"team.starts": None})

    @property
    def baseline_key(self) -> str:
        """What the curve's traffic depends on (curves of other strategies share their baseline)."""
        rest = {k: v for k, v in self.factors.items() if k != "strategy.name"}
        return json.dumps([rest, self.fixed], sort_keys=True, default=str)

    @property
    def _starts(self) -> dict[str, Any]:
        # a replication by seed draws its starts from the seed (a team of another size needs others)
        return {"team.starts": None} if self.replicate == "scenario.seed" else {}


@dataclass
class PlanResult:
    """What a plan found.

    Attributes:
        folder: The plan's folder (``plan.csv``, ``plan.md``, ``plan.png``, ``runs/``).
        target: The target.
        confidence: The one-sided confidence of the bounds.
        replications: Replications of a decided size.
        teams: The range of team sizes searched.
        table: One row per strategy and team size tried (``plan.csv``).
        runs_table: One row per run of the search: its replication, seed (or start set), run id,
            metric and costs (``plan_runs.csv``).
        answers: The answer per curve (strategy): the smallest size meeting the target, or ``None``.
        sentences: The answer per curve in one sentence.
        comparison: Which curve needs the fewest cars (paired at a tie); ``None`` for one curve.
        runs: Runs the plan's searches used (baselines not counted).
        baseline_runs: Runs without the fleet, for the cost to traffic.
        runs_now: Runs this invocation ran (the rest were done before).
        brute_force_runs: Runs a sweep of every size would take: sizes × replications × curves.
    """

    folder: Path
    target: Target
    confidence: float
    replications: int
    teams: tuple[int, int]
    table: pd.DataFrame
    runs_table: pd.DataFrame
    answers: dict[str, int | None]
    sentences: dict[str, str]
    comparison: str | None
    runs: int
    baseline_runs: int
    runs_now: int
    brute_force_runs: int
    searches: dict[str, TeamSearch] = field(default_factory=dict, repr=False)

    @property
    def answer(self) -> str:
        """The whole answer: each curve's sentence, then which needs the fewest cars."""
        return " ".join(
            [*(f"{s}." for s in self.sentences.values()), *([self.comparison] if self.comparison else [])]
        )

    @property
    def met(self) -> bool:
        """Whether some curve meets the target in the range."""
        return any(a is not None for a in self.answers.values())


@dataclass
class _Source:
    """What a plan's folder gives: where its runs come from and the curves it answers for."""

    folder: Path
    name: str
    scenarios: dict[str, Path]
    curves: list[Curve]
    vertices: int
    plugins: tuple[str, ...]
    timeout: float | None


def _folder_of(scenarios: dict[str, Path], factors: dict[str, Any]) -> Path:
    """The scenario folder a curve's factors pick (a sweep's ``scenario`` factor, else its only one)."""
    return scenarios[factors["scenario"]] if "scenario" in factors else next(iter(scenarios.values()))


def _keys(fixed: dict[str, Any], factors: dict[str, Any]) -> dict[str, Any]:
    """The scenario keys a curve sets: its part's fixed keys and its factors (not ``scenario``, a folder)."""
    return {k: v for k, v in (fixed | factors).items() if k != "scenario"}


def _label(strategy: str, factors: dict[str, Any], varied: set[str]) -> str:
    """``sebs``, or ``sebs, belief=decay`` where a sweep varies more than the strategy."""
    return ", ".join([strategy, *(f"{column_of(k)}={v}" for k, v in factors.items() if k in varied)])


def _source(
    folder: Path,
    strategies: Sequence[str] | None,
    replications: int,
    plugins: Sequence[str],
    overrides: dict[str, Any],
) -> _Source:
    """The curves of a scenario folder (one per strategy) or of a sweep folder (its other factors too)."""
    from patrol_sumo.plugins import import_plugins

    folder = Path(folder)
    import_plugins(plugins)
    set_origins = {k: ("--set", k) for k in overrides}
    if (folder / "scenario.toml").is_file():
        scenarios = {folder.resolve().name: folder.resolve()}
        bases: list[tuple[dict[str, Any], dict[str, Any], str, str]] = [
            ({}, dict(overrides), "scenario.seed", "")
        ]
        name, timeout = load_scenario(folder, overrides, origins=set_origins).name, None
        sweep_plugins: tuple[str, ...] = ()
    elif (folder / "sweep.toml").is_file():
        spec = load_sweep(folder)
        scenarios, sweep_plugins, timeout, name = spec.scenarios, spec.plugins, spec.timeout, spec.name
        import_plugins(sweep_plugins, where="sweep.plugins")
        by_start_set = any("start_set" in p.factors for p in spec.parts)
        parts = {p.name: p for p in spec.parts}
        bases = []
        for task in expand(spec):
            kept = {
                k: v
                for k, v in task.factors.items()
                if k not in PLAN_KEYS and not (strategies and k == "strategy.name")
            }
            fixed = parts[task.part].fixed | overrides
            if not any(b[0] == kept and b[1] == fixed for b in bases):
                bases.append((kept, fixed, "start_set" if by_start_set else "scenario.seed", task.part))
    else:
        raise InputError(
            [Problem(str(folder), "", "expected a scenario folder (scenario.toml) or a sweep folder")]
        )
    varied = {
        k
        for b in bases
        for k in b[0]
        if k != "strategy.name" and len({json.dumps(x[0].get(k), default=str) for x in bases}) > 1
    }
    curves: list[Curve] = []
    vertices = 0
    for factors, fixed, replicate, part in bases:
        where = _folder_of(scenarios, factors)
        keys = _keys(fixed, factors)
        named_strategies: list[str | None] = list(strategies) if strategies else [None]
        for strategy in named_strategies:
            if strategy:
                keys["strategy.name"] = strategy
            origins = set_origins | ({"strategy.name": ("--strategies", "strategy.name")} if strategy else {})
            sc = load_scenario(where, keys | {"team.starts": None}, origins=origins)
            vertices = max(vertices, sc.patrol_graph().graph.n)
            named = factors | {"strategy.name": sc.strategy.name}
            levels = tuple(range(1, replications + 1))
            if replicate == "scenario.seed":
                levels = tuple(sc.seed + i for i in range(replications))
            label = _label(sc.strategy.name, factors, varied)
            if any(c.label == label for c in curves):  # parts that differ in their fixed keys only
                label += f", part={part}"
            curves.append(Curve(label, sc.strategy.name, named, dict(fixed), replicate, levels))
    return _Source(
        folder.resolve(), name, scenarios, curves, vertices, tuple(plugins) + sweep_plugins, timeout
    )


def plan(
    scenario: Path | str,
    target: Target | str,
    *,
    teams: tuple[int, int] | str | None = None,
    strategies: Sequence[str] | str | None = None,
    replications: int = REPLICATIONS,
    confidence: float = CONFIDENCE,
    output: Path | str | None = None,
    executor: Executor | None = None,
    plugins: Sequence[str] = (),
    overrides: dict[str, Any] | None = None,
    first: int = FIRST_REPLICATIONS,
    on_line: Callable[[str], None] | None = None,
    progress: Callable[[int, int, int], None] | None = None,
    on_round: Callable[[int, int, str], None] | None = None,
    command: str = "",
) -> PlanResult:
    """The smallest team size whose confidence bound of a metric meets ``target``, per strategy.

    Args:
        scenario: A scenario folder, or a sweep folder (its other factors are each held at their
            levels: one answer per combination).
        target: ``"p95_vertex_interval<=900"``, ``"share_within:900>=0.95"``, or a :class:`Target`.
        teams: ``(lo, hi)`` or ``"lo..hi"`` (default: 1 to the patrol graph's vertex count).
        strategies: Strategy names (default: the scenario's, or the sweep's).
        replications: Replications of a decided size (start sets and seeds, the same at every size).
        confidence: One-sided confidence of the bound, in (0, 1).
        output: The plan's folder (default ``results/<name>-plan``).
        executor: Where runs execute (default: local workers, one per CPU).
        plugins: Modules to import first (their strategies can be named).
        overrides: Dotted scenario keys set for every run (``--set``), e.g. ``{"scenario.duration": 3600}``.
        first: Replications a size is first run with.
        on_line: Called with one line per size tried as it is decided.
        progress: Called as runs finish, as :func:`~patrol_sumo.sweep.run_sweep` calls it.
        on_round: Called before each round's runs: runs in the plan so far, to do, and where.
        command: The command line, for the manifest.

    Returns:
        The table, the answers and the runs used; ``plan.csv``, ``plan.md`` and ``plan.png`` written.

    Raises:
        InputError: A malformed target, range, confidence or strategy.
        PlanRunsError: Runs failed (each recorded in ``failures/``; a rerun retries them).
    """
    tgt = target if isinstance(target, Target) else parse_target(target)
    conf = check_confidence(confidence)
    if not isinstance(replications, int) or replications < 2:
        raise InputError(
            [Problem("--replications", str(replications), "expected 2 or more: a bound needs a spread")]
        )
    if isinstance(strategies, str):
        strategies = [s.strip() for s in strategies.split(",") if s.strip()]
        if not strategies:
            raise InputError([Problem("--strategies", "", "expected strategy names, e.g. sebs,er,cr")])
    src = _source(Path(scenario), strategies, replications, plugins, dict(overrides or {}))
    lo, hi = parse_teams(teams) if isinstance(teams, str) else teams or (1, src.vertices)
    if not 1 <= lo <= hi:
        raise InputError([Problem("--teams", f"{lo}..{hi}", "expected 1 <= LO <= HI")])
    one = src.curves[0]  # the largest team is a valid one (a scenario may cap it)
    load_scenario(
        _folder_of(src.scenarios, one.factors),
        _keys(one.fixed, one.factors) | {"team.size": hi, "team.starts": None},
        origins={"team.size": ("--teams", f"{lo}..{hi}")},
    )
    folder = Path(output) if output is not None else Path("results") / f"{src.name}-plan"
    searches = {c.label: TeamSearch(tgt, lo, hi, replications, conf, first) for c in src.curves}
    header = (
        f"plan {src.name}: {tgt.describe()} with {100 * conf:g} % confidence over {replications} "
        f"replications, teams {lo}..{hi}, {', '.join(searches)} -> {folder}"
    )
    log.info("%s", header)
    if on_line is not None:
        on_line(header)
    runner = _Rounds(src, folder, tgt, executor or LocalExecutor(None, src.timeout, src.plugins), command)
    with runner.executor:
        while True:
            asked = {}
            for c in src.curves:
                request = searches[c.label].request()
                if request is not None:
                    asked[c.label] = request
            if not asked and not runner.baselines_due():
                break
            runner.run(asked, progress, on_round)
            for label, (size, reps) in asked.items():
                search = searches[label]
                search.record(size, runner.values(label, size, reps))
                line = size_line(search, label, size)
                log.info("%s", line)
                if on_line is not None:
                    on_line(line)
    from patrol_sumo.planning.report import answer_sentences, plan_table, replications_table, write_plan

    table = plan_table(src.curves, searches, runner)
    sentences, comparison = answer_sentences(src.curves, searches, tgt, conf, (lo, hi))
    result = PlanResult(
        folder=folder,
        target=tgt,
        confidence=conf,
        replications=replications,
        teams=(lo, hi),
        table=table,
        runs_table=replications_table(src.curves, searches, runner),
        answers={label: s.answer for label, s in searches.items()},
        sentences=sentences,
        comparison=comparison,
        runs=sum(s.runs for s in searches.values()),
        baseline_runs=runner.baseline_runs,
        runs_now=runner.runs_now,
        brute_force_runs=(hi - lo + 1) * replications * len(src.curves),
        searches=searches,
    )
    write_plan(result, src)
    return result


def size_line(search: TeamSearch, label: str, size: int) -> str:
    """``sebs   6 cars: p95_vertex_interval 812 s, upper bound 874 s (5 replications): met``."""
    b, tgt = search.bound(size), search.target
    side = "lower" if tgt.higher_is_better else "upper"
    judged = search.judged_by(b)
    cars = f"{size} car{'s' * (size != 1)}"
    return (
        f"{label:<10} {cars:>8}: {tgt.name} {tgt.shown(b.mean)}, {side} bound {tgt.shown(judged)} "
        f"({b.n} replications): {search.verdict(size).value}"
    )


class _Rounds:
    """The plan's runs: each round one sweep of everything asked so far (finished runs are skipped)."""

    def __init__(self, src: _Source, folder: Path, target: Target, executor: Executor, command: str) -> None:
        self.src, self.folder, self.target, self.executor, self.command = (
            src,
            folder,
            target,
            executor,
            command,
        )
        self.asked: dict[tuple[str, int], int] = {}
        self.curves = {c.label: c for c in src.curves}
        self.traffic = False
        self.baselines_run = False
        self.runs_now = 0
        self._ids: dict[str, PreparedRun] = {}  # task identity -> its prepared run (rounds share them)
        self._summaries: dict[str, dict[str, Any]] = {}
        self._values: dict[str, float] = {}

    def baselines_due(self) -> bool:
        """Whether the runs without the fleet are yet to be run (there is background traffic)."""
        return self.traffic and not self.baselines_run

    @property
    def baseline_parts(self) -> list[Part]:
        """One baseline part per distinct traffic (curves of other strategies share one)."""
        out: dict[str, Part] = {}
        for c in self.src.curves:
            out.setdefault(c.baseline_key, c.baseline())
        return list(out.values()) if self.traffic else []

    def spec(self, parts: list[Part] | None = None) -> SweepSpec:
        """The sweep of ``parts`` (default: every run asked for so far), into the plan's folder."""
        if parts is None:
            asked = [self.curves[label].part(size, reps) for (label, size), reps in self.asked.items()]
            parts = asked + self.baseline_parts
        return SweepSpec(
            folder=self.src.folder,
            name=self.folder.name,
            scenarios=self.src.scenarios,
            parts=tuple(parts),
            timeout=self.src.timeout,
            plugins=self.src.plugins,
            output=self.folder.parent,
        )

    def run(
        self,
        asked: dict[str, tuple[int, int]],
        progress: Callable[[int, int, int], None] | None,
        on_round: Callable[[int, int, str], None] | None,
    ) -> None:
        """Run what the searches asked for (and the baselines once traffic is seen)."""
        for label, (size, reps) in asked.items():
            self.asked[(label, size)] = max(reps, self.asked.get((label, size), 0))
        with_baselines = self.baselines_due()
        spec = self.spec()
        runs = self._prepare(spec)
        outcome = run_sweep(
            spec, self.executor, output=self.folder.parent, runs=runs, progress=progress,
            on_start=on_round, command=self.command,
        )  # fmt: skip
        self.runs_now += outcome.finished
        if outcome.failed:
            lines = grouped_errors(outcome.errors)
            raise PlanRunsError(
                f"{outcome.failed} run{'s' * (outcome.failed != 1)} of the plan failed ({lines[0]}); "
                f"each is recorded in {outcome.folder / 'failures'}: rerun the plan to retry and go on"
            )
        self.baselines_run = self.baselines_run or with_baselines
        if not self.traffic and any(
            (self.summary(r).get("traffic_departed") or 0) > 0 for r in runs if self._done(r)
        ):
            self.traffic = True

    def _prepare(self, spec: SweepSpec) -> list[PreparedRun]:
        tasks = expand(spec)
        new = [t for t in tasks if _identity(t) not in self._ids]
        for t, pr in zip(new, identify(new, spec.plugins), strict=True):
            self._ids[_identity(t)] = pr
        runs: dict[str, PreparedRun] = {}
        for t in tasks:
            pr = self._ids[_identity(t)]
            runs.setdefault(pr.key, pr)
        return list(runs.values())

    def _done(self, run: PreparedRun) -> bool:
        return (results_folder(self.folder / "runs", run) / "summary.json").is_file()

    def summary(self, run: PreparedRun) -> dict[str, Any]:
        """A finished run's ``summary.json``."""
        if run.key not in self._summaries:
            file = results_folder(self.folder / "runs", run) / "summary.json"
            self._summaries[run.key] = json.loads(file.read_text(encoding="utf-8"))
        return self._summaries[run.key]

    def runs_of(self, part: Part, key: str | None = None) -> dict[Any, PreparedRun]:
        """The prepared runs of ``part`` by their level of ``key`` (its replication; ``None``: one run)."""
        return {
            task.factors.get(key) if key else None: self._ids[_identity(task)]
            for task in expand(self.spec([part]))
        }

    def values(self, label: str, size: int, reps: int) -> list[float]:
        """The target's metric of ``label``'s runs of ``size`` cars, replication 1 first."""
        c = self.curves[label]
        runs = self.runs_of(c.part(size, reps), c.replicate)
        out = []
        for level in c.levels[:reps]:
            run = runs[level]
            if run.key not in self._values:
                folder = results_folder(self.folder / "runs", run)
                self._values[run.key] = run_value(self.target, self.summary(run), folder)
            out.append(self._values[run.key])
        return out

    def summaries(self, label: str, size: int, reps: int) -> list[dict[str, Any]]:
        """The summaries of ``label``'s runs of ``size`` cars, replication 1 first."""
        c = self.curves[label]
        runs = self.runs_of(c.part(size, reps), c.replicate)
        return [self.summary(runs[level]) for level in c.levels[:reps]]

    def baseline_summaries(self, label: str, reps: int) -> list[dict[str, Any]] | None:
        """The baseline's summaries for ``label``'s replications 1..reps (``None`` without traffic)."""
        if not self.traffic:
            return None
        c = self.curves[label]
        if c.replicate != "scenario.seed":  # starts vary, the traffic does not: one run for all
            return [self.summary(self.runs_of(c.baseline())[None])] * reps
        runs = self.runs_of(c.baseline(), "scenario.seed")
        return [self.summary(runs[level]) for level in c.levels[:reps]]

    @property
    def baseline_runs(self) -> int:
        """Runs without the fleet."""
        if not self.traffic:
            return 0
        return len({self._ids[_identity(t)].key for t in expand(self.spec(self.baseline_parts))})


def _identity(task: Any) -> str:
    # the factors too: a start set is one (it becomes the starts only when the run is identified)
    return json.dumps([task.scenario, task.overrides, task.factors], sort_keys=True, default=str)
