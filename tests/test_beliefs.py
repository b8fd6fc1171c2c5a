"""Belief layers against the spec's values (§3) and the noisy prior (§5), without SUMO."""

from __future__ import annotations

import math

import numpy as np
import pytest

from patrol_sumo.beliefs import BELIEFS, BeliefContext
from patrol_sumo.beliefs.decay import DecayBelief, DecayParams
from patrol_sumo.beliefs.lazy import LazyBelief
from patrol_sumo.beliefs.omniscient import OmniscientBelief, OmniscientParams
from patrol_sumo.beliefs.prior import noisy_prior
from patrol_sumo.beliefs.simple import SimpleBelief
from patrol_sumo.params import NoParams


def path3() -> np.ndarray:
    # three undirected edges 0-1, 1-2, 2-3 with beliefs 10, 20, 30 (mean 20)
    w = np.zeros((4, 4))
    for (u, v), x in {(0, 1): 10.0, (1, 2): 20.0, (2, 3): 30.0}.items():
        w[u, v] = w[v, u] = x
    return w


def ctx(w: np.ndarray, symmetric: bool = True, truth=None) -> BeliefContext:  # type: ignore[no-untyped-def]
    return BeliefContext(0, w, symmetric, np.random.default_rng(0), truth)


def beliefs_of(w: np.ndarray) -> list[float]:
    return [w[0, 1], w[1, 2], w[2, 3]]


def test_decay_code_mode_test_vector() -> None:
    b = DecayBelief(DecayParams(mode="code"), ctx(path3()))
    b.observe((0, 1), 12.0, 10.0, own=True)
    w = b.weights(10.0)
    assert beliefs_of(w) == pytest.approx([12, 20, 29.75])
    assert w[1, 0] == 12 and w[3, 2] == pytest.approx(29.75)  # both directions
    assert (w[path3() == 0] == 0).all()  # non-edges stay 0


def test_decay_paper_mode_test_vector_with_ten_seconds() -> None:
    b = DecayBelief(DecayParams(mode="paper"), ctx(path3()))
    b.observe((0, 1), 12.0, 10.0, own=True)  # Δt = 10 s since the start
    assert beliefs_of(b.weights(10.0)) == pytest.approx([12, 20, 29.753], abs=5e-4)
    expected = 20 + 0.9975**10 * 10
    assert b.weights(10.0)[2, 3] == pytest.approx(expected, abs=1e-12)


def test_decay_code_mode_receipts_only_overwrite() -> None:
    b = DecayBelief(DecayParams(mode="code"), ctx(path3()))
    b.observe((2, 3), 40.0, 5.0, own=False)
    assert beliefs_of(b.weights(5.0)) == [10, 20, 40]
    assert beliefs_of(b.weights(500.0)) == [10, 20, 40]  # no decay with time in code mode


def test_decay_paper_mode_decays_on_receipts_and_before_decisions() -> None:
    b = DecayBelief(DecayParams(mode="paper"), ctx(path3()))
    b.observe((2, 3), 40.0, 10.0, own=False)
    w10 = b.weights(10.0)
    assert w10[2, 3] == 40 and w10[0, 1] == pytest.approx(20 - 0.9975**10 * 10)
    w110 = b.weights(110.0)  # catch-up decay: 100 s more towards the mean
    mean = float(w10[w10 > 0].mean())
    assert w110[0, 1] == pytest.approx(mean + 0.9975**100 * (w10[0, 1] - mean))
    assert b.weights(110.0) is w110  # no change, same array


def test_simple_overwrites_and_never_changes_otherwise() -> None:
    b = SimpleBelief(NoParams(), ctx(path3()))
    w0 = b.weights(0.0)
    assert b.weights(1000.0) is w0
    b.observe((1, 2), 33.0, 10.0, own=False)
    w1 = b.weights(10.0)
    assert w1 is not w0 and not w1.flags.writeable
    assert beliefs_of(w1) == [10, 33, 30] and w1[2, 1] == 33
    assert beliefs_of(w0) == [10, 20, 30]  # the old array is untouched (copy on write)
    b.observe((1, 2), 33.0, 20.0, own=True)
    assert b.weights(20.0) is w1  # same value: no new array
    directed = SimpleBelief(NoParams(), ctx(path3(), symmetric=False))
    directed.observe((1, 2), 33.0, 10.0, own=True)
    assert directed.weights(10.0)[1, 2] == 33 and directed.weights(10.0)[2, 1] == 20


