"""The simulated world behind an adapter: the patrol logic never talks to SUMO directly."""

from patrol_sumo.world.base import Arrival, World, WorldStats
from patrol_sumo.world.vehicles import VehicleSpec

__all__ = ["Arrival", "VehicleSpec", "World", "WorldStats"]
