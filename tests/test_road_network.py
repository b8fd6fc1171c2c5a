"""A SUMO road network plus a POI list as the patrol graph (car patrol on a generated city grid)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from conftest import POIS, write_scenario
from patrol_sumo.errors import InputError
from patrol_sumo.run import run_scenario
from patrol_sumo.scenario import load_scenario
from patrol_sumo.strategies import STRATEGIES


def test_pois_snap_to_roads_and_patrol_edges_are_routed(city: Path) -> None:
    sc = load_scenario(city)
    assert sc.vehicle.kind == "car"  # road networks default to cars
    loaded = sc.patrol_graph()
    g, road = loaded.graph, loaded.road
    assert road is not None and g.n == 5
    assert g.is_strongly_connected()
    assert len({s.edge for s in road.stops}) == 5  # every POI on its own road
    for (u, v), edges in road.routes.items():
        assert edges[0] == road.stops[u].edge and edges[-1] == road.stops[v].edge
        # free-flow nominal time is at least the straight-line distance at the speed limit
        (x1, y1), (x2, y2) = g.position(u), g.position(v)
        assert g.nominal_time(u, v) >= ((x2 - x1) ** 2 + (y2 - y1) ** 2) ** 0.5 / 13.89 * 0.95


def test_cars_patrol_the_pois(city: Path) -> None:
    sc = load_scenario(city)
    result = run_scenario(sc)
    visits = result.visits
    assert set(visits["vertex"]) == set(range(5))
    loaded = sc.patrol_graph()
    trips = visits[visits["trip_time"] > 0]
    ratio = [
        row.trip_time / loaded.graph.nominal_time(row.from_vertex, row.vertex) for row in trips.itertuples()
    ]
    # SUMO trips take at least the free-flow time, and not absurdly more (junction braking, stops)
    assert min(ratio) >= 0.95 and max(ratio) < 3.0
    assert result.summary["teleports"] == 0


def test_poi_far_from_any_road_is_an_input_error(city: Path, tmp_path: Path) -> None:
    folder = write_scenario(tmp_path / "far", (city / "scenario.toml").read_text())
    (folder / "city.net.xml").symlink_to(city / "city.net.xml")
    (folder / "pois.csv").write_text(POIS + "5,Faraway,5000,5000\n")
    with pytest.raises(
        InputError, match=r"Faraway: \(5000, 5000\) is outside the network \(x 0..450, y 0..450\)"
    ):
        load_scenario(folder)
    # inside the network but no road near enough: a block's centre is 75 m from its roads
    (folder / "pois.csv").write_text(POIS + "5,Middle,75,75\n")
    with pytest.raises(InputError, match="Middle: no road for passenger within 50 m"):
        load_scenario(folder, {"graph.snap_radius": 50.0})


@pytest.mark.parametrize(
    "strategy", [name for name, cls in STRATEGIES if cls.__module__.startswith("patrol_sumo.")]
)
def test_every_strategy_drives_cars_on_the_directed_road_graph(city: Path, strategy: str) -> None:
    # routed free-flow times differ by direction here: (u, v) and (v, u) are separate belief entries
    sc = load_scenario(city, {"strategy.name": strategy, "scenario.duration": 900.0})
    result = run_scenario(sc)
    trips = result.visits[result.visits["trip_time"] > 0]
    assert sorted(trips["agent"].unique()) == [0, 1]
    graph = sc.patrol_graph().graph
    assert all(
        graph.has_edge(int(u), int(v)) for u, v in zip(trips["from_vertex"], trips["vertex"], strict=True)
    )
    assert result.summary["teleports"] == 0


@pytest.mark.filterwarnings("ignore:Module 'rtree' not available")  # sumolib's own search, the reference
def test_stops_and_routes_are_what_sumolib_finds(tmp_path: Path) -> None:
    # a random city with two-lane roads and traffic lights, and a grid (where equal routes tie)
    import subprocess

    import numpy as np
    import sumolib

    from patrol_sumo.graph.road_net import load_road_network
    from patrol_sumo.sumo_env import sumo_binary

    nets = {
        "rand": [
            "--rand",
            "--rand.iterations",
            "120",
            "--seed",
            "5",
            "--default.lanenumber",
            "2",
            "--tls.guess",
            "true",
        ],
        "grid": ["--grid", "--grid.number", "5", "--grid.length", "100", "--default.lanenumber", "1"],
    }
    for name, args in nets.items():
        net_file = tmp_path / f"{name}.net.xml"
        subprocess.run([str(sumo_binary("netgenerate")), *args, "--no-turnarounds.geometry", "false", "-o",
                        str(net_file)], check=True, capture_output=True)  # fmt: skip
        net = sumolib.net.readNet(str(net_file))
        edges = [e for e in net.getEdges() if e.getLength() > 30]
        rng = np.random.default_rng(3)
        chosen = [edges[k] for k in rng.choice(len(edges), size=15, replace=False)]
        rows = ["x,y"]
        for e in chosen:
            (x1, y1), (x2, y2) = e.getShape()[0], e.getShape()[-1]
            rows.append(f"{(x1 + x2) / 2 + 0.7:.3f},{(y1 + y2) / 2 + 0.4:.3f}")
        (tmp_path / f"{name}.csv").write_text("\n".join(rows) + "\n")
        road = load_road_network(net_file, tmp_path / f"{name}.csv", "complete", cache_dir=tmp_path / "cache")
        for (x, y), stop in zip(road.graph.positions.tolist(), road.stops, strict=True):
            near = sorted((d, e.getID()) for e, d in net.getNeighboringEdges(x, y, 200.0)
                          if e.allows("passenger") and e.getLength() > 10)  # fmt: skip
            assert stop.edge == near[0][1] and stop.lane == 0  # every road here is drivable, lane 0 too
            pos, _ = net.getEdge(stop.edge).getLane(0).getClosestLanePosAndDist((x, y))
            assert stop.pos == min(max(pos, 5.0), net.getEdge(stop.edge).getLength() - 1.0)
        for (a, b), route in road.routes.items():
            path, _ = net.getShortestPath(net.getEdge(road.stops[a].edge), net.getEdge(road.stops[b].edge),
                                          vClass="passenger")  # fmt: skip
            assert route == tuple(e.getID() for e in path), (name, a, b)


def test_loading_and_running_on_a_road_network_warns_of_nothing(city: Path, tmp_path: Path) -> None:
    # sumolib's "Module 'rtree' not available" reached users on every road-network run
    import warnings

    from patrol_sumo.graph.road_net import load_road_network

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_road_network(city / "city.net.xml", city / "pois.csv", "delaunay", cache_dir=tmp_path)
        run_scenario(load_scenario(city, {"scenario.duration": 60.0}))


@pytest.fixture(scope="module")
def rand_city(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A netgenerate city with two lanes and a sidewalk each way, traffic lights and curved roads."""
    import subprocess

    from patrol_sumo.sumo_env import sumo_binary

    net = tmp_path_factory.mktemp("rand-city") / "city.net.xml"
    subprocess.run(
        [str(sumo_binary("netgenerate")), "--rand", "--rand.iterations", "150", "--seed", "11",
         "--default.lanenumber", "2", "--tls.guess", "true", "--sidewalks.guess", "true",
         "--no-turnarounds.geometry", "false", "-o", str(net)],
        check=True, capture_output=True,
    )  # fmt: skip
    return net


