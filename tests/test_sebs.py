"""SEBS against the spec's worked values (§2.1) and on SUMO."""

from __future__ import annotations

import numpy as np
import pytest

from patrol_sumo.comms import Inbox
from patrol_sumo.strategies import AgentContext, DecisionView, IdlenessEstimate, Message
from patrol_sumo.strategies.sebs import Arrive, SebsParams, SebsStrategy, intention_factor, sebs_posterior


def test_posterior_reference_values() -> None:
    assert sebs_posterior(0) == pytest.approx(0.1)
    assert sebs_posterior(50) == pytest.approx(0.3162, abs=1e-4)
    assert sebs_posterior(100) == 1.0 and sebs_posterior(250) == 1.0


def test_intention_factors_for_four_agents() -> None:
    assert [intention_factor(c, 4) for c in (0, 1, 2)] == pytest.approx([1.0667, 0.5333, 0.2667], abs=1e-4)
    ps = [intention_factor(c, 4, "patrolling_sim") for c in (0, 1, 2)]
    assert ps == pytest.approx([1.0, 0.5333, 0.2667], abs=1e-4)


def star_view(idle: list[float], weights: list[float], t: float = 100.0) -> DecisionView:
    # vertex 0 in the middle, neighbours 1..k
    k = len(idle)
    w = np.zeros((k + 1, k + 1))
    w[0, 1:] = weights
    est = IdlenessEstimate(k + 1)
    for j, value in enumerate(idle, start=1):
        est.set(j, value, t)
    return DecisionView(t, 0, 0, tuple(range(1, k + 1)), est, w)


def make(variant: str = "magesim", agent: int = 0, team: int = 4) -> SebsStrategy:
    nbrs = ((1, 2, 3),) + ((0,),) * 3
    ctx = AgentContext(agent, team, nbrs, np.zeros((4, 2)), np.random.default_rng(0))
    return SebsStrategy(SebsParams(variant=variant), ctx)  # type: ignore[arg-type]


def test_decision_uses_gain_per_believed_edge_time_and_intentions() -> None:
    s = make()
    # gains 30/6 = 5, 60/6 = 10, 60/3 = 20 -> the short edge to vertex 3 wins
    d = s.decide(star_view([30, 60, 60], [6, 6, 3]))
    assert d.target == 3 and d.messages == [Arrive(0, 3)]
    # two other agents announced vertex 3: F(2) = 0.2667 against F(0) = 1.0667 -> vertex 2 wins
    est = IdlenessEstimate(4)
    s.receive(Inbox.holding([Message(1, 90.0, Arrive(3, 3), delivered_at=91.0)]), est)
    s.receive(Inbox.holding([Message(2, 90.0, Arrive(3, 3), delivered_at=91.0)]), est)
    assert s.decide(star_view([30, 60, 60], [6, 6, 3])).target == 2


def test_decide_takes_numpys_first_maximum_even_for_zero_and_nan_scores() -> None:
    """The decision reads the scores as floats; it must pick what ``scores(view).argmax()`` picks."""
    s = make()
    cases = [
        ([10.0, 50.0, 50.0], [1.0, 2.0, 2.0]),  # a tie: the first maximum
        ([10.0, 30.0, 5.0], [1.0, 0.0, 1.0]),  # a zero edge time: an infinite gain saturates P at 1
        ([0.0, 30.0, 5.0], [0.0, 1.0, 1.0]),  # 0 / 0: a NaN score, which numpy's argmax picks first
    ]
    for idle, weights in cases:
        view = star_view(idle, weights)
        with np.errstate(divide="ignore", invalid="ignore"):
            expected = view.neighbours[int(np.argmax(s.scores(view)))]
            assert s.decide(view).target == expected
    with np.errstate(invalid="ignore"):
        nan_first = s.scores(star_view([0.0, 30.0, 5.0], [0.0, 1.0, 1.0]))
    assert np.isnan(nan_first[0])
    assert nan_first[1:] == pytest.approx([sebs_posterior(30.0) * 16 / 15, sebs_posterior(5.0) * 16 / 15])


def test_receipt_resets_idleness_latency_corrected() -> None:
    est = IdlenessEstimate(4)
    make("magesim").receive(Inbox.holding([Message(1, 10.0, Arrive(2, 0), delivered_at=11.0)]), est)
    assert est.at(11.0)[2] == pytest.approx(1.0)  # MAGESim writes 1 after its one-tick latency
    est2 = IdlenessEstimate(4)
    make("patrolling_sim").receive(Inbox.holding([Message(1, 10.0, Arrive(2, 0), delivered_at=11.0)]), est2)
    assert est2.at(11.0)[2] == pytest.approx(0.0)


def test_ties_first_in_magesim_random_in_patrolling_sim() -> None:
    # all neighbours saturated (gain >= 100): equal scores
    view = star_view([900, 900, 900], [1, 1, 1])
    assert {make("magesim").decide(view).target for _ in range(5)} == {1}
    s = make("patrolling_sim")
    assert len({s.decide(star_view([900, 900, 900], [1, 1, 1])).target for _ in range(40)}) == 3


@pytest.mark.parametrize("variant", ["magesim", "patrolling_sim"])
@pytest.mark.parametrize("timeout", [float("inf"), 15.0])
def test_inbox_digest_equals_receiving_every_message(variant: str, timeout: float) -> None:
    """On a perfect bus SEBS reads the team's ARRIVE digest; it must end where one-by-one receipt does.

    Agents visit, announce, and read at random times (small and large inboxes), so the digest
    holds messages before each inbox and each reader's own, which must change nothing.
    """
    from strategy_views import Team, arrive_in_both

    rng = np.random.default_rng(11)
    team, n = 12, 9
    nbrs = tuple(tuple(j for j in range(n) if j != i) for i in range(n))
    params = SebsParams(variant=variant)  # type: ignore[arg-type]
    fast, slow = (Team(lambda c: SebsStrategy(params, c), team, n, nbrs, timeout) for _ in range(2))
    t, used = 0.0, 0
    for _ in range(3000):
        t += float(rng.choice([0.0, 0.3, 1.0]))
        a, v, after = (int(x) for x in rng.integers((team, n, n)))
        used += arrive_in_both(
            fast, slow, a, t, v, lambda est, t, v=v, after=after: [Arrive(v, after)], Arrive
        )
        one, other = fast.strategies[a], slow.strategies[a]
        assert np.array_equal(fast.estimates[a].last_visit, slow.estimates[a].last_visit)
        assert np.array_equal(one.intent.targets, other.intent.targets)
        assert np.array_equal(one.intent.times, other.intent.times)
        everywhere = tuple(range(n))
        assert one.intent.counts_at(everywhere, t) == other.intent.counts_at(everywhere, t)
    assert used > 2500 and fast.bus.delivered == slow.bus.delivered > 0
