"""Belief layers: the edge travel times a strategy is handed. They never import strategies or SUMO."""

from patrol_sumo.beliefs.base import BELIEFS, Belief, BeliefContext, MatrixBelief, Observation

__all__ = ["BELIEFS", "Belief", "BeliefContext", "MatrixBelief", "Observation"]
