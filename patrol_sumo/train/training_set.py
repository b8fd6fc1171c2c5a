"""What a training rolls out: the runs of a folder (a sweep's, or scenario folders'), each with a network.

A candidate network is scored on every run of the training set: the run as its folder gives it,
with the strategy replaced by the network being trained and its weights by the candidate's.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from patrol_sumo.errors import InputError, Problem
from patrol_sumo.scenario.validate import SCENARIO_FILE
from patrol_sumo.sweep.spec import SWEEP_FILE, SweepSpec, Task, load_sweep
from patrol_sumo.sweep.work import PreparedRun, prepare

#: The strategies ``patrol-sumo train`` can train, and the weight table each reads.
TRAINABLE = ("mns", "suns")


@dataclass(frozen=True)
class TrainingSet:
    """The runs a candidate network is scored on.

    Attributes:
        folder: The training folder.
        runs: The runs, with their scenarios' own strategies (replaced per candidate).
        plugins: Modules the workers import first (a sweep's ``plugins``).
        world: The world every run is on (``"graph"``, ``"sumo"``), or ``None``: as each scenario says.
    """

    folder: Path
    runs: tuple[PreparedRun, ...]
    plugins: tuple[str, ...] = ()
    world: str | None = None

    def digest(self) -> str:
        """A fingerprint of the runs (scenario folder, name and overrides): a checkpoint's identity."""
        items = [[str(r.task.folder.resolve()), r.key, r.overrides] for r in self.runs]
        return hashlib.sha256(json.dumps(items, sort_keys=True, default=str).encode()).hexdigest()[:16]

    def with_weights(self, strategy: str, weights: Path, label: str) -> list[PreparedRun]:
        """Every run with ``strategy`` reading ``weights``, keyed ``<label>/<run key>``."""
        change = {"strategy.name": strategy, "strategy.params.weights": str(weights.resolve())}
        return [
            PreparedRun(
                replace(r.task, overrides=r.task.overrides | change),
                r.overrides | change,
                r.name,
                f"{label}/{r.run_id}",
            )
            for r in self.runs
        ]


def _scenario_folders(folder: Path) -> list[Path]:
    if (folder / SCENARIO_FILE).exists():
        return [folder]
    return sorted(p.parent for p in folder.glob(f"*/{SCENARIO_FILE}"))


def load_training_set(folder: Path, world: str | None = "graph") -> TrainingSet:
    """The training runs of ``folder``: a sweep folder's runs, or each scenario folder's run.

    Args:
        folder: A folder holding ``sweep.toml``, a ``scenario.toml``, or scenario folders (one level down).
        world: ``scenario.world`` for every run (``"graph"``: no SUMO; ``"sumo"``); ``None``: as the
            scenarios say.

    Raises:
        InputError: If the folder holds no scenario, or a run is not valid.
    """
    fixed = {} if world is None else {"scenario.world": world}
    if (folder / SWEEP_FILE).exists():
        spec: SweepSpec = load_sweep(folder)
        parts = tuple(replace(p, fixed=p.fixed | fixed) for p in spec.parts)
        spec = replace(spec, parts=parts)
        return TrainingSet(folder, tuple(prepare(spec)), spec.plugins, world)
    scenarios = _scenario_folders(folder)
    if not scenarios:
        raise InputError(
            [
                Problem(
                    str(folder),
                    "",
                    f"expected a {SWEEP_FILE}, a {SCENARIO_FILE} or scenario folders holding one",
                )
            ]
        )
    tasks = [Task("train", s.name, s, {}, dict(fixed)) for s in scenarios]
    spec = SweepSpec(folder, folder.name, {s.name: s for s in scenarios}, ())
    return TrainingSet(folder, tuple(_prepared(spec, tasks)), world=world)


def _prepared(spec: SweepSpec, tasks: list[Task]) -> list[PreparedRun]:
    from patrol_sumo.catalog import default_catalog
    from patrol_sumo.run.runner import run_id
    from patrol_sumo.scenario import load_scenario

    cat = default_catalog()
    runs: list[PreparedRun] = []
    problems: list[Problem] = []
    for task in tasks:
        try:
            sc = load_scenario(task.folder, task.overrides, catalog=cat)
        except InputError as exc:
            problems += exc.problems
            continue
        runs.append(PreparedRun(task, task.overrides, sc.name, run_id(sc)))
    if problems:
        raise InputError(problems)
    return runs


def describe(training: TrainingSet) -> dict[str, Any]:
    """What the training set holds, for the weight file's ``_about``."""
    return {
        "folder": str(training.folder),
        "runs": len(training.runs),
        "world": training.world or "as each scenario says",
        "scenarios": sorted({r.name for r in training.runs}),
        "digest": training.digest(),
    }
