"""Speed profiles: calibration of the synthetic ones (spec §4.2), replay, files (no SUMO)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from patrol_sumo.dynamics import DYNAMICS, BuildContext, SpeedProfile
from patrol_sumo.dynamics.generated import ClosuresSource
from patrol_sumo.dynamics.replay import ReplaySource
from patrol_sumo.errors import InputError
from patrol_sumo.graph.generators import grid_graph, ring_graph

BIG = grid_graph(10, 10)  # 180 undirected edges


def profiles(kind: str, seeds: range = range(1, 6)) -> list[SpeedProfile]:
    out = []
    for s in seeds:
        p = DYNAMICS.get(kind)(seed=s).build(BuildContext(BIG, 2500.0, 0)).profile  # type: ignore[call-arg]
        assert p is not None
        out.append(p)
    return out


@pytest.mark.parametrize(
    ("kind", "inverse_mean", "rel"),
    # spec §4.2 calibration targets; tolerance covers 5 instances x 180 edges x 2500 s
    [("blockages", 2.93, 0.05), ("fast-walk", 3.9, 0.04), ("smooth-walk", 1.21, 0.08)],
)
def test_synthetic_profiles_match_the_spec_calibration(kind: str, inverse_mean: float, rel: float) -> None:
    ps = profiles(kind)
    assert np.mean([p.inverse_mean(2500) for p in ps]) == pytest.approx(inverse_mean, rel=rel)
    f = np.concatenate([p.factors for p in ps])
    assert f.min() >= 0.1 - 1e-12
    if kind == "blockages":
        assert np.mean([p.blocked_fraction(2500) for p in ps]) == pytest.approx(0.2, abs=0.03)
        assert set(np.unique(f)) == {0.1, 1.0}
    elif kind == "fast-walk":
        assert f.max() <= 1.0
    else:
        assert f.max() > 1.0  # smooth walk may be faster than nominal


def test_edges_are_independent_and_directions_alike() -> None:
    (p,) = profiles("fast-walk", range(7, 8))
    idx = p.index
    for u, v in BIG.edges[:20]:
        assert np.array_equal(p.factors[idx[(u, v)]], p.factors[idx[(v, u)]])
    undirected = np.array([p.factors[idx[e]] for e in BIG.undirected_edges()])
    corr = np.corrcoef(undirected)
    assert abs(corr[np.triu_indices_from(corr, 1)].mean()) < 0.05


def test_profile_instances_are_seeded_and_saved_exactly(tmp_path: Path) -> None:
    a, b = profiles("blockages", range(3, 4))[0], profiles("blockages", range(3, 4))[0]
    c = profiles("blockages", range(4, 5))[0]
    assert a.digest() == b.digest() != c.digest()
    # an edge's series does not depend on the rest of the graph
    small = DYNAMICS.get("blockages")(seed=3).build(BuildContext(grid_graph(3, 3), 2500.0, 0)).profile  # type: ignore[call-arg]
    assert small is not None and np.array_equal(
        small.factors[small.index[(0, 1)]], a.factors[a.index[(0, 1)]]
    )
    a.save(tmp_path / "profile.parquet")
    back = SpeedProfile.load(tmp_path / "profile.parquet")
    assert back.digest() == a.digest() and back.kind == "blockages"


def test_hold_and_linear_sampling() -> None:
    p = SpeedProfile(((0, 1),), np.array([0.0, 10.0]), np.array([[1.0, 0.5]]), "hold")
    assert p.at(9.99)[0] == 1.0 and p.at(10.0)[0] == 0.5 and p.at(99.0)[0] == 0.5
    assert p.next_change(3.0, 1.0) == 10.0 and p.next_change(10.0, 1.0) == float("inf")
    lin = SpeedProfile(((0, 1),), np.array([0.0, 10.0]), np.array([[1.0, 0.5]]), "linear")
    assert lin.at(5.0)[0] == pytest.approx(0.75) and lin.next_change(3.0, 1.0) == 4.0
    assert p.inverse_mean(20.0) == pytest.approx((10 * 1 + 10 * 2) / 20)


def test_closures_slow_chosen_edges_in_their_window() -> None:
    g = ring_graph(6, 20.0)
    p = ClosuresSource(edges=((0, 1),), factor=0.1, start=100.0, end=400.0).build(BuildContext(g, 1000.0, 0))
    assert p.profile is not None
    prof, idx = p.profile, p.profile.index
    assert list(prof.times) == [0.0, 100.0, 400.0]
    assert prof.at(50.0)[idx[(0, 1)]] == 1.0 and prof.at(150.0)[idx[(0, 1)]] == 0.1
    assert prof.at(150.0)[idx[(1, 0)]] == 0.1 and prof.at(150.0)[idx[(1, 2)]] == 1.0
    assert prof.at(400.0)[idx[(0, 1)]] == 1.0


def write_table(path: Path, rows: list[str]) -> Path:
    path.write_text("from,to,time,travel_time\n" + "\n".join(rows) + "\n")
    return path


def test_replay_turns_travel_times_into_factors(tmp_path: Path) -> None:
    g = ring_graph(3, 20.0)
    rows = [
        f"{u},{v},{t},{120 if (u, v, t) == (0, 2, 600) else x}"  # one edge slower in the second slot
        for u, v in g.edges
        for t, x in ((0, 40), (600, 80), (1200, 40))
    ]
    src = ReplaySource(file=str(write_table(tmp_path / "t.csv", rows)))
    prof = src.build(BuildContext(g, 1800.0, 0)).profile
    assert prof is not None and prof.kind == "replay"
    i = prof.index
    assert prof.at(0.0)[i[(0, 1)]] == 1.0 and prof.at(700.0)[i[(0, 1)]] == 0.5  # min 40 / 80
    assert prof.at(700.0)[i[(0, 2)]] == pytest.approx(40 / 120)
    lin = ReplaySource(file=src.file, interpolation="linear").build(BuildContext(g, 1800.0, 0)).profile
    assert lin is not None and lin.at(300.0)[i[(0, 1)]] == pytest.approx(0.75)
    nominal = ReplaySource(file=src.file, reference="nominal").build(BuildContext(g, 1800.0, 0)).profile
    assert nominal is not None and nominal.at(0.0)[i[(0, 1)]] == pytest.approx(20 / 40)


def test_bad_replay_tables_name_the_file_and_column(tmp_path: Path) -> None:
    g = ring_graph(3, 20.0)
    bad_col = tmp_path / "a.csv"
    bad_col.write_text("from,to,when,travel_time\n0,1,0,5\n")
    with pytest.raises(InputError, match="a.csv: time: missing column"):
        ReplaySource(file=str(bad_col)).build(BuildContext(g, 100.0, 0))
    bad_value = write_table(tmp_path / "b.csv", ["0,1,0,5", "0,1,600,fast"])
    with pytest.raises(
        InputError, match="b.csv: travel_time: row 3: expected a positive travel time in seconds, got .fast."
    ):
        ReplaySource(file=str(bad_value)).build(BuildContext(g, 100.0, 0))
    bad_edge = write_table(tmp_path / "c.csv", ["0,1,0,5", "7,8,0,5"])
    with pytest.raises(InputError, match=r"c.csv: from,to: not patrol edges of the graph: \[\(7, 8\)\]"):
        ReplaySource(file=str(bad_edge)).build(BuildContext(g, 100.0, 0))
