"""Reinforcement learning on patrol runs: a PettingZoo environment over the simulation."""

from patrol_sumo.env.patrol_env import PatrolEnv

__all__ = ["PatrolEnv"]
