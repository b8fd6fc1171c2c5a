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
