"""A user's SUMO scenario runs as its author set it: a baseline equals SUMO alone, changes are listed.

The scenarios are built with SUMO's own tools (``user_scenarios``): one that jams and leaves
``time-to-teleport`` unset, one with a configuration seed, one whose buses and a walker come from
an additional file. A ``team.size = 0`` run of each is compared with ``sumo -c CFG --begin B --end E``.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from conftest import REPO, write_scenario
from patrol_sumo.cli.main import main
from patrol_sumo.graph.coverage import coverage
from patrol_sumo.graph.generators import random_planar_graph, ring_graph
from patrol_sumo.graph.patrol_graph import PatrolGraph
from patrol_sumo.run import Simulation, patrol_warnings
from patrol_sumo.scenario import load_scenario
from patrol_sumo.scenario.demand import Flow, describe_demand, scan_demand
from user_scenarios import BUS_BEGIN, BUS_END, bus_config, jam_config, seeded_config, sumo_alone

FIGURES = ("traffic_departed", "traffic_arrived", "traffic_teleports", "traffic_mean_travel_time")


@pytest.fixture(scope="module")
def configs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[Path, float, float]]:
    root = tmp_path_factory.mktemp("users")
    return {
        "jam": (jam_config(root / "jam"), 0.0, 900.0),
        "seeded": (seeded_config(root / "seeded"), 0.0, 600.0),
        "bus": (bus_config(root / "bus"), float(BUS_BEGIN), float(BUS_END)),
    }


def on(folder: Path, config: Path, team: int = 0, extra: str = "") -> Path:
    body = f"""
        [graph]
        source = "sumo_net"
        pois = 5
        [sumo]
        config = "{config}"
        [team]
        size = {team}
        [strategy]
        name = "sebs"
        """
    return write_scenario(folder, textwrap.dedent(body) + textwrap.dedent(extra))


def baseline(folder: Path, overrides: dict[str, object] | None = None) -> dict[str, object]:
    with Simulation(load_scenario(folder, overrides)) as sim:
        result = sim.run()
    return {**result.summary, "manifest": result.manifest}


@pytest.mark.parametrize("name", [pytest.param("jam", marks=pytest.mark.slow), "seeded", "bus"])
def test_a_baseline_run_of_a_users_sumocfg_is_sumo_alone(
    name: str, configs: dict[str, tuple[Path, float, float]], tmp_path: Path
) -> None:
    config, begin, end = configs[name]
    alone = sumo_alone(config, begin, end, tmp_path)
    s = baseline(on(tmp_path / "sc", config))
    assert s["agents"] == 0 and s["trips"] == 0 and s["patrol_distance"] is None
    assert {k: s[k] for k in FIGURES} == alone  # the same simulation: every figure, to the last digit
    manifest = s["manifest"]
    assert isinstance(manifest, dict)
    assert "--collision.action" not in manifest["sumo_command"]  # as the configuration says (SUMO's default)
    if name == "jam":  # time-to-teleport unset: SUMO's 300 s, so the jam teleports as in SUMO alone
        assert alone["traffic_teleports"] > 0
        assert manifest["sumo_config"]["values_from"]["sumo.time_to_teleport"] == "SUMO's default"
    if name == "seeded":  # the configuration's seed drives SUMO: another seed gives another simulation
        assert manifest["sumo_seed"] == 121294
        other = baseline(tmp_path / "sc", {"sumo.seed": 7})
        assert other["manifest"]["sumo_seed"] == 7  # type: ignore[index]
        assert other["traffic_mean_travel_time"] != alone["traffic_mean_travel_time"]
    if name == "bus":  # the additional file's buses drove, counted with the cars
        cars = scan_demand(config.parent / "cars.trips.xml").due(begin, end)[0]
        assert alone["traffic_departed"] > cars


def test_a_patrol_keeps_the_configurations_settings(
    configs: dict[str, tuple[Path, float, float]], tmp_path: Path
) -> None:
    config, _, _ = configs["seeded"]
    folder = on(tmp_path / "sc", config, team=2)
    with Simulation(load_scenario(folder)) as sim:
        result = sim.run()
    command = result.manifest["sumo_command"]
    assert command[command.index("--seed") + 1] == "121294"
    assert command[command.index("--time-to-teleport") + 1] == "300"
    assert result.summary["trips"] > 0
    # the patrol's own draws still come from scenario.seed: another run seed, other starts
    other = load_scenario(folder, {"scenario.seed": 9})
    with Simulation(other) as sim:
        moved = sim.run()
    assert moved.manifest["sumo_seed"] == 121294 and moved.starts != result.starts


def test_validate_lists_each_change_of_the_configuration_with_its_reason(
    configs: dict[str, tuple[Path, float, float]], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    config, _, _ = configs["seeded"]
    folder = on(tmp_path / "sc", config, team=2, extra="[scenario]\nduration = 900.0\n")
    assert main(["validate", str(folder), "--set", "sumo.seed=5"]) == 0
    out = capsys.readouterr().out
    lines = [ln for ln in out.splitlines() if "seeded.sumocfg changed:" in ln]
    assert any("tripinfo-output 'tripinfo.xml' -> left out: an output" in ln for ln in lines)
    assert any("no-step-log 'true' -> left out: SUMO's messages" in ln for ln in lines)
    assert any("seed '121294' -> 5: sumo.seed in --set" in ln for ln in lines)
    past = (
        "end '600 (00:10:00)' -> 900 (00:15:00): scenario.duration in scenario.toml, past the configuration's"
    )
    assert any(past in ln for ln in lines)
    assert "SUMO's defaults (seeded.sumocfg leaves them unset): sumo.time_to_teleport" in out


def test_demand_is_counted_wherever_it_is(configs: dict[str, tuple[Path, float, float]]) -> None:
    config, begin, end = configs["bus"]
    folder = config.parent
    # four timetable buses in the window (two before it, one after) and five of the flow
    assert scan_demand(folder / "buses.add.xml").due(begin, end) == (9.0, 1.0)
    line = describe_demand([folder / "cars.trips.xml", folder / "buses.add.xml"], begin, end)
    cars = int(scan_demand(folder / "cars.trips.xml").due(begin, end)[0])
    assert line is not None and line.startswith(
        f"{cars + 9} vehicles and 1 person depart in 07:00:00-07:15:00"
    )
    assert f"cars.trips.xml {cars}; buses.add.xml 9 and 1 person" in line
    seeded = scan_demand(configs["seeded"][0].parent / "flows.rou.xml")
    assert [f.due(0.0, 600.0) for f in seeded.flows] == [67.0, 12.0, 20.0]  # SUMO departs 67, 12 and 20


def test_a_flow_departs_by_its_own_rule() -> None:
    assert Flow(0.0, 100.0, period=10.0).due(0.0, 100.0) == 10  # 0, 10, ..., 90
    assert Flow(0.0, 100.0, period=10.0).due(25.0, 55.0) == 3  # 30, 40, 50
    assert Flow(0.0, 100.0, period=10.0, number=4).due(0.0, 1000.0) == 4
    assert Flow(50.0, 150.0, rate=0.2).due(0.0, 100.0) == pytest.approx(10.0)  # expected, random flow
    assert Flow(0.0, 100.0, period=10.0).due(100.0, 200.0) == 0  # its end is not a departure


def test_import_sumo_counts_the_additional_files_demand(
    configs: dict[str, tuple[Path, float, float]], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    config, _, _ = configs["bus"]
    assert main(["import-sumo", str(config), str(tmp_path / "imported"), "--pois", "5"]) == 0
    out = capsys.readouterr().out
    assert "demand: " in out and "buses.add.xml 9 and 1 person" in out


def test_a_baseline_prints_as_one(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    grid = REPO / "scenarios" / "synthetic" / "grid"
    args = ["run", str(grid), "--agents", "0", "--duration", "30", "--no-progress", "--output", str(tmp_path)]
    assert main(args) == 0
    assert "baseline: no patrol (team.size = 0), the scenario's traffic alone" in capsys.readouterr().out


def test_the_coverage_bounds_of_a_ring() -> None:
    ring = ring_graph(6, 20.0, speed=1.0)  # six edges of 20 s: the spanning tree is five of them
    two = coverage(ring, 2)
    assert two.quickest_trip[0] == 20.0 and two.slowest_reach[0] == 20.0
    assert two.at_best == pytest.approx(40.0)  # (100 - 20) / 2: a forest of two trees, shared
    assert two.by_tour == pytest.approx(100.0)  # twice the tree, shared
    assert two.warnings(200.0, ring) == []
    assert two.warnings(15.0, ring)[0].startswith("no trip can finish in 15 s: the quickest patrol edge")
    assert two.warnings(30.0, ring)[0].startswith("2 agents cannot visit all 6 POIs in 30 s")
    assert two.warnings(60.0, ring)[0].startswith("2 agents may not visit all 6 POIs in 60 s")
    assert coverage(ring, 0).warnings(1.0, ring) == []  # a baseline patrols nothing


def test_the_coverage_bounds_take_each_pair_s_quicker_direction() -> None:
    import numpy as np
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import minimum_spanning_tree

    base = random_planar_graph(40, 800.0, 600.0, seed=5, speed=10.0).graph.copy()
    rng = np.random.default_rng(2)
    for u, v, data in base.edges(data=True):  # one direction slower, by a random factor
        data["nominal_time"] *= 1.0 + (rng.random() if u > v else 0.0)
    graph = PatrolGraph(base)
    times = np.asarray(graph.edge_nominal_times)
    quicker = np.full((graph.n, graph.n), np.inf)
    for (x, y), t in zip(graph.edges, times, strict=True):
        a, b = min(x, y), max(x, y)
        quicker[a, b] = min(quicker[a, b], t)
    rows, cols = np.nonzero(np.isfinite(quicker))
    weights = coo_matrix((quicker[rows, cols], (rows, cols)), shape=quicker.shape)
    tree = np.sort(minimum_spanning_tree(weights).data)  # the reference
    three = coverage(graph, 3)
    assert len(tree) == graph.n - 1
    assert three.at_best == pytest.approx(tree[:-2].sum() / 3)
    assert three.by_tour == pytest.approx(2 * tree.sum() / 3)


def test_a_run_that_does_not_patrol_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    grid = REPO / "scenarios" / "synthetic" / "grid"
    assert main(["validate", str(grid), "--set", "scenario.duration=4"]) == 0
    assert "warning: no trip can finish in 4 s" in capsys.readouterr().out
    assert main(["run", str(grid), "--duration", "4", "--no-progress", "--output", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "no trip finished: mean idleness 2.00 s is the time since t = 0" in out
    assert "warning: no trip finished in 4 s: no POI was visited but the 4 starts" in out
    summary = {"agents": 16, "vertices": 200, "duration": 1800.0, "trips": 30, "unvisited_vertices": 49}
    assert patrol_warnings(summary) == [
        "49 of 200 POIs were never visited in 1800 s (their idleness is the whole run): more agents, a "
        "longer run or fewer POIs"
    ]
