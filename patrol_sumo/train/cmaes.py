"""Train MNS's or SUNS's weights with CMA-ES (the ``cma`` library) on a training set's runs.

The method: a candidate is a vector of all the network's weights (:meth:`MnsWeights.vector`);
its fitness is the geometric mean, over the training runs, of its mean idleness over the mean
idleness the starting weights (default: the published ones) reach on the same run, so 1.0 is
"as good as where it started" and every run counts alike whatever its map's scale. Runs are
deterministic (each has its scenario's seed), so the fitness of a vector is a number, not a draw.
CMA-ES (Hansen's covariance-matrix adaptation; default population ``4 + 3 ln(weights)``) starts
at the starting weights with step ``sigma`` and stops after ``budget`` candidate evaluations
(rounded up to whole generations) or when ``cma`` sees it has converged. The result is the best
candidate it evaluated.

Its normal draws come from a generator seeded by the training's seed (``SeedSequence``), kept in
the checkpoint written after every generation, so a training that was killed and resumed gives
the same weights as one that ran through.
"""

from __future__ import annotations

import json
import logging
import math
import pickle
import shutil
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.atomic import atomic_path, write_text_atomic
from patrol_sumo.errors import InputError, PatrolSumoError, Problem
from patrol_sumo.run.runner import RunResult
from patrol_sumo.strategies.network_weights import (
    MnsWeights,
    SunsWeights,
    mns_weights,
    suns_weights,
    write_weight_file,
)
from patrol_sumo.sweep.executors import Executor
from patrol_sumo.sweep.work import PreparedRun, RunWritten
from patrol_sumo.train.training_set import TrainingSet, describe

log = logging.getLogger("patrol_sumo.train")

#: Each trainable network's weight reader (a file, or ``None`` for the published weights).
READERS: dict[str, Callable[[Path | None], MnsWeights | SunsWeights]] = {
    "mns": mns_weights,
    "suns": suns_weights,
}
#: The metric a candidate is scored on (lower is better).
METRIC = "mean_idleness"
#: A checkpoint's format; another is refused.
CHECKPOINT_VERSION = 1


class TrainingError(PatrolSumoError):
    """A training cannot go on (a run failed, or its checkpoint is not this training's)."""


@dataclass(frozen=True)
class TrainingConfig:
    """What to train and how.

    Attributes:
        network: ``"mns"`` or ``"suns"``.
        out: The weight file to write.
        budget: Candidate evaluations (each scores one weight vector on every training run),
            rounded up to whole generations.
        seed: Seeds CMA-ES's draws.
        population: Candidates per generation (``None``: CMA-ES's default, ``4 + 3 ln(weights)``).
        sigma: CMA-ES's initial step, in weight units.
        start: Weight file to start from (``None``: the published weights).
        folder: Where the checkpoint, the candidates and the curve go (``None``: beside ``out``,
            ``<out>.training``).
    """

    network: str
    out: Path
    budget: int = 200
    seed: int = 1
    population: int | None = None
    sigma: float = 0.3
    start: Path | None = None
    folder: Path | None = None

    def __post_init__(self) -> None:
        if self.network not in READERS:
            raise InputError(
                [Problem("--strategy", "", f"expected one of {', '.join(READERS)}, got {self.network!r}")]
            )
        if self.budget < 1:
            raise InputError([Problem("--budget", "", f"expected an integer >= 1, got {self.budget}")])
        if self.population is not None and self.population < 2:
            raise InputError(
                [Problem("--population", "", f"expected an integer >= 2, got {self.population}")]
            )
        if not (self.sigma > 0 and math.isfinite(self.sigma)):
            raise InputError([Problem("--sigma", "", f"expected a positive number, got {self.sigma}")])

    @property
    def work(self) -> Path:
        """The training's folder: checkpoint, candidates, curve (default: beside the weight file)."""
        if self.folder is not None:
            return self.folder
        return self.out.with_name(self.out.name.removesuffix(".json") + ".training")


