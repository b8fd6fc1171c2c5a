"""Does handling dynamics pay here? ``patrol-sumo diagnose``: a pilot's statistics and a prediction.

A study on top of runs: :func:`diagnose` runs a short lazy pilot of a scenario, measures how its
dynamics look to its team (:class:`Statistics`) and predicts each belief layer's gain over lazy
from the model fitted on the committed studies (:class:`GainModel`).
"""

from patrol_sumo.diagnosis.diagnosis import Diagnosis, diagnose, diagnose_record
from patrol_sumo.diagnosis.model import LAYERS, Gain, GainModel
from patrol_sumo.diagnosis.pilot import PilotRecord, recorded_run, run_pilot
from patrol_sumo.diagnosis.statistics import Statistics, measure

__all__ = [
    "LAYERS",
    "Diagnosis",
    "Gain",
    "GainModel",
    "PilotRecord",
    "Statistics",
    "diagnose",
    "diagnose_record",
    "measure",
    "recorded_run",
    "run_pilot",
]
