"""``diagnose``: does handling dynamics pay here? A short pilot, its statistics and a prediction."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from patrol_sumo.diagnosis.model import LAYERS, Gain, GainModel, recommend, sentences
from patrol_sumo.diagnosis.pilot import PilotRecord, run_pilot
from patrol_sumo.diagnosis.statistics import Statistics
from patrol_sumo.errors import InputError, Problem

#: The ``--json`` object's ``details``: how much the pilot saw.
DETAILS = (
    "changing_edges", "edges", "edges_driven", "edges_driven_twice", "timescale_censored", "sample_interval"
)  # fmt: skip

#: A pilot must let the team drive at least this share of the patrol edges it drives twice.
DRIVEN_TWICE = 0.5


class PilotTooShortError(InputError):
    """A pilot too short for the team to drive half the patrol edges twice.

    Attributes:
        needed: About how long a pilot must be (s).
    """

    def __init__(self, needed: float, problems: list[Problem]) -> None:
        super().__init__(problems)
        self.needed = needed


@dataclass(frozen=True)
class Diagnosis:
    """What a diagnosis found.

    Attributes:
        scenario: The scenario's name.
        statistics: The pilot's statistics.
        predicted_gain: Per layer (``simple``, ``decay``, ``kalman-adaptive``), its expected gain.
        recommended_belief: The layer to use (``lazy`` where none is expected to pay).
        sentences: What each statistic implies, one sentence each.
        dynamics: Whether the scenario has dynamics at all (without, every layer equals lazy).
        wall_seconds: How long the pilot took.
    """

    scenario: str
    statistics: Statistics
    predicted_gain: dict[str, Gain]
    recommended_belief: str
    sentences: list[str]
    dynamics: bool
    wall_seconds: float

    def as_dict(self) -> dict[str, Any]:
        """The ``--json`` object: the statistics, ``predicted_gain``, ``recommended_belief`` and more."""
        s = self.statistics.as_dict()
        return {
            "scenario": self.scenario,
            **{k: s[k] for k in ("mean_edge_correlation", "dynamics_timescale", "revisit_interval")},
            "timescale_to_revisit": s["timescale_to_revisit"],
            "rank_stability": s["rank_stability"],
            "route_spread": s["route_spread"],
            "revisit_autocorrelation": s["revisit_autocorrelation"],
            "dynamics_amplitude": s["dynamics_amplitude"],
            "predicted_gain": {k: g.as_dict() for k, g in self.predicted_gain.items()},
            "recommended_belief": self.recommended_belief,
            "pilot_seconds": self.statistics.pilot_seconds,
            "wall_seconds": round(self.wall_seconds, 2),
            "dynamics": self.dynamics,
            "details": {k: s[k] for k in DETAILS},
            "sentences": self.sentences,
        }


def too_short(s: Statistics) -> bool:
    """Whether a pilot let the team drive fewer than half the edges it drove twice (or none at all)."""
    return s.edges_driven == 0 or s.edges_driven_twice < DRIVEN_TWICE * s.edges_driven


def needed_pilot(record: PilotRecord, s: Statistics) -> float:
    """About how long a pilot lets the team drive half the edges it drives twice (s, in hundreds).

    From the pilot's own pace: the driven edge at the median of the trip counts must be driven
    twice; with no trip at all, four times the pilot.
    """
    from patrol_sumo.diagnosis.statistics import trip_counts

    counts = trip_counts(record.trips, record.edges)
    driven = np.sort(counts[counts > 0])[::-1]
    median = driven[(len(driven) - 1) // 2] if len(driven) else 0
    scale = 2.0 / median if median > 0 else 4.0
    return float(100 * math.ceil(s.pilot_seconds * scale * 1.2 / 100))


def diagnose(
    scenario: Any,
    duration: float | None = None,
    *,
    backend: str = "auto",
    progress: Callable[[float], None] | None = None,
    model: GainModel | None = None,
) -> Diagnosis:
    """Diagnose a scenario: run its pilot (lazy, the scenario's team and strategy) and predict.

    Args:
        scenario: A :class:`~patrol_sumo.Scenario`, or the path of a scenario folder.
        duration: The pilot's length (s; default the scenario's duration).
        backend: As for :class:`~patrol_sumo.Simulation`.
        progress: Called with the simulated time as the pilot goes.
        model: The gain model (default: the shipped one).

    Raises:
        InputError: If the scenario has no team, or (:class:`PilotTooShortError`) the pilot is too
            short for the team to drive half the edges it drives twice (the message says how long
            it needs; named at ``--duration`` when ``duration`` is given).
    """
    from patrol_sumo.catalog import default_catalog
    from patrol_sumo.scenario.loader import load_scenario
    from patrol_sumo.scenario.model import Component

    sc = load_scenario(Path(scenario)) if isinstance(scenario, str | Path) else scenario
    if sc.team.size == 0:  # a baseline of the traffic alone: nobody drives a patrol edge
        raise InputError([sc.problem("team.size", "0: a diagnosis needs a team to drive the pilot")])
    lazy = Component("lazy", default_catalog()["belief"]["lazy"].Params())
    record = run_pilot(sc.replace(belief=lazy), duration, backend, progress)
    where = ("--duration", f"{duration:g}") if duration else (sc.problem("scenario.duration", "").file, "")
    return diagnose_record(record, sc.name, model, where=where)


def diagnose_record(
    record: PilotRecord,
    name: str,
    model: GainModel | None = None,
    where: tuple[str, str] | None = None,
) -> Diagnosis:
    """The diagnosis of a pilot's record (or a recorded run's).

    Raises:
        PilotTooShortError: If the record is too short (see :func:`diagnose`), named at ``where``:
            a file (or option) and a value, default the scenario's ``scenario.duration``.
    """
    s = record.statistics()
    if s.changing_edges == 0:  # nothing to handle: a statement, not an error
        zero = {k: Gain(0.0, 0.0, 0.0) for k in LAYERS}
        covered = record.series.shape[1] * s.sample_interval
        unequal = s.route_spread >= 0.5  # measured: decay 20 % worse than lazy on Bristol, no dynamics
        said = [
            f"No dynamics: every patrol edge keeps its free-flow time for the {covered:.0f} s of the "
            "scenario, so no layer has anything to track: every belief layer equals lazy here"
            + (
                f" but decay, whose relaxation towards the mean belief costs on routes this unequal "
                f"(free-flow spread {s.route_spread:.2f}; 20 % more idleness on Bristol's with no dynamics)."
                if unequal
                else "."
            )
        ]
        return Diagnosis(name, s, zero, "lazy", said, False, record.wall_seconds)
    if too_short(s):
        trips = int((record.trips["trip_time"] > 0).sum())
        need = needed_pilot(record, s)
        place, value = where or (name, "")
        key = value if place == "--duration" else "scenario.duration"
        raise PilotTooShortError(
            need,
            [
                Problem(
                    place,
                    key,
                    f"a pilot of {s.pilot_seconds:.0f} s let the team drive {s.edges_driven_twice} of the "
                    f"{s.edges_driven} patrol edges it drove twice (at least half must be, for their "
                    "revisit interval); "
                    f"at its {trips} trips it needs about {need:.0f} s: give --duration {need:.0f}",
                )
            ],
        )
    predicted = (model or GainModel.load()).predict(s)
    return Diagnosis(name, s, predicted, recommend(predicted), sentences(s), True, record.wall_seconds)
