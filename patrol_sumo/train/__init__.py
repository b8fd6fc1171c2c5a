"""Training the neural strategies' weights (``patrol-sumo train``): CMA-ES over a folder's runs."""

from patrol_sumo.train.cmaes import (
    Generation,
    Trainer,
    TrainingConfig,
    TrainingError,
    TrainingOutcome,
)
from patrol_sumo.train.training_set import TRAINABLE, TrainingSet, load_training_set

__all__ = [
    "TRAINABLE",
    "Generation",
    "Trainer",
    "TrainingConfig",
    "TrainingError",
    "TrainingOutcome",
    "TrainingSet",
    "load_training_set",
]
