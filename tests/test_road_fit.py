"""Per-road speed factors by NNLS, and the Bristol arterial network built from the OSM extract."""

from __future__ import annotations

import json

import numpy as np
import pytest

from conftest import REPO
from patrol_sumo.dynamics.road_fit import fit_road_factors
from patrol_sumo.scenario import load_scenario

ROADS = REPO / "scenarios" / "bristol" / "roads"


def test_nnls_recovers_road_multipliers_when_the_system_is_exact() -> None:
    rng = np.random.default_rng(0)
    usage = np.where(rng.random((30, 12)) < 0.3, rng.uniform(5, 60, (30, 12)), 0.0)
    usage[np.arange(12), np.arange(12)] += 20.0  # every road used by some route
    truth = rng.uniform(1.0, 2.5, (12, 3))
    targets = usage @ truth
    fit = fit_road_factors(
        usage, targets, tuple(f"r{i}" for i in range(12)), np.array([0.0, 600.0, 1200.0]), pull=1e-6
    )
    assert fit.max_residual < 1e-3
    assert 1.0 / fit.factors == pytest.approx(truth, rel=1e-3)


def test_nnls_keeps_multipliers_above_the_floor() -> None:
    usage = np.array([[10.0, 10.0], [10.0, 0.0]])
    targets = np.array([[5.0], [20.0]])  # the first route wants road 2 faster than allowed
    fit = fit_road_factors(usage, targets, ("a", "b"), np.array([0.0]), min_multiplier=0.5)
    assert (1.0 / fit.factors >= 0.5 - 1e-9).all() and fit.max_residual > 0.1


@pytest.mark.slow
def test_bristol_arterial_network_routes_every_patrol_edge() -> None:
    sc = load_scenario(ROADS)
    loaded = sc.patrol_graph()
    assert loaded.road is not None and loaded.graph.n == 16
    assert len({s.edge for s in loaded.road.stops}) == 16  # each residence on its own road
    assert set(loaded.road.routes) == set(loaded.graph.edges)
    from patrol_sumo.dynamics import BuildContext

    v = sc.vehicle
    plan = sc.dynamics.build(
        BuildContext(loaded.graph, 86400.0, 1, vehicle=(v.max_speed, v.accel, v.decel), road=loaded.road)
    )
    fit = plan.road_fit
    assert fit is not None and fit.factors.shape[1] == 144
    # roads are shared by several routes, so per-edge profiles cannot all be met exactly: ~13 % RMS
    assert fit.residuals.mean() < 0.15


@pytest.mark.slow
def test_replay_on_the_road_network_matches_the_profile_within_tolerance() -> None:
    from patrol_sumo.dynamics.tables import SyntheticCitySource
    from patrol_sumo.run import run_scenario

    sc = load_scenario(ROADS, {"team.size": 1, "team.starts": [0], "scenario.duration": 36000.0})
    r = run_scenario(sc)
    s = r.summary
    assert s["road_fit_rms_residual"] is not None and s["road_fit_rms_residual"] < 0.15
    g = sc.patrol_graph().graph
    d = SyntheticCitySource(seed=1).table(g).frame.set_index(["origin", "destination", "slot"])["duration_s"]
    v = r.visits[r.visits["trip_time"] > 0].iloc[1:]
    dep = v["time"] - v["trip_time"]
    inside = ((dep // 600) == ((v["time"] - 1e-6) // 600)).to_numpy()
    expected = np.array(
        [
            d[(int(a), int(b), int(t // 600))]
            for a, b, t in zip(v["from_vertex"], v["vertex"], dep, strict=True)
        ]
    )
    rel = np.abs(v["trip_time"].to_numpy() - expected)[inside] / expected[inside]
    # real roads add junction and turn delays that vary with the speeds, and shared roads cannot
    # meet every route's profile: stated tolerance, median relative error <= 25 % (measured: 12.9 %)
    assert inside.sum() > 100 and np.median(rel) <= 0.25, np.median(rel)


OSM = """<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6">
  <node id="1" lat="51.4500" lon="-2.6000"/>
  <node id="2" lat="51.4500" lon="-2.5950"/>
  <node id="3" lat="51.4530" lon="-2.5950"/>
  <node id="4" lat="51.4530" lon="-2.6000"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/>
    <tag k="highway" v="residential"/><tag k="maxspeed" v="20 mph"/></way>
  <way id="11"><nd ref="3"/><nd ref="4"/><nd ref="1"/><tag k="highway" v="residential"/></way>
</osm>
"""


@pytest.mark.filterwarnings("ignore:Module 'rtree' not available")  # sumolib's own search, in the test
def test_import_osm_builds_a_geo_referenced_network(tmp_path) -> None:  # type: ignore[no-untyped-def]
    import sumolib

    from patrol_sumo.cli.main import main

    (tmp_path / "tiny.osm").write_text(OSM)
    out = tmp_path / "tiny.net.xml"
    assert main(["import-osm", str(tmp_path / "tiny.osm"), str(out)]) == 0
    net = sumolib.net.readNet(str(out))
    assert len(net.getEdges()) >= 4 and net.hasGeoProj()
    x, y = net.convertLonLat2XY(-2.5975, 51.4500)
    assert net.getNeighboringEdges(x, y, 20)  # the southern street is where the OSM data puts it
    assert main(["import-osm", str(tmp_path / "tiny.osm"), str(out)]) == 2  # no silent overwrite


def square_roads_geojson() -> str:
    # a 2x2 block of roads ~700 m a side around (-2.600, 51.450), the middle east-west one at 20 mph
    lon = [-2.605, -2.600, -2.595]
    lat = [51.447, 51.450, 51.453]
    lines = [([[x, y] for x in lon], "20 mph" if i == 1 else "30 mph") for i, y in enumerate(lat)]
    lines += [([[x, y] for y in lat], "30 mph") for x in lon]
    features = [
        {
            "type": "Feature",
            "properties": {"highway": "road", "maxspeed": speed},
            "geometry": {"type": "LineString", "coordinates": coords},
        }
        for coords, speed in lines
    ]
    return json.dumps({"type": "FeatureCollection", "features": features})


def test_geojson_roads_source_builds_a_network_and_snaps_pois(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from conftest import write_scenario

    (tmp_path / "roads.geojson").write_text(square_roads_geojson())
    (tmp_path / "pois.csv").write_text(
        "id,name,lat,lon\n0,SW,51.4471,-2.6025\n1,NE,51.4529,-2.5975\n2,C,51.4501,-2.5990\n"
    )
    folder = write_scenario(
        tmp_path,
        """
        [graph]
        source = "geojson"
        geojson = "roads.geojson"
        pois = "pois.csv"
        edges = "complete"
        snap_radius = 100.0
        [vehicle]
        type = "car"
        [team]
        size = 1
        """,
    )
    sc = load_scenario(folder)
    loaded = sc.patrol_graph()
    assert loaded.road is not None and loaded.graph.n == 3
    assert set(loaded.road.routes) == set(loaded.graph.edges) and len(loaded.graph.edges) == 6
    # SW corner to NE corner is at least the Manhattan distance on the block (~350 m + ~650 m)
    assert loaded.graph.length(0, 1) >= 900.0
