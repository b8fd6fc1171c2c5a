"""Dynamic environments: speed-factor profiles (synthetic, replayed, saved) and background traffic."""

from patrol_sumo.dynamics.profile import SpeedProfile
from patrol_sumo.dynamics.sources import DYNAMICS, BuildContext, DynamicsPlan, DynamicsSource, source_name

__all__ = ["DYNAMICS", "BuildContext", "DynamicsPlan", "DynamicsSource", "SpeedProfile", "source_name"]
