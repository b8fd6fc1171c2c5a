"""Patrol strategies: where to go next, from what the agent knows. They never import SUMO or beliefs."""

from patrol_sumo.comms import Message
from patrol_sumo.strategies.base import (
    STRATEGIES,
    AgentContext,
    Decision,
    DecisionView,
    IdlenessEstimate,
    Strategy,
)

__all__ = [
    "STRATEGIES",
    "Decision",
    "DecisionView",
    "IdlenessEstimate",
    "Message",
    "Strategy",
    "AgentContext",
]
