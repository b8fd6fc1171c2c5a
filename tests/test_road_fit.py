"""Per-road speed factors by NNLS, and the Bristol arterial network built from the OSM extract."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import REPO, SHARED
from patrol_sumo.dynamics.road_fit import fit_road_factors
from patrol_sumo.run import catalog
from patrol_sumo.scenario import load_scenario

ROADS = REPO / "scenarios" / "bristol-roads"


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


def test_bristol_arterial_network_routes_every_patrol_edge() -> None:
    if not (SHARED / "data" / "bristol" / "spdatalarge_bristol_ways.geojson").exists():
        pytest.skip(
            f"Bristol OSM extract not found under {SHARED} (the shared data sits beside the repo in CI)"
        )
    sc = load_scenario(ROADS, catalog())
    loaded = sc.graph.load(sc.vehicle.max_speed)
    assert loaded.road is not None and loaded.graph.n == 16
    assert len({s.edge for s in loaded.road.stops}) == 16  # each residence on its own road
    assert set(loaded.road.routes) == set(loaded.graph.edges)
    from patrol_sumo.dynamics.sources import BuildContext

    v = sc.vehicle
    plan = sc.dynamics.build(
        BuildContext(loaded.graph, 86400.0, 1, vehicle=(v.max_speed, v.accel, v.decel), road=loaded.road)
    )
    fit = plan.road_fit
    assert fit is not None and fit.factors.shape[1] == 144
    # roads are shared by several routes, so per-edge profiles cannot all be met exactly: ~9 % RMS
    assert fit.residuals.mean() < 0.15
