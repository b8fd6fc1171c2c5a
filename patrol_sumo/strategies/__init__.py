"""Patrol strategies: where to go next, from what the agent knows. They never import SUMO or beliefs.

A plug-in strategy needs :class:`Strategy`, :class:`Decision` and, to keep what teammates say,
the books (:class:`IdlenessEstimate`, :class:`TargetBook`) and the shared payloads
(:class:`Arrive`, :class:`GoingTo`, :class:`IdleTable`) or payloads of its own.
"""

from patrol_sumo.comms import Inbox, Message
from patrol_sumo.strategies.base import (
    STRATEGIES,
    AgentContext,
    Decision,
    DecisionView,
    Strategy,
)
from patrol_sumo.strategies.books import IdlenessEstimate, TargetBook
from patrol_sumo.strategies.messages import Arrive, GoingTo, IdleTable

__all__ = [
    "STRATEGIES",
    "AgentContext",
    "Arrive",
    "Decision",
    "DecisionView",
    "GoingTo",
    "IdleTable",
    "IdlenessEstimate",
    "Inbox",
    "Message",
    "Strategy",
    "TargetBook",
]
