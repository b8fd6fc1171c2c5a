from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from conftest import DIAG_MAP, GRID_MAP
from patrol_sumo.cli.main import main
from patrol_sumo.errors import InputError
from patrol_sumo.graph import grid_graph, read_patrolling_sim_graph, ring_graph
from patrol_sumo.graph.sumo_net import RoadStyle, build_sumo_net


def degrees(g) -> Counter[int]:
    return Counter(len(g.neighbours(v)) for v in g.vertices)


def test_generated_grid_has_patrolling_sim_shape() -> None:
    g = grid_graph()
    assert g.n == 25
    assert len(g.undirected_edges()) == 40 and len(g.edges) == 80
    assert degrees(g) == {2: 4, 3: 12, 4: 9}
    assert g.is_symmetric and g.is_strongly_connected()
    assert {round(g.length(u, v), 9) for u, v in g.edges} == {5.7}
    # vertex 0 is the top-left corner, vertex 1 is below it (patrolling_sim numbering)
    assert g.position(0) == pytest.approx((1.425, 24.375))
    assert g.position(1) == pytest.approx((1.425, 18.675))
    assert g.neighbours(0) == (1, 5)


def test_imported_grid_equals_generated() -> None:
    imported = read_patrolling_sim_graph(GRID_MAP)
    assert imported.same_as(grid_graph(), tol=1e-9)


def test_diag_floor1_import() -> None:
    g = read_patrolling_sim_graph(DIAG_MAP)
    assert g.n == 60
    assert len(g.undirected_edges()) == 63 and g.is_symmetric
    assert g.is_strongly_connected()
    assert degrees(g) == {1: 27, 2: 6, 3: 21, 4: 6}
    by_cost = read_patrolling_sim_graph(DIAG_MAP, weights="cost")
    lengths = [by_cost.length(u, v) for u, v in by_cost.undirected_edges()]
    assert min(lengths) == pytest.approx(0.9) and max(lengths) == pytest.approx(18.25)
    assert sum(lengths) == pytest.approx(243.35)
    # Euclidean and COST lengths differ by at most 0.27 m on DIAG (spec §8)
    assert max(abs(g.length(u, v) - by_cost.length(u, v)) for u, v in g.edges) <= 0.28


def test_malformed_graph_file_names_the_problem(tmp_path: Path) -> None:
    bad = tmp_path / "bad.graph"
    bad.write_text("2\n10 10 0.1 0 0\n0 1 1 1 1 N 5\n1 2 2 1 0 X 5\n")
    with pytest.raises(InputError, match="direction 'X'"):
        read_patrolling_sim_graph(bad)
    short = tmp_path / "short.graph"
    short.write_text("3\n10 10 0.1 0 0\n0 1 1 1\n")
    with pytest.raises(InputError, match="file ends early"):
        read_patrolling_sim_graph(short)


def test_import_map_cli_writes_a_valid_scenario(tmp_path: Path, capsys) -> None:
    out = tmp_path / "diag"
    assert main(["import-map", str(DIAG_MAP), str(out)]) == 0
    assert (out / "DIAG_floor1.graph").read_bytes() == DIAG_MAP.read_bytes()
    assert main(["validate", str(out)]) == 0
    assert "ok:" in capsys.readouterr().out
    # a second import refuses to overwrite without --force
    assert main(["import-map", str(DIAG_MAP), str(out)]) == 2
    assert "use --force" in capsys.readouterr().err


def test_built_network_keeps_lengths_and_is_cached() -> None:
    import sumolib

    g = ring_graph(5, 7.5)
    style = RoadStyle(speed=1.0, width=0.8)
    net_file = build_sumo_net(g, style)
    assert build_sumo_net(g, style) == net_file  # content-hash cache hit
    net = sumolib.net.readNet(str(net_file))
    assert len(net.getEdges()) == 10
    for e in net.getEdges():
        assert e.getLength() == pytest.approx(7.5, abs=1e-3)
        # every vertex lets a vehicle turn back (degree-2 vertices included)
        assert any(
            c.getDirection() == "t"
            for c in e.getOutgoing().get(
                net.getEdge(f"{e.getToNode().getID()}_{e.getFromNode().getID()}"), []
            )
        )
    # junctions sit at the patrol vertices' coordinates (no offset), so GUI POIs and positions line up
    for v in g.vertices:
        assert net.getNode(f"v{v}").getCoord() == pytest.approx(g.position(v), abs=1e-2)
    assert build_sumo_net(ring_graph(5, 8.0), style) != net_file
