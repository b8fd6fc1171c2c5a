"""A user's own SUMO scenario: sidewalks, bus and bike lanes, traffic lights, one-way fringe roads,
a forbidden turn, a demand for a time window of the day and a .sumocfg; an OSM extract; the time of day."""

from __future__ import annotations

import json
import os
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import REPO, write_scenario
from patrol_sumo.cli.main import main
from patrol_sumo.graph.road_model import read_road_model
from patrol_sumo.graph.sumo_net import edge_id
from patrol_sumo.run import Simulation, build_plan, run_scenario, write_run
from patrol_sumo.scenario import load_scenario
from real_world import BEGIN, END, FORBIDDEN_TURN, FRINGE, departures, feature_city

# two POIs beside the one-way fringe roads, one beside the bus lane, four in the grid
POIS = (
    "name,x,y\nfringe_in,-75,152\nfringe_out,525,302\nbus_street,225,3\n"
    "A,300,160\nB,160,310\nC,450,440\nD,5,420\n"
)


@pytest.fixture(scope="session")
def feature_cfg(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return feature_city(tmp_path_factory.mktemp("feature-city"))


def on_city(folder: Path, cfg: Path, extra: str = "") -> Path:
    (folder / "pois.csv").parent.mkdir(parents=True, exist_ok=True)
    (folder / "pois.csv").write_text(POIS)
    body = f"""
        [graph]
        source = "sumo_net"
        pois = "pois.csv"
        [sumo]
        config = "{cfg}"
        [team]
        size = 3
        starts = [2, 4, 6]
        [strategy]
        name = "sebs"
        """
    return write_scenario(folder, textwrap.dedent(body) + textwrap.dedent(extra))


def test_pois_beside_one_way_fringe_roads_snap_into_the_drivable_part(
    feature_cfg: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = on_city(tmp_path / "sc", feature_cfg)
    sc = load_scenario(folder)
    road = sc.patrol_graph().road
    assert road is not None
    model = read_road_model(road.net_file)
    part = model.largest_part("passenger")
    assert not part[model.index[FRINGE[0]]] and not part[model.index[FRINGE[1]]]  # the fringe is outside it
    for stop in road.stops:  # every stop inside it, on a lane cars may use (lane 0 is a sidewalk)
        assert part[model.index[stop.edge]] and stop.lane > 0
        assert "passenger" in model.lanes[model.index[stop.edge]][stop.lane].allowed
    assert road.stops[2].lane == 2  # the bus street: lane 1 is the bus lane, so the stop is on lane 2
    assert len(road.routes) == len(road.graph.edges) and road.graph.is_strongly_connected()
    moved = {road.snaps[v].label: road.snaps[v] for v, _ in road.moved()}
    assert {"fringe_in", "fringe_out"} <= set(moved)
    assert FRINGE[0] in moved["fringe_in"].note and moved["fringe_in"].moved > 60
    assert main(["validate", str(folder)]) == 0
    out = capsys.readouterr().out
    assert f"POI fringe_in (vertex 0) moved {moved['fringe_in'].moved:.0f} m" in out and FRINGE[0] in out
    assert "from city.sumocfg: graph.net, scenario.begin, scenario.duration, sumo.route_files" in out


def test_routes_keep_to_the_class_and_the_turns_the_network_allows(feature_cfg: Path, tmp_path: Path) -> None:
    sc = load_scenario(on_city(tmp_path / "sc", feature_cfg))
    road = sc.patrol_graph().road
    assert road is not None
    model = read_road_model(road.net_file)
    graph = model.successors("passenger")
    for route in road.routes.values():
        pairs = list(zip(route, route[1:], strict=False))
        assert FORBIDDEN_TURN not in pairs
        assert all(graph[model.index[a], model.index[b]] > 0 for a, b in pairs)
    # as a bus, the patrol may stop on the bus lane
    bus = load_scenario(tmp_path / "sc", {"vehicle.vclass": "bus"})
    assert bus.patrol_graph().road.stops[2].lane == 1  # type: ignore[union-attr]


def test_a_patrol_on_the_users_sumocfg_runs_at_its_time_of_day(feature_cfg: Path, tmp_path: Path) -> None:
    folder = on_city(
        tmp_path / "sc", feature_cfg, '[[faults]]\nkind = "breakdown"\nagent = 0\nat = 300.0\nuntil = 600.0\n'
    )
    sc = load_scenario(folder)
    assert (sc.begin, sc.duration) == (BEGIN, END - BEGIN)
    with Simulation(sc) as sim:
        assert sim.time == 0.0
        sim.run_until(50.0)
        assert sim.time == 50.0  # run time, from the begin (SUMO's clock reads 07:00:50)
        result = sim.run()
    s = result.summary
    v = result.visits
    assert v["time"].max() <= END - BEGIN and set(v["vertex"]) == set(range(7))
    broken = v[(v["agent"] == 0) & (v["time"] > 300 + 60) & (v["time"] < 600)]
    assert broken.empty  # down from t = 300 to t = 600 of the run, not of SUMO's clock
    assert s["teleports"] == 0 and s["agents_lost"] == 0
    # the configuration's demand drove (sumo.route_files from it), counted apart from the patrol
    assert s["traffic_departed"] == departures(feature_cfg.parent / "demand.trips.xml", BEGIN, END)
    assert 0 < s["traffic_arrived"] <= s["traffic_departed"] and s["traffic_mean_travel_time"] > 20
    # the fleet's figures from SUMO: distance near the routed lengths driven, waiting at the lights
    graph = sc.patrol_graph().graph
    trips = v[v["trip_time"] > 0]
    routed = sum(
        graph.length(int(a), int(b)) for a, b in zip(trips["from_vertex"], trips["vertex"], strict=True)
    )
    assert 0.9 * routed < s["patrol_distance"] < 1.2 * routed + 1000
    assert s["patrol_waiting_time"] > 0 and s["patrol_co2"] > 0 and s["patrol_fuel"] > 0
    agents = result.agents
    assert list(agents["agent"]) == [0, 1, 2] and agents["distance_m"].sum() == pytest.approx(
        s["patrol_distance"]
    )
    assert agents.loc[0, "downtime_s"] == 300.0
    manifest = result.manifest
    assert (
        manifest["begin_clock"] == "07:00:00"
        and manifest["sumo_config"]["values_from"]["graph.net"] == "city.sumocfg"
    )
    assert manifest["sumo_config"]["options_passed"] == ["--ignore-route-errors", "true"]
    changes = manifest["sumo_config"]["changes"]
    assert any(c.startswith("tripinfo-output 'tripinfo.xml' -> left out: an output") for c in changes)
    # SUMO's own defaults where the configuration is silent: teleports at 300 s, SUMO's seed
    assert manifest["sumo_config"]["values_from"]["sumo.time_to_teleport"] == "SUMO's default"
    assert "--time-to-teleport" in manifest["sumo_command"] and manifest["sumo_seed"] == 23423
    assert any(p["moved_m"] > 60 and "note" in p for p in manifest["pois"])


def test_import_sumo_writes_a_scenario_that_runs_as_it_is(
    feature_cfg: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "patrol"
    assert main(["import-sumo", str(feature_cfg), str(out), "--pois", "12", "--seed", "3"]) == 0
    assert "12 POIs spread over city.net.xml (seed 3)" in capsys.readouterr().out
    pois = pd.read_csv(out / "pois.csv")
    assert len(pois) == 12
    assert main(["run", str(out), "--no-progress", "--output", str(tmp_path / "results")]) == 0
    printed = capsys.readouterr().out
    assert "900 s from 07:00:00" in printed and "traffic " in printed and "patrol fleet" in printed
    run = next((tmp_path / "results" / "patrol").iterdir())
    summary = json.loads((run / "summary.json").read_text())
    assert summary["traffic_departed"] == departures(feature_cfg.parent / "demand.trips.xml", BEGIN, END)
    assert summary["dynamics"] == "traffic" and summary["vertices"] == 12
    assert (run / "agents.parquet").is_file()
    # the same seed spreads the same POIs; spread POIs are far apart
    again = tmp_path / "again"
    assert main(["import-sumo", str(feature_cfg), str(again), "--pois", "12", "--seed", "3"]) == 0
    assert (again / "pois.csv").read_text() == (out / "pois.csv").read_text()
    xy = pois[["x", "y"]].to_numpy()
    gaps = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1)) + np.eye(len(xy)) * 1e9
    assert gaps.min(axis=1).min() > 40


def test_pois_spread_over_the_network_are_written_with_the_run(feature_cfg: Path, tmp_path: Path) -> None:
    folder = on_city(tmp_path / "sc", feature_cfg, "")
    sc = load_scenario(folder, {"graph.pois": 6, "team.starts": None, "scenario.duration": 120.0})
    road = sc.patrol_graph().road
    assert road is not None and road.generated and road.graph.n == 6
    result = run_scenario(sc)
    assert result.pois is not None and result.pois.count("\n") == 7  # header and six rows
    from patrol_sumo.run import write_run

    folder = write_run(result, tmp_path / "results")
    written = folder / "pois.csv"
    reread = load_scenario(tmp_path / "sc", {"graph.pois": str(written), "team.starts": None})
    assert [s.edge for s in reread.patrol_graph().road.stops] == [s.edge for s in road.stops]  # type: ignore[union-attr]


def test_fastest_routing_drives_round_a_slowed_road(city: Path) -> None:
    import libsumo

    over = {"strategy.name": "sebs", "scenario.duration": 900.0}
    times = {}
    for routing in ("fixed", "fastest"):
        sc = load_scenario(city, over | {"vehicle.routing": routing})
        road = sc.patrol_graph().road
        assert road is not None
        slow = road.routes[(2, 0)][1]  # a road in the middle of the route from POI 2 to POI 0
        driven_2_0, same, other = [], 0, 0
        with Simulation(sc) as sim:
            sim.run_until(1.0)
            libsumo.edge.setMaxSpeed(slow, 0.5)  # as a user's TraCI call (or a jam) would
            while not sim.done:
                for a in sim.step():
                    target = sim.agents[a.agent].target
                    driven = tuple(libsumo.vehicle.getRoute(f"patrol{a.agent}"))
                    fixed = road.routes[(a.vertex, target)]
                    assert driven[0] == fixed[0] and driven[-1] == fixed[-1]  # from its stop to the next
                    same, other = same + (driven == fixed), other + (driven != fixed)
                    if (a.vertex, target) == (2, 0):
                        driven_2_0.append(driven)
            result = sim.run()
        v = result.visits
        times[routing] = v[(v["from_vertex"] == 2) & (v["vertex"] == 0)]["trip_time"].mean()
        assert driven_2_0
        if routing == "fixed":
            assert other == 0 and all(slow in d for d in driven_2_0)  # the layout's routes, always
        else:
            assert same > 0 and not any(slow in d for d in driven_2_0)  # round the slowed road
    assert times["fastest"] < 0.5 * times["fixed"]


def test_a_patrol_car_kept_off_a_blocked_road_waits_and_the_wait_is_counted(
    city: Path, tmp_path: Path
) -> None:
    sc = load_scenario(city)
    road = sc.patrol_graph().road
    assert road is not None
    start = road.stops[0]
    # a car parked on agent 0's start road, where the patrol car would be put, for its first 40 s
    blocker = tmp_path / "blocker.rou.xml"
    blocker.write_text(
        f'<routes><vehicle id="blocker" depart="0" departPos="{start.pos:.1f}"><route edges="{start.edge}"/>'
        f'<stop lane="{start.edge}_0" endPos="{start.pos + 1:.1f}" duration="40"/></vehicle></routes>\n'
    )
    result = run_scenario(
        load_scenario(city, {"sumo.route_files": [str(blocker)], "scenario.duration": 300.0})
    )
    s = result.summary
    assert (
        30 <= s["patrol_insertion_wait"] <= 45
        and result.agents.loc[0, "insertion_wait_s"] == s["patrol_insertion_wait"]
    )
    assert result.agents.loc[1, "insertion_wait_s"] == 0.0
    first = result.visits[(result.visits["agent"] == 0) & (result.visits["trip_time"] > 0)]["time"].min()
    assert first > 40  # it waited, and then patrolled
    assert s["traffic_departed"] == 1


def test_bristol_from_seven_applies_the_days_speeds_of_that_window() -> None:
    day = load_scenario(REPO / "scenarios" / "bristol")
    full = build_plan(day).profile
    assert full is not None
    # the extra argument makes SUMO's speeds every road's, not just the ones a patrol car will drive
    over = {
        "scenario.begin": "07:00",
        "scenario.duration": 7200.0,
        "sumo.extra_args": ["--max-depart-delay", "60"],
    }
    peak = load_scenario(REPO / "scenarios" / "bristol", over)
    assert peak.begin == 25200.0
    import libsumo

    graph = peak.patrol_graph().graph
    with Simulation(peak) as sim:
        for t in (1.0, 300.0, 3599.0, 3601.0, 7000.0):
            sim.run_until(t)
            speeds = np.array([libsumo.lane.getMaxSpeed(f"{edge_id(u, v)}_0") for u, v in graph.edges])
            assert np.allclose(speeds, peak.vehicle.max_speed * full.at(25200.0 + t), rtol=1e-9)
        result = sim.run()
    assert result.summary["profile_digest"] == full.window(25200.0).digest()
    assert result.profile is not None and np.array_equal(result.profile.at(0.0), full.at(25200.0))


def test_an_osm_extract_through_import_osm(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    osm = tmp_path / "town.osm"
    osm.write_text(small_osm())
    net = tmp_path / "town.net.xml"
    assert main(["import-osm", str(osm), str(net)]) == 0
    # POIs at OSM nodes, two of them on the one-way spur, which can be entered but not left
    (tmp_path / "pois.csv").write_text(
        "name,lat,lon\n" + "".join(f"p{k},{lat:.6f},{lon:.6f}\n" for k, (lat, lon) in enumerate(OSM_POIS))
    )
    folder = write_scenario(
        tmp_path,
        f"""
        [scenario]
        duration = 600.0
        [graph]
        source = "sumo_net"
        net = "{net.name}"
        pois = "pois.csv"
        [team]
        size = 2
        [strategy]
        name = "sebs"
        """,
    )
    assert main(["validate", str(folder)]) == 0
    assert "moved" in capsys.readouterr().out  # the spur's POIs moved into the drivable part
    result = run_scenario(load_scenario(folder))
    assert set(result.visits["vertex"]) == set(range(len(OSM_POIS))) and result.summary["teleports"] == 0


# a 5 x 5 grid of streets about 110 m apart, traffic signals in the middle, and a one-way spur off it
_LAT0, _LON0, _STEP = 51.4500, -2.6000, 0.001
OSM_POIS = [(_LAT0 + _STEP * i, _LON0 + 1.6 * _STEP * j) for i, j in ((0, 0), (1, 3), (3, 1), (4, 4), (2, 2))]
OSM_POIS += [(_LAT0 + 2 * _STEP, _LON0 + 1.6 * _STEP * 5.5)]  # on the spur


def small_osm() -> str:
    nodes, ways = [], []
    ids = {}
    for i in range(5):
        for j in range(5):
            ids[i, j] = 100 + 5 * i + j
            tag = '<tag k="highway" v="traffic_signals"/>' if (i, j) == (2, 2) else ""
            nodes.append(
                f'<node id="{ids[i, j]}" lat="{_LAT0 + _STEP * i:.6f}" lon="{_LON0 + 1.6 * _STEP * j:.6f}" '
                f'version="1">{tag}</node>'
            )
    nodes.append(
        f'<node id="900" lat="{_LAT0 + 2 * _STEP:.6f}" lon="{_LON0 + 1.6 * _STEP * 6:.6f}" version="1"/>'
    )
    way = 1
    for i in range(5):
        for line in ([ids[i, j] for j in range(5)], [ids[j, i] for j in range(5)]):
            refs = "".join(f'<nd ref="{n}"/>' for n in line)
            ways.append(f'<way id="{way}" version="1">{refs}<tag k="highway" v="residential"/></way>')
            way += 1
    ways.append(
        f'<way id="{way}" version="1"><nd ref="{ids[2, 4]}"/><nd ref="900"/>'
        '<tag k="highway" v="residential"/><tag k="oneway" v="yes"/></way>'
    )
    body = "\n".join(nodes + ways)
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6" generator="test">\n{body}\n</osm>\n'


def test_fleet_figures_are_on_for_cars_and_asked_for_robots() -> None:
    grid = REPO / "scenarios" / "synthetic" / "grid"
    robots = run_scenario(load_scenario(grid, {"scenario.duration": 200.0}))
    assert robots.summary["patrol_distance"] is None and robots.agents["distance_m"].isna().all()
    asked = run_scenario(load_scenario(grid, {"scenario.duration": 200.0, "output.fleet_figures": True}))
    s = asked.summary
    trips = asked.visits[asked.visits["trip_time"] > 0]
    graph = asked.scenario.patrol_graph().graph
    routed = sum(
        graph.length(int(a), int(b)) for a, b in zip(trips["from_vertex"], trips["vertex"], strict=True)
    )
    # every trip drives its edge, and the trips under way at the end a part of theirs
    assert routed < s["patrol_distance"] < routed + 4 * max(graph.edge_lengths)
    assert (
        s["patrol_co2"] > 0 and s["mean_idleness"] == robots.summary["mean_idleness"]
    )  # the devices only watch


def test_the_bristol_morning_peak_example_follows_the_council_volumes() -> None:
    from patrol_sumo.dynamics import BuildContext

    folder = REPO / "scenarios" / "bristol" / "roads-peak"
    sc = load_scenario(folder)
    assert (sc.begin, sc.duration) == (25200.0, 10800.0) and sc.dynamics.volume is not None
    council = pd.read_csv(REPO / "scenarios" / "bristol" / "data" / "council_weekday_multiplier.csv")
    hourly = [council[council["hhmm"].str.startswith(h)]["ratio_median"].mean() for h in ("07", "08", "09")]
    periods = sc.dynamics.periods(BuildContext(sc.patrol_graph().graph, sc.duration, sc.seed, begin=sc.begin))
    assert np.allclose(periods, [sc.dynamics.period / m for m in hourly])  # volume ∝ the multiplier
    # ten minutes of it on SUMO: the demand drives, the patrol patrols
    short = load_scenario(folder, {"scenario.duration": 600.0})
    s = run_scenario(short).summary
    assert s["traffic_departed"] > 200 and s["trips"] > 0 and s["begin"] == 25200.0


def test_a_loaded_road_network_is_cached_by_its_inputs_contents(city: Path, tmp_path: Path) -> None:
    from patrol_sumo.graph.road_net import load_road_network

    cache = tmp_path / "cache"
    first = load_road_network(city / "city.net.xml", city / "pois.csv", "delaunay", cache_dir=cache)
    files = list((cache / "roads").iterdir())
    assert len(files) == 1
    again = load_road_network(city / "city.net.xml", city / "pois.csv", "delaunay", cache_dir=cache)
    assert again.stops == first.stops and again.routes == first.routes and again.graph.same_as(first.graph)
    moved = tmp_path / "pois.csv"
    moved.write_text((city / "pois.csv").read_text().replace("75,3", "80,3"))
    other = load_road_network(city / "city.net.xml", moved, "delaunay", cache_dir=cache)
    assert len(list((cache / "roads").iterdir())) == 2 and other.stops[0].pos != first.stops[0].pos


# POIs at corners and middles of the town's streets, none at the signal (whose red a few trips hit)
TOWN_POIS = [(_LAT0 + _STEP * i, _LON0 + 1.6 * _STEP * j) for i, j in ((0, 0), (0, 4), (4, 0), (4, 4), (1, 3),
                                                                       (3, 1), (2, 0), (0, 2))]  # fmt: skip


@pytest.fixture(scope="module")
def osm_town(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The small OSM town through import-osm, its POIs at OSM nodes: a sumo_net scenario, no traffic."""
    folder = tmp_path_factory.mktemp("osm-town")
    (folder / "town.osm").write_text(small_osm())
    assert main(["import-osm", str(folder / "town.osm"), str(folder / "town.net.xml.gz")]) == 0
    (folder / "pois.csv").write_text(
        "name,lat,lon\n" + "".join(f"p{k},{lat:.6f},{lon:.6f}\n" for k, (lat, lon) in enumerate(TOWN_POIS))
    )
    return write_scenario(
        folder,
        """
        [scenario]
        duration = 3000.0
        [graph]
        source = "sumo_net"
        net = "town.net.xml.gz"
        pois = "pois.csv"
        [team]
        size = 3
        [strategy]
        name = "sebs"
        """,
    )


def test_the_driven_prior_is_the_roads_as_sumo_drives_them(osm_town: Path) -> None:
    assert (osm_town / "town.net.xml.gz").read_bytes()[:2] == b"\x1f\x8b"  # import-osm wrote it gzipped
    sc = load_scenario(osm_town)
    assert sc.prior.kind == "driven"  # a road network's default; the grid keeps free-flow
    assert load_scenario(REPO / "scenarios" / "synthetic" / "grid").prior.kind == "free-flow"
    driven = run_scenario(sc).summary
    free = run_scenario(load_scenario(osm_town, {"belief.prior": "free-flow"})).summary
    # lazy keeps its prior, so its trip bias is the prior's: the lights, turns and stops are in it
    assert driven["prior"] == "driven" and abs(driven["belief_trip_bias"]) < 0.05, driven["belief_trip_bias"]
    assert free["belief_trip_bias"] < -0.05 and driven["trips"] > 20
    # measured once: a second run reads the cached measurement
    cached = sorted((Path(os.environ["PATROL_SUMO_CACHE"]) / "calibration").glob("driven-*.json"))
    stamps = [f.stat().st_mtime_ns for f in cached]
    assert cached and run_scenario(sc).summary["belief_trip_bias"] == driven["belief_trip_bias"]
    assert [f.stat().st_mtime_ns for f in cached] == stamps


def test_a_map_draws_each_patrol_edge_along_the_roads_it_drives(osm_town: Path, tmp_path: Path) -> None:
    from patrol_sumo.report.maps import agent_positions, load_run_map

    sc = load_scenario(osm_town, {"scenario.duration": 400.0, "belief.prior": "free-flow"})
    folder = write_run(run_scenario(sc), tmp_path)
    m = load_run_map(folder)
    road = sc.patrol_graph().road
    assert road is not None and len(m.paths) == len(m.edges) and m.roads
    for (u, v), path in zip(m.edges, m.paths, strict=True):
        drawn = float(np.hypot(*np.diff(path, axis=0).T).sum())
        crossings = (
            len(road.routes[(u, v)]) - 1
        )  # the routed length is the roads', the junctions' crossings aside
        assert 0.98 * road.graph.length(u, v) < drawn < road.graph.length(u, v) + 25.0 * crossings + 1.0
        for end, poi in ((path[0], u), (path[-1], v)):  # from one POI's stop to the other's
            assert float(np.hypot(*(end - m.positions[poi]))) < road.snaps[poi].moved + 1.0
    # an agent mid-trip is on its patrol edge's roads, not on the straight line between the POIs
    visits = m.visits.sort_values("time")
    trip = visits[(visits["agent"] == 0) & (visits["trip_time"] > 0)].iloc[0]
    a, b = int(trip["from_vertex"]), int(trip["vertex"])
    mid = float(trip["time"]) - float(trip["trip_time"]) / 2
    at = agent_positions(m.visits, m.positions, mid, m.by_edge)[0]
    from sumolib.geomhelper import distancePointToPolygon

    path = m.by_edge[(a, b)]
    assert distancePointToPolygon(tuple(at), [tuple(p) for p in path]) < 1e-6
    line = (m.positions[a] + m.positions[b]) / 2  # the straight line's middle, where it used to be drawn
    assert distancePointToPolygon(tuple(line), [tuple(p) for p in path]) > 1.0
    assert main(["plot-map", str(folder), "-o", str(tmp_path / "map.png")]) == 0
