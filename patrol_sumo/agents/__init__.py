"""Agents: an idleness estimate, a belief and a strategy with the agent's own generator, and the comms bus."""

from patrol_sumo.agents.agent import Agent, Observation
from patrol_sumo.agents.comms import CommsBus

__all__ = ["Agent", "CommsBus", "Observation"]
