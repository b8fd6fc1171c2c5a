"""The graph world: the same run without SUMO (constant speed along patrol edges, SUMO's steps)."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from fake_world import ring_mean_idleness
from patrol_sumo import Scenario, Simulation, run_scenario
from patrol_sumo.errors import InputError
from patrol_sumo.graph import ring_graph
from patrol_sumo.run.setup import run_id
from patrol_sumo.world.graph_world import GraphLayout, GraphWorld
from test_examples import GRID, cli


def ring(tmp_path: Path, **scenario: object) -> Scenario:
    data = {
        "scenario": {"duration": 1260.0, "world": "graph"} | scenario,
        "graph": {"source": "ring", "vertices": 6, "edge_length": 20.0},
        "team": {"size": 1, "starts": [0]},
        "strategy": {"name": "cr"},
    }
    return Scenario.from_dict(data, tmp_path)


def test_one_robot_round_a_ring_at_constant_speed_gives_the_exact_idleness(tmp_path: Path) -> None:
    # 20 m at 1 m/s, no ramps: 20 s a trip (SUMO: 21 s, with acceleration and braking)
    result = run_scenario(ring(tmp_path))
    trips = result.visits[result.visits["trip_time"] > 0]
    assert (trips["trip_time"] == 20.0).all() and len(trips) == 1260 // 20
    assert result.summary["mean_idleness"] == pytest.approx(ring_mean_idleness(6, 20.0, 1260.0), abs=1e-9)
    assert result.summary["world"] == "graph" and result.summary["max_idleness"] == 120.0


def test_a_trip_integrates_the_speed_factor_and_ends_on_a_whole_step() -> None:
    graph = ring_graph(3, 10.0)  # 10 s edges at 1 m/s
    world = GraphWorld(GraphLayout(graph), None, SimpleNamespace(step_length=1.0))
    world.start([0])
    world.dispatch(0, 1)
    assert world.advance(5.0) == [] and world.time == 5.0  # half way at full speed
    half = np.ones(len(graph.edges))
    half[list(graph.edges).index((0, 1))] = 0.5
    world.apply_speed_factors(half)  # the other 5 s of nominal time at half speed: 10 s more
    assert world.agent_positions()[0] == pytest.approx(np.add(graph.position(0), graph.position(1)) / 2)
    (arrival,) = world.advance(100.0)
    assert (arrival.time, arrival.vertex, arrival.trip_time) == (15.0, 1, 15.0)
    world.apply_speed_factors(np.full(len(graph.edges), 0.3))  # 10 / 0.3 = 33.3 s: 34 whole steps
    world.dispatch(0, 2)
    world.advance(20.0)
    world.remove(0)  # broken down at 20 s for 30 s: the rest of the trip after it
    assert world.advance(50.0) == []
    world.restore(0)
    (arrival,) = world.advance(1000.0)
    assert arrival.time == 15.0 + 34.0 + 30.0 and arrival.interrupted


def test_a_patrol_with_messages_beliefs_and_dynamics_runs_the_same_way() -> None:
    from patrol_sumo.scenario import load_scenario

    given = {"strategy.name": "sebs", "belief.name": "decay", "dynamics.source": "blockages"}
    sc = load_scenario(GRID, given | {"scenario.world": "graph", "team.size": 4})
    one, two = run_scenario(sc), run_scenario(sc)
    assert one.summary == two.summary and one.visits.equals(two.visits)  # the same seed, the same run
    s = one.summary
    assert s["trips"] > 300 and s["unvisited_vertices"] == 0 and s["speed_edits"] > 0
    # every ARRIVE read by the three others, but for those sent after a reader's last arrival
    assert 0.98 * 3 * s["messages_sent"] <= s["messages_delivered"] <= 3 * s["messages_sent"]
    sumo = run_scenario(sc.replace(world="sumo")).summary
    assert run_id(sc) != run_id(sc.replace(world="sumo"))  # its own results folder
    assert s["mean_trip_time"] < sumo["mean_trip_time"]  # no acceleration ramps


def test_what_needs_sumo_is_refused_in_the_graph_world(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="'traffic' needs SUMO's vehicles: the graph world has none"):
        Scenario.from_dict({"scenario": {"world": "graph"}, "graph": {"source": "grid"},
                            "dynamics": {"source": "traffic"}})  # fmt: skip
    proc = cli("run", str(GRID), "--backend", "graph", "--dynamics", "traffic", "--no-progress")
    assert proc.returncode == 2 and proc.stderr.startswith("error: --dynamics: dynamics.source: 'traffic'")
    with pytest.raises(InputError, match="no sumo-gui view"):
        Simulation(ring(tmp_path), gui=True)


@pytest.mark.slow
def test_the_cli_and_a_sweep_run_in_the_graph_world(tmp_path: Path) -> None:
    proc = cli(
        "run",
        str(GRID),
        "--backend",
        "graph",
        "--duration",
        "300",
        "--no-progress",
        "--output",
        str(tmp_path),
    )
    assert proc.returncode == 0 and "(graph world)" in proc.stdout, proc.stderr
    summary = json.loads(next(tmp_path.rglob("summary.json")).read_text())
    assert summary["world"] == "graph"
    study = tmp_path / "study"
    study.mkdir()
    (study / "sweep.toml").write_text(
        f'[sweep]\nname = "tiny"\nscenarios = ["{GRID}"]\n[factors]\n"strategy.name" = ["cr", "sebs"]\n'
        '[fixed]\n"scenario.duration" = 200.0\n'
    )
    proc = cli("sweep", str(study), "--backend", "graph", "--output", str(tmp_path / "r"), "--no-progress")
    assert proc.returncode == 0, proc.stderr
    import pandas as pd

    rows = pd.read_parquet(tmp_path / "r" / "tiny-graph" / "runs.parquet")
    assert len(rows) == 2 and set(rows["world"]) == {"graph"}


def test_a_road_network_runs_on_its_patrol_edges_in_the_graph_world() -> None:
    """Bristol's roads with the per-road fit: no roads to fit, so the patrol edges' own factors drive it."""
    from patrol_sumo.scenario import load_scenario

    roads = GRID.parents[1] / "bristol" / "roads"
    sc = load_scenario(roads, {"scenario.world": "graph", "scenario.duration": 1800.0, "team.size": 4})
    s = run_scenario(sc).summary
    assert s["world"] == "graph" and s["trips"] > 10 and s["speed_edits"] > 0
    assert s["road_fit_rms_residual"] is None  # nothing was fitted