def test_lazy_never_changes() -> None:
    b = LazyBelief(NoParams(), ctx(path3()))
    w0 = b.weights(0.0)
    for t in range(1, 50):
        b.observe((0, 1), 99.0 + t, float(t), own=bool(t % 2))
    assert b.weights(50.0) is w0 and beliefs_of(w0) == [10, 20, 30]
    assert not LazyBelief.shares_observations


def test_omniscient_is_the_truth_at_the_decision_time() -> None:
    def truth(t: float) -> np.ndarray:
        w = path3() * (1 + t / 100)
        w.setflags(write=False)
        return w

    b = OmniscientBelief(OmniscientParams(), ctx(path3(), truth=truth))
    b.observe((0, 1), 1.0, 5.0, own=True)  # ignored
    for t in (0.0, 50.0, 120.0):
        assert b.weights(t) == pytest.approx(truth(t))


def test_registered_beliefs() -> None:
    names = [n for n, _ in BELIEFS]
    assert {"lazy", "simple", "decay", "omniscient"} <= set(names)


def big_prior() -> np.ndarray:
    rng = np.random.default_rng(5)
    w = np.triu(rng.uniform(1, 20, (80, 80)), 1)
    return w + w.T  # complete graph: 3160 undirected edges


def test_noisy_prior_statistics() -> None:
    prior = big_prior()
    for sigma in (0.1, 0.4):
        noisy = noisy_prior(prior, sigma, np.random.default_rng(1))
        m = noisy.weights[prior > 0] / prior[prior > 0]
        assert np.allclose(noisy.weights, noisy.weights.T)  # one multiplier per undirected edge
        assert noisy.multipliers.mean() == pytest.approx(1.0, abs=0.03)
        assert noisy.multipliers.std() == pytest.approx(sigma, rel=0.05)
        assert m.min() >= 0.05 and noisy.clipped_fraction == pytest.approx((noisy.multipliers < 0.05).mean())
    wide = noisy_prior(prior, 1.6, np.random.default_rng(2))
    # P(1 + 1.6 Z < 0.05) = Φ(-0.95 / 1.6)
    expected = 0.5 * math.erfc(0.95 / 1.6 / math.sqrt(2))
    assert wide.clipped_fraction == pytest.approx(expected, abs=0.03)
    assert (wide.weights[prior > 0] / prior[prior > 0]).min() == pytest.approx(0.05)
    redrawn = noisy_prior(prior, 1.6, np.random.default_rng(2), redraw=True)
    assert (redrawn.weights[prior > 0] / prior[prior > 0]).min() >= 0.05
    assert noisy_prior(prior, 0.4, np.random.default_rng(1)).weights == pytest.approx(
        noisy_prior(prior, 0.4, np.random.default_rng(1)).weights
    )


@pytest.mark.parametrize(
    "make", [lambda c: SimpleBelief(NoParams(), c), lambda c: DecayBelief(DecayParams(), c)]
)
def test_a_received_batch_equals_the_observations_one_by_one(make) -> None:  # type: ignore[no-untyped-def]
    from patrol_sumo.beliefs.base import Observation

    rng = np.random.default_rng(3)
    edges = [(0, 1), (1, 2), (2, 3), (3, 2), (1, 0)]
    received = [
        (Observation(edges[i], float(rng.choice([10.0, 20.0, 25.0, 30.0])), 1.0 + k), 2.0 + k)
        for k, i in enumerate(rng.integers(0, len(edges), 40))
    ]
    for symmetric in (True, False):
        batch, single = make(ctx(path3(), symmetric)), make(ctx(path3(), symmetric))
        before = batch.weights(0.0)
        batch.observe_received(received)
        for obs, at in received:
            single.observe_measured(obs.edge, obs.weight, obs.time, at, own=False)
        assert np.array_equal(batch.weights(50.0), single.weights(50.0))
        assert batch.weights(50.0) is not before and not batch.weights(50.0).flags.writeable
        assert beliefs_of(before) == [10, 20, 30]  # copy on write: the old array is untouched
        unchanged = batch.weights(50.0)
        batch.observe_received([(Observation((0, 1), float(unchanged[0, 1]), 60.0), 61.0)])
        assert batch.weights(61.0) is unchanged  # nothing changed: the same array