def test_the_network_reader_reads_what_sumolib_reads(rand_city: Path, tmp_path: Path) -> None:
    import gzip

    import numpy as np
    import sumolib

    from patrol_sumo.graph.road_model import VEHICLE_CLASSES, read_road_model

    text = rand_city.read_text(encoding="utf-8")
    # what a hand-edited network may hold: a commented-out road, single quotes, an entity in a name
    first = text.index("<edge id=", text.index("<location"))
    text = text[:first] + '<!-- <edge id="ghost" from="a" to="b"> -->\n' + text[first:]
    text = text.replace('<edge id="', "<edge name='A &amp; B' id=\"", 1)
    # every other lane with its index last (not netconvert's order: read attribute by attribute)
    lanes = iter(range(10**9))
    text = re.sub(
        r'(<lane id="[^":]*") (index="\d+")([^>]*?)(/?>)',
        lambda m: m.group(0) if next(lanes) % 2 else f"{m.group(1)}{m.group(3)} {m.group(2)}{m.group(4)}",
        text,
    )
    edited = tmp_path / "edited.net.xml.gz"
    edited.write_bytes(gzip.compress(text.encode()))
    net = sumolib.net.readNet(str(rand_city), withInternal=False)
    for file in (rand_city, edited):
        model = read_road_model(file)
        assert list(model.ids) == [e.getID() for e in net.getEdges()] and "ghost" not in model.index
        for i, e in enumerate(net.getEdges()):
            assert (model.from_node[i], model.to_node[i]) == (e.getFromNode().getID(), e.getToNode().getID())
            assert model.length[i] == e.getLength() and model.speed[i] == e.getSpeed()
            assert model.edge_shape(i) == [tuple(p) for p in e.getShape(True)]
            assert [lane.allowed for lane in model.lanes[i]] == [
                frozenset(c for c in VEHICLE_CLASSES if lane.allows(c)) for lane in e.getLanes()
            ]
            box = model.boxes[i]
            points = np.array([p[:2] for lane in e.getLanes() for p in lane.getShape()])
            assert (points >= box[:2] - 1e-9).all() and (points <= box[2:] + 1e-9).all()
        graph = model.successors("passenger")
        for i, e in enumerate(net.getEdges()):
            mine = {model.ids[j] for j in graph[i].indices}
            assert mine == {o.getID() for o in e.getAllowedOutgoing("passenger")}, e.getID()
    cut = tmp_path / "cut.net.xml"
    cut.write_text(text[: len(text) // 2], encoding="utf-8")
    with pytest.raises(InputError, match="it ends before </net>"):
        read_road_model(cut)


def test_pois_spread_evenly_over_distinct_roads(rand_city: Path) -> None:
    import numpy as np

    from patrol_sumo.graph.road_model import read_road_model
    from patrol_sumo.graph.road_net import MIN_STOP_ROAD, spread_pois

    model = read_road_model(rand_city)
    usable = model.largest_part("passenger") & (model.length > MIN_STOP_ROAD)
    labels, coords = spread_pois(model, usable, 30, seed=4)
    assert labels == [f"poi{i}" for i in range(30)] and spread_pois(model, usable, 30, seed=4)[1] == coords
    assert spread_pois(model, usable, 30, seed=5)[1] != coords
    xy = np.array(coords)
    # each POI on a road of its own: its point lies on a usable road's lane 0 (one road each)
    lanes = model.lane_points
    owners = set()
    for x, y in coords:
        hit = np.flatnonzero(np.hypot(lanes.xy[:, 0] - x, lanes.xy[:, 1] - y) < 1e3)
        assert len(hit)
        owners.add(min(range(len(model.ids)), key=lambda e: _distance(model, e, x, y)))
    assert len(owners) == 30 and all(usable[e] for e in owners)
    # even: no road's middle is much further from its nearest POI than POIs are from each other
    mids = np.array(
        [np.mean(model.edge_shape(int(e), junctions=False), axis=0) for e in np.flatnonzero(usable)]
    )
    reach = np.sqrt(((mids[:, None, :] - xy[None]) ** 2).sum(-1)).min(axis=1).max()
    apart = np.sort(np.sqrt(((xy[:, None, :] - xy[None]) ** 2).sum(-1)), axis=1)[:, 1]
    assert reach < 2.0 * float(np.median(apart)), (reach, np.median(apart))


def _distance(model: object, e: int, x: float, y: float) -> float:
    from sumolib.geomhelper import distancePointToPolygon

    return float(distancePointToPolygon((x, y), model.edge_shape(e, junctions=False)))  # type: ignore[attr-defined]


def test_a_bounded_route_search_finds_what_a_whole_search_finds(rand_city: Path) -> None:
    from patrol_sumo.graph.road_model import read_road_model
    from patrol_sumo.graph.road_net import _shortest_paths

    model = read_road_model(rand_city)
    part = [int(e) for e in model.largest_part("passenger").nonzero()[0]]
    stops = part[::7][:12]
    pairs = [(a, b) for a in range(len(stops)) for b in range(len(stops)) if a != b]
    whole = _shortest_paths(model, "passenger", stops, pairs)
    assert _shortest_paths(model, "passenger", stops, pairs, {a: 1e6 for a in range(len(stops))}) == whole
    # a bound too short for every target: searched again without one, the same routes
    assert _shortest_paths(model, "passenger", stops, pairs, {a: 0.0 for a in range(len(stops))}) == whole
    assert all(
        p is not None and p[0] == stops[a] and p[-1] == stops[b]
        for (a, b), p in zip(pairs, whole, strict=True)
    )
