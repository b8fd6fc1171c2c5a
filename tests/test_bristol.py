"""Bristol: POI graph, synthetic city profile against the council's data, replay on the abstract network."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import REPO
from patrol_sumo.dynamics import BuildContext
from patrol_sumo.dynamics.tables import SyntheticCitySource, TravelTimesSource
from patrol_sumo.errors import InputError
from patrol_sumo.run import run_scenario
from patrol_sumo.scenario import load_scenario
from patrol_sumo.travel.synthetic import CityProfileParams, city_multiplier
from patrol_sumo.travel.table import TravelTimeTable, mean_pairwise_correlation

BRISTOL = REPO / "scenarios" / "bristol"
COUNCIL = BRISTOL / "data"  # Bristol City Council journey times (OGL v3.0; see DATA.md)


def bristol_graph():  # type: ignore[no-untyped-def]
    sc = load_scenario(BRISTOL)
    return sc, sc.patrol_graph().graph


def test_the_patrol_graph_over_the_residences() -> None:
    sc, g = bristol_graph()
    assert sc.vehicle.kind == "car" and g.n == 16 and g.is_strongly_connected() and g.is_symmetric
    # Delaunay neighbours, both directions: a planar triangulation has at most 3n - 6 edges
    assert 16 <= len(g.edges) // 2 <= 3 * 16 - 6
    for u, v in g.edges:
        (x1, y1), (x2, y2) = g.position(u), g.position(v)
        assert g.length(u, v) == pytest.approx(1.3 * np.hypot(x2 - x1, y2 - y1))


def synthetic_table() -> TravelTimeTable:
    _, g = bristol_graph()
    return SyntheticCitySource(seed=1).table(g)


def test_synthetic_profile_is_labelled_complete_and_never_below_free_flow(tmp_path: Path) -> None:
    t = synthetic_table()
    assert t.meta["synthetic"] is True and "SYNTHETIC" in t.meta["note"] and t.slots == 144
    _, g = bristol_graph()
    t.validate("synthetic", list(g.edges))
    m = t.frame["duration_s"] / t.frame["static_duration_s"]
    assert m.min() >= 1.0
    t.save(tmp_path / "p.csv")
    back = TravelTimeTable.load(tmp_path / "p.csv")
    assert (
        back.meta["synthetic"] is True and back.frame["duration_s"].tolist() == t.frame["duration_s"].tolist()
    )


def test_synthetic_profile_matches_public_figures_and_council_data() -> None:
    t = synthetic_table()
    _, d = t.matrix("duration_s")
    _, s = t.matrix("static_duration_s")
    m = d / s
    city = m.mean(axis=0)
    bcc = pd.read_csv(COUNCIL / "council_weekday_multiplier.csv")["ratio_median"].to_numpy()
    # whole-trip all-day mean about 1.29 (TomTom 29-32 %, the paper's lazy 1.24-1.35): within 1.22-1.36
    assert 1.22 <= m.mean() <= 1.36
    # peaks where the council's link data has them: AM 08:40 and PM 17:20, each within 40 minutes
    am, pm = int(np.argmax(city[36:66])) + 36, int(np.argmax(city[90:120])) + 90
    assert abs(am - int(np.argmax(bcc[36:66])) - 36) <= 4 and abs(pm - int(np.argmax(bcc[90:120])) - 90) <= 4
    assert city[pm] > city[am] > 1.5 and bcc[pm] > bcc[am]  # PM peak the higher, as in the data
    # same daily shape as the council's median curve, scaled down for whole trips (a ≈ 0.65 in the notes)
    assert np.corrcoef(city, bcc)[0, 1] > 0.9
    assert 0.5 <= (city.mean() - 1) / (bcc.mean() - 1) <= 0.8
    # inter-edge correlation: the paper's 0.736; the council's 29 sections give 0.707
    prof = pd.read_csv(COUNCIL / "council_weekday_section_times.csv")
    sections = prof.pivot(index="section_key", columns="slot", values="tt_median_s")
    council = mean_pairwise_correlation(sections.to_numpy())
    ours = mean_pairwise_correlation(d)
    assert abs(ours - 0.736) <= 0.08 and abs(ours - council) <= 0.1


def test_city_multiplier_shape() -> None:
    p = CityProfileParams()
    h = np.arange(144) / 6
    c = city_multiplier(h, p)
    assert c[:30].max() < 1.05 and c[52] > 1.6 and c[104] > c[52]  # quiet night, AM and PM peaks


def test_replay_on_the_abstract_network_reproduces_the_profile() -> None:
    # one car, 10 h from midnight (the AM peak included); every trip that starts and ends in one slot
    sc = load_scenario(BRISTOL, {"team.size": 1, "team.starts": [0], "scenario.duration": 36000.0})
    r = run_scenario(sc)
    _, g = bristol_graph()
    d = SyntheticCitySource(seed=1).table(g).frame.set_index(["origin", "destination", "slot"])["duration_s"]
    v = r.visits[r.visits["trip_time"] > 0].iloc[1:]  # the first trip has SUMO's insertion step
    dep = v["time"] - v["trip_time"]
    inside = ((dep // 600) == ((v["time"] - 1e-6) // 600)).to_numpy()
    expected = np.array(
        [
            d[(int(a), int(b), int(t // 600))]
            for a, b, t in zip(v["from_vertex"], v["vertex"], dep, strict=True)
        ]
    )
    err = (v["trip_time"].to_numpy() - expected)[inside]
    assert inside.sum() > 300
    # SUMO reports arrivals at whole steps (1 s), and the ramps are matched to within a fraction of a second
    assert np.abs(err).max() <= 2.0 and abs(err.mean()) < 1.0


def test_a_travel_time_table_file_replays_and_is_checked(tmp_path: Path) -> None:
    sc, g = bristol_graph()
    t = synthetic_table()
    t.save(tmp_path / "profile.parquet")
    ctx = BuildContext(g, 86400.0, 1, vehicle=(sc.vehicle.max_speed, sc.vehicle.accel, sc.vehicle.decel))
    a = TravelTimesSource(file=str(tmp_path / "profile.parquet")).build(ctx).profile
    b = SyntheticCitySource(seed=1).build(ctx).profile
    assert a is not None and b is not None and np.allclose(a.factors, b.factors)
    broken = t.frame[~((t.frame["origin"] == 0) & (t.frame["slot"] == 7))]
    TravelTimeTable(broken, t.meta).save(tmp_path / "broken.csv")
    with pytest.raises(InputError, match=r"broken.csv: slot: \d+ edge-slots missing, e.g. 0->\d+ in slot 7"):
        TravelTimesSource(file=str(tmp_path / "broken.csv")).build(ctx)
