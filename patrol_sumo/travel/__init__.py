"""Travel-time profiles: the long table format, Google Routes fetching, synthetic city profiles."""

from patrol_sumo.travel.table import TravelTimeTable

__all__ = ["TravelTimeTable"]
