"""Patrol graphs: the vertices to visit, the directed edges between them, and their SUMO networks."""

from patrol_sumo.graph.generators import grid_graph, ring_graph
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.graph.patrolling_sim import read_patrolling_sim_graph

__all__ = ["PatrolGraph", "grid_graph", "read_patrolling_sim_graph", "ring_graph"]
