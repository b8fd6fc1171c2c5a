"""Agents: an idleness estimate, a belief and a strategy with the agent's own generator."""

from patrol_sumo.agents.agent import Agent
from patrol_sumo.beliefs.base import Observation
from patrol_sumo.comms import CommsBus

__all__ = ["Agent", "CommsBus", "Observation"]
