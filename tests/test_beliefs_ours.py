"""Our belief layers beyond the paper: decay to the prior, the Kalman filter, and the oracle."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from patrol_sumo.beliefs.decay import DecayParams, DecayToPriorBelief
from patrol_sumo.beliefs.kalman import AdaptiveKalmanBelief, AdaptiveKalmanParams, KalmanBelief, KalmanParams
from patrol_sumo.dynamics import SpeedProfile
from patrol_sumo.errors import InputError
from patrol_sumo.run import run_scenario
from patrol_sumo.run.setup import build_layout
from patrol_sumo.run.truth import TripOracle, TrueWeights, edge_matrix
from patrol_sumo.scenario import load_scenario
from test_beliefs import beliefs_of, ctx, path3

GRID = Path(__file__).resolve().parents[1] / "scenarios" / "synthetic" / "grid"


def test_decay_prior_relaxes_each_edge_to_its_own_prior() -> None:
    b = DecayToPriorBelief(DecayParams(mode="code", factor=0.5), ctx(path3()))
    b.observe((2, 3), 50.0, 5.0, own=True)  # 2-3: 50; the others at their priors stay
    assert beliefs_of(b.weights(5.0)) == pytest.approx([10, 20, 50])
    b.observe((0, 1), 4.0, 9.0, own=True)  # 2-3 moves half way back to its prior 30 (not to the mean)
    assert beliefs_of(b.weights(9.0)) == pytest.approx([4, 20, 40])
    b.observe((1, 2), 26.0, 12.0, own=False)  # a teammate's measurement only overwrites
    assert beliefs_of(b.weights(12.0)) == pytest.approx([4, 26, 40])


def test_kalman_fuses_an_observation_with_the_known_gain() -> None:
    p = KalmanParams(tau=100.0, sigma=0.5, noise=0.25)
    b = KalmanBelief(p, ctx(path3()))
    assert beliefs_of(b.weights(0.0)) == pytest.approx(np.array([10, 20, 30]) * math.exp(0.125))
    b.observe((0, 1), 20.0, 50.0, own=True)  # log ratio log 2, prior variance 0.25, noise 0.0625
    gain = 0.25 / (0.25 + 0.0625)
    m, var = gain * math.log(2), (1 - gain) * 0.25
    w = b.weights(50.0)
    assert w[0, 1] == pytest.approx(10 * math.exp(m + var / 2)) and w[1, 0] == w[0, 1]
    # tau later the state has relaxed by e^-1 and the variance grown back towards sigma^2
    keep = math.exp(-1.0)
    later = b.weights(150.0)[0, 1]
    assert later == pytest.approx(10 * math.exp(m * keep + (var * keep**2 + 0.25 * (1 - keep**2)) / 2))
    median = KalmanBelief(KalmanParams(tau=100.0, sigma=0.5, noise=0.25, expected=False), ctx(path3()))
    median.observe((0, 1), 20.0, 50.0, own=True)
    assert median.weights(50.0)[0, 1] == pytest.approx(10 * math.exp(m))


def test_kalman_takes_a_late_observation_with_less_weight() -> None:
    p = KalmanParams(tau=100.0, sigma=0.5, noise=0.25)
    on_time, late = KalmanBelief(p, ctx(path3())), KalmanBelief(p, ctx(path3()))
    for b in (on_time, late):
        b.observe((1, 2), 20.0, 100.0, own=True)  # at the prior
    on_time.observe_measured((0, 1), 20.0, 100.0, 100.0, own=False)
    late.observe_measured((0, 1), 20.0, 100.0, 101.0, own=False)  # the same, received later: same
    assert on_time.weights(101.0)[0, 1] == late.weights(101.0)[0, 1]
    older = KalmanBelief(p, ctx(path3()))
    older.observe((0, 1), 10.0, 200.0, own=True)  # the edge was measured at its prior at t = 200
    older.observe_measured((0, 1), 20.0, 150.0, 201.0, own=False)  # then news from t = 150 arrive
    fresh = KalmanBelief(p, ctx(path3()))
    fresh.observe((0, 1), 10.0, 200.0, own=True)
    fresh.observe((0, 1), 20.0, 200.0, own=True)
    lo, mid, hi = 10 * math.exp(0), older.weights(200.0)[0, 1], fresh.weights(200.0)[0, 1]
    assert lo < mid < hi  # the old slow trip counts, but less than a fresh one


def grid_profile(layout, factors: np.ndarray, times: np.ndarray) -> SpeedProfile:  # type: ignore[no-untyped-def]
    edges = layout.graph.edges
    return SpeedProfile(edges, times, np.tile(factors, (len(edges), 1)), "hold", "test")


def test_oracle_equals_the_truth_under_a_constant_factor_and_looks_ahead() -> None:
    sc = load_scenario(GRID, {})
    layout = build_layout(sc)
    step, duration = sc.sumo.step_length, 1000.0
    flat = grid_profile(layout, np.array([0.5]), np.array([0.0]))
    oracle = TripOracle(layout, sc.vehicle, step, flat, duration)
    truth = TrueWeights(
        layout, sc.vehicle, step, edge_matrix(layout.graph, np.ones(len(layout.graph.edges))), flat, None
    )
    assert np.array_equal(oracle.at(30.0), truth.at(30.0))
    # full speed until t = 100, then 0.5: a trip leaving at 98 covers 2 s at full speed, the rest at half
    change = grid_profile(layout, np.array([1.0, 0.5]), np.array([0.0, 100.0]))
    oracle = TripOracle(layout, sc.vehicle, step, change, duration)
    cruise = oracle.cruise[0]
    assert cruise > 2
    expected_mean = cruise / (2 + 2 * (cruise - 2))
    expected = layout.free_flow_times(sc.vehicle, step, np.full(len(oracle.cruise), expected_mean))
    assert oracle.trip_times(98.0) == pytest.approx(expected)
    assert (oracle.trip_times(98.0) > oracle.trip_times(90.0)).all()  # leaving earlier beats the slowdown


def test_oracle_is_refused_with_traffic_and_runs_with_a_profile() -> None:
    with pytest.raises(InputError, match="belief.name: 'oracle' needs the future of the dynamics"):
        load_scenario(GRID, {"belief.name": "oracle", "dynamics.source": "traffic"})
    base = {"strategy.name": "sebs", "team.size": 4, "scenario.duration": 600.0}
    walk = {"dynamics.source": "fast-walk", "dynamics.seed": 1}
    runs = {
        b: run_scenario(load_scenario(GRID, base | walk | {"belief.name": b}))
        for b in ("omniscient", "oracle")
    }
    # the oracle's believed trip times are far closer to what SUMO then measures than omniscient's
    assert runs["oracle"].summary["belief_trip_error"] < 0.1 < runs["omniscient"].summary["belief_trip_error"]
    quiet = run_scenario(load_scenario(GRID, base | {"belief.name": "oracle"}))
    lazy = run_scenario(load_scenario(GRID, base | {"belief.name": "lazy"}))
    assert quiet.summary["mean_idleness"] == lazy.summary["mean_idleness"]  # no dynamics: the prior


def test_scale_free_omniscient_sees_only_which_edges_are_slower() -> None:
    from patrol_sumo.beliefs.omniscient import OmniscientBelief, OmniscientParams

    prior = path3()
    rush = OmniscientBelief(OmniscientParams(scale_free=True), ctx(prior, truth=lambda t: 2.0 * prior))
    assert np.allclose(rush.weights(0.0), prior)  # everything twice as slow: nothing to see
    uneven = prior.copy()
    uneven[0, 1] = uneven[1, 0] = 40.0  # 0-1 four times as slow, the others as before: mean ratio 2
    b = OmniscientBelief(OmniscientParams(scale_free=True), ctx(prior, truth=lambda t: uneven))
    assert beliefs_of(b.weights(0.0)) == pytest.approx([20, 10, 15])
    assert b.weights(0.0) is b.weights(5.0)  # the same array while the truth holds


def test_kalman_jumps_to_an_observation_far_outside_what_it_expects() -> None:
    smooth = KalmanBelief(KalmanParams(tau=300.0, sigma=0.5, noise=0.3, jump=0.0), ctx(path3()))
    jumpy = KalmanBelief(KalmanParams(tau=300.0, sigma=0.5, noise=0.3, jump=2.0), ctx(path3()))
    for b in (smooth, jumpy):
        b.observe((0, 1), 80.0, 10.0, own=True)  # 8x the prior: log 2.08, 3.6 sd away
        b.observe((1, 2), 22.0, 10.0, own=True)  # 1.1x: within the noise
    assert smooth.weights(10.0)[0, 1] < 0.75 * 80.0  # only part of the way
    assert jumpy.mean[jumpy._index[jumpy._pair(0, 1)]] == pytest.approx(math.log(8.0))  # all the way
    assert jumpy.weights(10.0)[1, 2] == smooth.weights(10.0)[1, 2]  # a small surprise is fused alike


def test_kalman_adaptive_does_not_inflate_edges_that_never_change() -> None:
    b = AdaptiveKalmanBelief(AdaptiveKalmanParams(), ctx(path3()))
    assert beliefs_of(b.weights(0.0)) == pytest.approx([10, 20, 30])  # no evidence: the prior itself
    for k in range(40):  # the same 12 s trip on 0-1 again and again, every 60 s
        b.observe((0, 1), 12.0, 60.0 * k, own=True)
    assert b.evidence == 0.0 and b.spread2 == 0.0
    w = b.weights(3000.0)  # long after: the unseen edges at their priors, not exp(sigma²/2) above
    assert w[1, 2] == 20.0 and w[2, 3] == 30.0
    assert w[0, 1] == pytest.approx(10.0, rel=1e-9)  # relaxed back to the prior (no spread to add)
    fixed = KalmanBelief(KalmanParams(), ctx(path3()))
    assert fixed.weights(3000.0)[1, 2] == pytest.approx(20.0 * math.exp(1.5**2 / 2))


def test_kalman_adaptive_learns_its_spread_from_repeat_measurements() -> None:
    p = AdaptiveKalmanParams(calm=0.005, moving=0.015)  # tau 300, rate 0.02, sigma 1.5
    b = AdaptiveKalmanBelief(p, ctx(path3()))
    b.observe((0, 1), 10.0, 0.0, own=True)
    b.observe((0, 1), 20.0, 5.0, own=True)  # 5 s later: 2 (1 - e^-1/60) < min_gap, left out
    assert b.evidence == 0.0
    b.observe((1, 2), 20.0, 0.0, own=True)
    b.observe_measured((1, 2), 40.0, 300.0, 301.0, own=False)  # doubled over tau
    sample = math.log(2.0) ** 2 / (2 * (1 - math.exp(-1.0)))  # 0.380
    assert b.evidence == pytest.approx(0.02 * sample)  # 0.0076: between calm and moving
    assert b.spread2 == pytest.approx(2.25 * (0.02 * sample - 0.005) / 0.010)
    for k in range(200):  # blocked and open in turn, measured every 300 s: strong evidence
        b.observe((2, 3), 30.0 * (10 if k % 2 else 1), 600.0 + 300.0 * k, own=True)
    assert b.evidence > p.moving and b.spread2 == pytest.approx(2.25)
    stale = b.weights(1e6)[0, 1]  # an edge unseen for long: prior · exp(sigma²/2), as kalman
    assert stale == pytest.approx(10.0 * math.exp(2.25 / 2))


def test_kalman_adaptive_settings_are_checked() -> None:
    with pytest.raises(ValueError, match="moving must be above calm"):
        AdaptiveKalmanParams(calm=0.02, moving=0.01)


def test_in_sumo_kalman_adaptive_inflates_only_when_edges_change() -> None:
    """Repeat trips on SUMO's grid take the same time without dynamics, and differ under fast walk."""
    from patrol_sumo import Simulation

    base = {"strategy.name": "sebs", "team.size": 4, "scenario.duration": 900.0}
    walk = {"dynamics.source": "fast-walk", "dynamics.seed": 1}

    with Simulation(load_scenario(GRID, base)) as lazy:
        prior = lazy.agents[0].believed_weights.copy()  # lazy believes the prior
    edges = np.isfinite(prior)

    def largest_ratio(over: dict[str, object]) -> float:
        """The largest believed trip time / prior over every agent's edges after 900 s."""
        with Simulation(load_scenario(GRID, base | over)) as sim:
            sim.run_until(900.0)
            return max(float((v.believed_weights[edges] / prior[edges]).max()) for v in sim.agents)

    calm = largest_ratio({"belief.name": "kalman-adaptive"})
    fixed = largest_ratio({"belief.name": "kalman"})
    moving = largest_ratio({"belief.name": "kalman-adaptive"} | walk)
    assert calm < 1.05 and fixed > 2.5  # kalman believes edges seen long ago at up to exp(1.125) their time
    assert moving > 2.5  # under fast walk the spread has grown: stale edges are inflated again