@dataclass
class Generation:
    """One generation's line of the training curve.

    Attributes:
        generation: Its number (1 for the first).
        evaluations: Candidate evaluations so far.
        best: The best fitness so far (1.0 = the starting weights).
        generation_best: This generation's best fitness.
        generation_mean: This generation's mean fitness.
        sigma: CMA-ES's step after it.
        wall_time_s: Seconds of training so far.
    """

    generation: int
    evaluations: int
    best: float
    generation_best: float
    generation_mean: float
    sigma: float
    wall_time_s: float


@dataclass
class TrainingOutcome:
    """What a training produced.

    Attributes:
        weights: The weight file written.
        fitness: The trained weights' fitness on the training set (1.0 = the starting weights).
        curve: One row per generation.
        evaluations: Candidate evaluations in all.
        wall_time_s: Seconds of training (across resumes).
        resumed_at: The generation a resumed training went on from (0: started afresh).
    """

    weights: Path
    fitness: float
    curve: list[Generation]
    evaluations: int
    wall_time_s: float
    resumed_at: int = 0


class NormalDraws:
    """CMA-ES's ``randn``: standard normal draws from a seeded generator (picklable, so checkpointed)."""

    def __init__(self, seed: int) -> None:
        self.rng = np.random.default_rng(np.random.SeedSequence([seed, 0x434D41]))

    def __call__(self, *shape: int) -> NDArray[np.float64]:
        """Draws of ``shape``."""
        return self.rng.standard_normal(shape)


@dataclass
class _State:
    """What a checkpoint holds."""

    version: int
    identity: dict[str, Any]
    es: Any
    baseline: dict[str, float]
    curve: list[Generation] = field(default_factory=list)
    best: list[float] | None = None
    best_fitness: float = math.inf
    wall_time_s: float = 0.0
    finished: bool = False


def _fitness(scores: dict[str, float], baseline: dict[str, float]) -> float:
    """The geometric mean over the runs of a candidate's metric over the baseline's."""
    logs = [math.log(scores[k] / baseline[k]) for k in baseline]
    return math.exp(sum(logs) / len(logs))


