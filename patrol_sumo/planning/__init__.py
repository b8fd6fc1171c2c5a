"""Planning: how many patrol cars meet a target, searched with ordinary sweep runs (``patrol-sumo plan``)."""

from patrol_sumo.planning.runner import CONFIDENCE, REPLICATIONS, Curve, PlanResult, PlanRunsError, plan
from patrol_sumo.planning.search import TeamSearch, Verdict
from patrol_sumo.planning.target import METRICS, SHARE, Bound, Target, bound, parse_target, parse_teams

__all__ = [
    "CONFIDENCE",
    "METRICS",
    "REPLICATIONS",
    "SHARE",
    "Bound",
    "Curve",
    "PlanResult",
    "PlanRunsError",
    "Target",
    "TeamSearch",
    "Verdict",
    "bound",
    "parse_target",
    "parse_teams",
    "plan",
]
