"""Dynamic environments: speed-factor profiles (synthetic, replayed, saved) and background traffic."""

from patrol_sumo.dynamics.base import DYNAMICS, BuildContext, DynamicsPlan, DynamicsSource, source_name
from patrol_sumo.dynamics.profile import SpeedProfile

__all__ = ["DYNAMICS", "BuildContext", "DynamicsPlan", "DynamicsSource", "SpeedProfile", "source_name"]
