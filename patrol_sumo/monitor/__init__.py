"""Ground-truth measurement, separate from behaviour: vertex idleness from the visits that happened."""

from patrol_sumo.monitor.idleness import IdlenessMonitor, IdlenessSummary, Visit

__all__ = ["IdlenessMonitor", "IdlenessSummary", "Visit"]
