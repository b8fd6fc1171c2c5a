from __future__ import annotations

import numpy as np
import pytest

from patrol_sumo.monitor import IdlenessMonitor


def test_time_average_idleness_by_hand() -> None:
    m = IdlenessMonitor(2)
    m.visit(0, 0.0, agent=0)
    m.visit(1, 4.0, agent=0)
    m.visit(0, 6.0, agent=0)
    m.visit(1, 10.0, agent=0)
    s = m.summary(10.0)
    # vertex 0: gaps 0, 6, 4 -> (36 + 16) / 2 = 26; vertex 1: gaps 4, 6 -> (16 + 36) / 2 = 26
    assert s.mean_idleness == pytest.approx(52 / (10 * 2))
    assert s.max_idleness == pytest.approx(6.0)
    assert s.visits == 4
    # patrolling_sim intervals: the first visit of a vertex only initialises
    assert m.intervals(0) == [6.0] and m.intervals(1) == [6.0]
    assert s.avg_interval_idleness == pytest.approx(6.0)
    assert s.complete_cycles == 1


def test_unvisited_vertex_grows_for_the_whole_run() -> None:
    m = IdlenessMonitor(2)
    m.visit(0, 0.0, agent=0)
    s = m.summary(100.0)
    # vertex 0: one gap of 100 -> 5000; vertex 1: never visited, idle from t=0 -> 5000
    assert s.mean_idleness == pytest.approx(10000 / 200)
    assert s.unvisited_vertices == 1 and s.complete_cycles == 0
    assert s.avg_interval_idleness is None


def test_series_samples_the_sawtooth() -> None:
    m = IdlenessMonitor(1)
    m.visit(0, 0.0, agent=0)
    m.visit(0, 25.0, agent=0)
    times, values = m.series(50.0, 10.0)
    assert times.tolist() == [0, 10, 20, 30, 40, 50]
    assert values[:, 0].tolist() == [0, 10, 20, 5, 15, 25]


def test_visits_out_of_order_are_rejected() -> None:
    m = IdlenessMonitor(1)
    m.visit(0, 5.0, agent=0)
    with pytest.raises(ValueError):
        m.visit(0, 4.0, agent=1)


def test_sampled_mean_matches_integral_for_fine_samples() -> None:
    rng = np.random.default_rng(0)
    m = IdlenessMonitor(3)
    t = 0.0
    for _ in range(200):
        t += float(rng.uniform(0.5, 5))
        m.visit(int(rng.integers(3)), t, agent=0)
    T = t + 3
    times, values = m.series(T, 0.001)
    assert values.mean() == pytest.approx(m.summary(T).mean_idleness, rel=1e-3)


def test_p95_vertex_interval_is_the_95th_percentile_of_each_vertexs_longest_gap() -> None:
    m = IdlenessMonitor(3)
    m.visit(0, 10.0, agent=0)  # vertex 0: gaps 10 (from the start), 30 (to the end) -> 30
    m.visit(1, 20.0, agent=0)  # vertex 1: gaps 20, 20 -> 20
    m.visit(2, 5.0, agent=0)  # vertex 2: gaps 5, 30, 5 -> 30
    m.visit(2, 35.0, agent=0)
    assert list(m.longest_gaps(40.0)) == [30.0, 20.0, 30.0]
    s = m.summary(40.0)
    # sorted 20, 30, 30: the 95th percentile sits at 1.9 of the way, between 30 and 30
    assert s.p95_vertex_interval == pytest.approx(30.0)
    assert s.max_idleness == pytest.approx(30.0)
    m2 = IdlenessMonitor(3)
    m2.visit(0, 10.0, agent=0)
    m2.visit(1, 20.0, agent=0)
    # longest gaps 30 (0: 10 then 30), 20 (1), 40 (2, never visited): sorted 20, 30, 40 -> 30 + 0.9 * 10
    assert m2.summary(40.0).p95_vertex_interval == pytest.approx(39.0)
