"""What a run is built from, before anything moves: its id, its network binding and its dynamics.

:func:`build_plan` is the one way a scenario's dynamics are built, used by the run, ``plot-profile``,
``plot-travel-times`` and the tests, so that all of them see the same profile (and digest).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from patrol_sumo.catalog import default_catalog
from patrol_sumo.dynamics import BuildContext, DynamicsPlan
from patrol_sumo.graph.sources import load_graph
from patrol_sumo.graph.sumo_net import RoadStyle, build_sumo_net
from patrol_sumo.scenario import Catalog, Scenario
from patrol_sumo.world.layout import JunctionLayout, Layout, RoadLayout

#: Lane width of networks built from a patrol graph, by vehicle kind (m).
LANE_WIDTH = {"robot": 0.8, "car": 3.2}


def catalog() -> Catalog:
    """Parameter classes of every registered strategy and belief, for scenario validation."""
    return default_catalog()


def run_id(scenario: Scenario) -> str:
    """A stable id: the main factors plus a hash of the resolved configuration.

    Paths inside the scenario folder enter the hash relative to it, so the same scenario gives the
    same id wherever the folder is checked out.
    """
    config = {k: v for k, v in scenario.to_dict().items() if k != "folder"}
    text = json.dumps(config, sort_keys=True, default=str).replace(str(scenario.folder) + "/", "")
    digest = hashlib.sha256(text.encode()).hexdigest()[:8]
    factors = f"{scenario.strategy.name}-{scenario.belief.name}-n{scenario.team.size}-seed{scenario.seed}"
    return f"{factors}-{digest}"


def build_layout(scenario: Scenario, cache_dir: Path | None = None) -> Layout:
    """Load the patrol graph and bind it to a SUMO network (building one if needed)."""
    loaded = load_graph(scenario.graph, scenario.vehicle.max_speed)
    if loaded.road is not None:
        return RoadLayout(loaded.road)
    style = RoadStyle(speed=scenario.vehicle.max_speed, width=LANE_WIDTH.get(scenario.vehicle.kind, 3.2))
    return JunctionLayout(loaded.graph, build_sumo_net(loaded.graph, style, cache_dir))


def build_plan(
    scenario: Scenario, layout: Layout | None = None, cache_dir: Path | None = None
) -> DynamicsPlan:
    """The dynamics of a run of ``scenario``: its speed profile, per-road fit and background traffic.

    On a real road network with a per-road fit, each patrol edge's free-flow trip is measured in
    SUMO first (once per network; cached), so this must not run while another libsumo simulation
    is open in the process.

    Args:
        scenario: The scenario.
        layout: Its network binding (built if omitted).
        cache_dir: Where built networks and measurements are cached.
    """
    layout = layout or build_layout(scenario, cache_dir)
    vehicle = scenario.vehicle
    free_flow_trips = None
    road = layout.road if isinstance(layout, RoadLayout) else None
    if road is not None and getattr(scenario.dynamics, "fit", None) in ("auto", "roads"):
        from patrol_sumo.run.calibration import measure_free_flow

        assert isinstance(layout, RoadLayout)
        free_flow_trips = measure_free_flow(layout, vehicle, scenario.sumo.step_length, cache_dir)
    context = BuildContext(
        layout.graph,
        scenario.duration,
        scenario.seed,
        layout.net_file,
        cache_dir,
        (vehicle.max_speed, vehicle.accel, vehicle.decel),
        road,
        free_flow_trips,
    )
    return scenario.dynamics.build(context)