class Trainer:
    """One training: its configuration, its training set and where its runs execute.

    Args:
        config: What to train.
        training: The runs a candidate is scored on.
        executor: Where runs execute (:class:`~patrol_sumo.sweep.LocalExecutor`, Ray).
        progress: Called after each run with the runs done and to do in its batch (the starting
            weights' batch, then one per generation).
    """

    def __init__(
        self,
        config: TrainingConfig,
        training: TrainingSet,
        executor: Executor,
        progress: Callable[[int, int], None] | None = None,
    ) -> None:
        self.config = config
        self.training = training
        self.executor = executor
        self.progress = progress
        self.start = READERS[config.network](config.start)

    @property
    def population(self) -> int:
        """Candidates per generation (CMA-ES's default where the configuration sets none)."""
        n = len(self.start.vector())
        return self.config.population or 4 + int(3 * math.log(n))

    def planned_runs(self, resume: bool = False) -> int:
        """Runs the training makes at most: the starting weights', then every generation's.

        Args:
            resume: Count only what is left after the checkpoint (if there is one).
        """
        done, start = 0, 1
        if resume and self.checkpoint.exists():
            done, start = int(self._read_checkpoint().es.countevals), 0
        generations = -(-max(0, self.config.budget - done) // self.population)
        return (start + generations * self.population) * len(self.training.runs)

    @property
    def checkpoint(self) -> Path:
        """The checkpoint file, rewritten after every generation."""
        return self.config.work / "checkpoint.pkl"

    def identity(self) -> dict[str, Any]:
        """What a checkpoint must match to be resumed (not the budget: a resume may extend it)."""
        c = self.config
        return {
            "network": c.network,
            "seed": c.seed,
            "population": c.population,
            "sigma": c.sigma,
            "start": self.start.vector().tolist(),
            "training": self.training.digest(),
        }

    def _evaluate(self, vectors: list[NDArray[np.float64]], label: str) -> list[dict[str, float]]:
        """Each vector's metric on every training run (run key -> value), the runs in parallel."""
        candidates = self.config.work / "candidates"
        candidates.mkdir(parents=True, exist_ok=True)
        runs: list[PreparedRun] = []
        owner: dict[str, tuple[int, str]] = {}  # a run's key -> its candidate and training run
        for k, x in enumerate(vectors):
            file = candidates / f"{label}-{k:03d}.json"
            write_weight_file(file, {self.config.network: self.start.with_vector(x)}, {"candidate": label})
            changed = self.training.with_weights(self.config.network, file, f"{label}-{k:03d}")
            for original, r in zip(self.training.runs, changed, strict=True):
                runs.append(r)
                owner[r.key] = (k, original.key)
        scores: list[dict[str, float]] = [{} for _ in vectors]
        failures: list[str] = []
        done = [0]

        def on_done(run: PreparedRun, result: RunResult | RunWritten | None, error: str | None) -> None:
            done[0] += 1
            if isinstance(result, RunResult):
                k, original = owner[run.key]
                scores[k][original] = float(result.summary[METRIC])
            else:
                failures.append(f"run {run.key}: {(error or 'failed').partition(chr(10))[0]}")
            if self.progress is not None:
                self.progress(done[0], len(runs))

        self.executor.write_to = None  # the trainer needs the summaries, not results folders
        self.executor.run(runs, on_done)
        if failures:
            more = f" (and {len(failures) - 1} more failed runs)" if len(failures) > 1 else ""
            raise TrainingError(f"training stopped: {failures[0]}{more}")
        return scores

    def _write_checkpoint(self, state: _State) -> None:
        with atomic_path(self.checkpoint) as tmp:
            tmp.write_bytes(pickle.dumps(state))
        self._write_curve(state.curve)

    def _read_checkpoint(self) -> _State:
        try:
            state = pickle.loads(self.checkpoint.read_bytes())
        except (OSError, pickle.UnpicklingError, EOFError, AttributeError) as exc:
            raise InputError(
                [Problem(str(self.checkpoint), "", f"not a readable training checkpoint ({exc})")]
            ) from None
        if not isinstance(state, _State) or state.version != CHECKPOINT_VERSION:
            raise InputError([Problem(str(self.checkpoint), "", "a checkpoint of another version")])
        ours = self.identity()
        differ = [k for k in ours if state.identity.get(k) != ours[k]]
        if differ:
            raise InputError(
                [
                    Problem(
                        str(self.checkpoint),
                        "",
                        f"a checkpoint of another training (its {', '.join(differ)} differ from this "
                        "one's): resume with the same options, or remove the folder to start again",
                    )
                ]
            )
        return state

    def _write_curve(self, curve: list[Generation]) -> None:
        rows = [asdict(g) for g in curve]
        header = list(Generation.__dataclass_fields__)
        text = ",".join(header) + "\n" + "".join(",".join(repr(r[h]) for h in header) + "\n" for r in rows)
        write_text_atomic(self.config.work / "curve.csv", text)

    def _new_state(self) -> _State:
        import cma  # type: ignore[import-untyped]

        c = self.config
        x0 = self.start.vector()
        opts = {
            "randn": NormalDraws(c.seed),
            "verbose": -9,
            "verb_log": 0,
            "verb_disp": 0,
        }
        if c.population is not None:
            opts["popsize"] = c.population
        es = cma.CMAEvolutionStrategy(x0.tolist(), c.sigma, opts)
        log.info("scoring the starting weights on %d runs", len(self.training.runs))
        baseline = self._evaluate([x0], "start")[0]
        bad = [k for k, v in baseline.items() if not v > 0]
        if bad:
            raise TrainingError(
                f"training: the starting weights' {METRIC} is not positive on the run {bad[0]}"
            )
        return _State(CHECKPOINT_VERSION, self.identity(), es, baseline, best=x0.tolist(), best_fitness=1.0)

    def run(self, resume: bool = False) -> TrainingOutcome:
        """Train, writing a checkpoint after every generation and the weight file at the end.

        Args:
            resume: Go on from the checkpoint (the same options, the budget may be larger).

        Raises:
            InputError: A checkpoint exists and ``resume`` is not set, or it is another training's.
            TrainingError: A run failed.
        """
        with self.executor:  # the same workers for every generation
            return self._train(resume)

    def _train(self, resume: bool) -> TrainingOutcome:
        c = self.config
        if self.checkpoint.exists() and not resume:
            raise InputError(
                [
                    Problem(
                        str(c.work),
                        "",
                        "holds a training's checkpoint: --resume to go on with it, or remove the "
                        "folder to start again",
                    )
                ]
            )
        if resume and self.checkpoint.exists():
            state = self._read_checkpoint()
            log.info("resuming after generation %d", len(state.curve))
        else:
            t0 = time.perf_counter()
            state = self._new_state()
            state.wall_time_s = time.perf_counter() - t0
            self._write_checkpoint(state)
        resumed_at = len(state.curve)
        es = state.es
        while es.countevals < c.budget and not es.stop():
            t0 = time.perf_counter()
            generation = len(state.curve) + 1
            vectors = [np.asarray(x, dtype=float) for x in es.ask()]
            scores = self._evaluate(vectors, f"g{generation:04d}")
            fitness = [_fitness(s, state.baseline) for s in scores]
            es.tell([v.tolist() for v in vectors], fitness)
            k = int(np.argmin(fitness))
            if fitness[k] < state.best_fitness:
                state.best, state.best_fitness = vectors[k].tolist(), fitness[k]
            state.wall_time_s += time.perf_counter() - t0
            state.curve.append(
                Generation(
                    generation,
                    int(es.countevals),
                    state.best_fitness,
                    min(fitness),
                    float(np.mean(fitness)),
                    float(es.sigma),
                    state.wall_time_s,
                )
            )
            log.info(
                "generation %d: best %.4f (this generation %.4f), sigma %.3g",
                generation,
                state.best_fitness,
                min(fitness),
                es.sigma,
            )
            self._write_checkpoint(state)
        state.finished = True
        self._write_checkpoint(state)
        return self._finish(state, resumed_at)

    def _finish(self, state: _State, resumed_at: int) -> TrainingOutcome:
        c = self.config
        assert state.best is not None
        trained = self.start.with_vector(np.array(state.best))
        evaluations = state.curve[-1].evaluations if state.curve else 0
        about = {
            "network": c.network,
            "method": "CMA-ES (cma), fitness: geometric mean over the training runs of "
            f"{METRIC} / the starting weights' {METRIC}",
            "start": str(c.start) if c.start else "published",
            "seed": c.seed,
            "budget": c.budget,
            "evaluations": evaluations,
            "generations": len(state.curve),
            "population": int(state.es.popsize),
            "sigma": c.sigma,
            "fitness": state.best_fitness,
            "input_weights": {"start": self.start.input_weights(), "trained": trained.input_weights()},
            "training_set": describe(self.training),
            "wall_time_s": round(state.wall_time_s, 1),
            "stopped_because": {k: str(v) for k, v in state.es.stop().items()} or {"budget": str(c.budget)},
        }
        write_weight_file(c.out, {c.network: trained}, about)
        shutil.rmtree(c.work / "candidates", ignore_errors=True)
        write_text_atomic(c.work / "about.json", json.dumps(about, indent=2) + "\n")
        return TrainingOutcome(
            c.out, state.best_fitness, state.curve, evaluations, state.wall_time_s, resumed_at
        )
