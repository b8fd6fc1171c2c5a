"""Imports the built-in dynamics sources so that they register themselves."""

from patrol_sumo.dynamics import generated, replay, tables, traffic

__all__ = ["generated", "replay", "tables", "traffic"]
