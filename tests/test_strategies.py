"""Strategies against the spec's worked values (§2.2-§2.8), without SUMO."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from patrol_sumo.comms import Inbox
from patrol_sumo.strategies import STRATEGIES, IdlenessEstimate, Message
from patrol_sumo.strategies.cbls import CblsStrategy, normalised_entropy
from patrol_sumo.strategies.dta import DtaGreedyParams, DtaGreedyStrategy, dta_utility
from patrol_sumo.strategies.er import ErParams, Eta, ExpectedReactiveStrategy, Visited, er_utility
from patrol_sumo.strategies.greedy import GreedyRatioStrategy
from patrol_sumo.strategies.heuristic import HeuristicPathfinderStrategy, hcr_scores, hpcc_edge_costs
from patrol_sumo.strategies.messages import GoingTo, IdleTable
from patrol_sumo.strategies.networks import DTYPE, MinimalNetwork, SunsNetwork
from patrol_sumo.strategies.neural import MinimalNetworkStrategy
from patrol_sumo.strategies.pooled import normalised_distances, with_idleness
from patrol_sumo.strategies.sebs import Arrive, GbsParams, GbsStrategy, gbs_table_g2
from strategy_views import build, view, weights_of

STAR = weights_of(4, {(0, 1): 6.0, (0, 2): 6.0, (0, 3): 6.0})


# --- ER (§2.2) -----------------------------------------------------------------------------------
def test_er_utilities_of_the_worked_example() -> None:
    # t = 100, Î = 30, d = 6
    assert er_utility(100, 6, 100 - 30) == pytest.approx(6.0)
    assert er_utility(100, 6, 103) == pytest.approx(0.5)
    assert er_utility(100, 6, 110) == pytest.approx(0.667, abs=1e-3)
    assert er_utility(100, 6, 110, absolute=False) == pytest.approx(-0.667, abs=1e-3)


def test_er_uses_the_earliest_current_announcement_and_prunes_old_ones() -> None:
    er = build(ExpectedReactiveStrategy, STAR)
    est = IdlenessEstimate(4)
    for tau, j in ((103.0, 2), (110.0, 2), (110.0, 3), (95.0, 1)):
        er.receive(Inbox.holding([Message(1, 90.0, Eta(j, tau))]), est)
    v = view(STAR, 0, {1: 30, 2: 30, 3: 30})
    # 1: the ETA at 95 is in the past -> believed last visit 70 -> 6.0; 2: 103 -> 0.5; 3: 110 -> 0.667
    assert er.utilities(v) == pytest.approx([6.0, 0.5, 4 / 6])
    assert er.queue[1] == [] and er.queue[2] == [103.0, 110.0]
    d = er.decide(v)
    assert d.target == 1 and d.messages == [Visited(1), Eta(1, 106.0)]


def test_er_visited_resets_on_receipt_and_flags_switch_semantics() -> None:
    er = build(ExpectedReactiveStrategy, STAR)
    est = IdlenessEstimate(4)
    er.receive(Inbox.holding([Message(2, 50.0, Visited(3), delivered_at=51.0)]), est)
    assert est.at(60.0)[3] == pytest.approx(9.0)  # no +1 correction: reset at receipt
    on_arrival = build(ExpectedReactiveStrategy, STAR, ErParams(er_reset_on_commit=False))
    d = on_arrival.decide(view(STAR, 0, {1: 30, 2: 10, 3: 10}))
    assert d.messages[0] == Visited(0)  # the vertex just reached, not the target
    # ETA rounds the believed edge time up: 5.2 s -> arrival announced 6 s ahead
    w = weights_of(2, {(0, 1): 5.2})
    assert build(ExpectedReactiveStrategy, w).decide(view(w, 0, {1: 5})).messages[1] == Eta(1, 106.0)


# --- MNS and SUNS (§2.3) ---------------------------------------------------------------------------
MNS_POINTS = [
    ((1.0, 0.0), 1.23416925),
    ((0.5, 0.5), 0.33542453),
    ((0.2, 0.6), 0.11245327),
    ((1.0, 1.0), 0.67084905),
    ((0.1, 0.05), 0.06979947),
]


def test_mns_network_reproduces_the_published_test_points() -> None:
    net = MinimalNetwork()
    assert isinstance(net, torch.nn.Module)
    with torch.no_grad():
        y = net(torch.tensor([p for p, _ in MNS_POINTS], dtype=DTYPE))
    assert y.numpy() == pytest.approx([v for _, v in MNS_POINTS], abs=1e-6)


def test_mns_leaky_slope_is_the_negative_side_of_each_unit() -> None:
    # unit 1 has slope 2.571 > 1: with ι = 0, δ = 1 each unit is negative; max(a·x, x) would differ
    with torch.no_grad():
        y = float(MinimalNetwork()(torch.tensor([[0.0, 1.0]], dtype=DTYPE))[0])
    expected = -1.036573603 * -0.21384633 + -0.262816527 * 2.57125805 + -0.027082452 * 0.48526923
    assert y == pytest.approx(expected, abs=1e-9)


def test_mns_decision_on_a_path_graph() -> None:
    # 0 -2- 1 -4- 2 -4- 3, agent at 1: D = (2, 0, 4, 8), Î = (10, 0, 20, 40) -> ι = δ = (.25, 0, .5, 1)
    w = weights_of(4, {(0, 1): 2.0, (1, 2): 4.0, (2, 3): 4.0})
    mns = build(MinimalNetworkStrategy, w)
    v = view(w, 1, {0: 10, 2: 20, 3: 40})
    assert mns.features(v) == pytest.approx(np.array([[0.25, 0.25], [0, 0], [0.5, 0.5], [1, 1]]))
    y = mns.priorities(v)
    assert y[2] == pytest.approx(0.33542453, abs=1e-6) and y[0] == pytest.approx(0.33542453 / 2, abs=1e-6)
    d = mns.decide(v)
    assert d.target == 2 and isinstance(d.messages[0], IdleTable) and d.messages[1] == GoingTo(2)
    assert d.messages[0].idleness == pytest.approx([10, 0, 20, 40])
    # another agent heading for 2 costs it 9999: the agent goes to 0 instead
    mns.receive(Inbox.holding([Message(3, 99.0, GoingTo(2))]), v.idleness)
    assert mns.decide(v).target == 0


def test_pooled_tables_take_the_minimum_aged_by_the_delay() -> None:
    w = weights_of(3, {(0, 1): 1.0, (1, 2): 1.0})
    mns = build(MinimalNetworkStrategy, w)
    est = IdlenessEstimate(3)
    est.last_visit[:] = [90.0, 80.0, 95.0]  # Î(100) = 10, 20, 5
    table = np.array([30.0, 4.0, 1.0])  # the sender's Î at its send time 98
    mns.receive(Inbox.holding([Message(1, 98.0, IdleTable(table), delivered_at=99.0)]), est)
    assert est.at(100.0) == pytest.approx([10.0, 6.0, 3.0])


def test_normalised_features_handle_zero_maxima() -> None:
    f = with_idleness(np.zeros(3), normalised_distances(np.array([0.0, 1.0, 2.0])))
    assert f[:, 0] == pytest.approx([0, 0, 0]) and f[:, 1] == pytest.approx([0, 0.5, 1])


def test_suns_on_the_path_graph_test() -> None:
    net = SunsNetwork()
    a = torch.tensor([[0, 1, 0], [1, 0, 1], [0, 1, 0]], dtype=DTYPE)
    x = torch.tensor([(0, 0), (0.5, 0.5), (1, 1)], dtype=DTYPE)
    with torch.no_grad():
        s, n = net.branches(x, a)
        y = net(x, a)
    assert s.numpy() == pytest.approx([0, -0.050801, -0.101602], abs=1e-6)
    assert n.numpy() == pytest.approx([-1.228023, -1.693497, -1.228023], abs=1e-6)
    assert y.numpy() == pytest.approx([-0.057696, -0.042522, 0.054636], abs=1e-6)


# --- HCR and HPCC (§2.5) ---------------------------------------------------------------------------
def test_hcr_scores() -> None:
    # d = (2, 4), Î = (10, 40): H = ((4-2)/4 + 10/40, 0 + 1) = (0.75, 1.0)
    assert hcr_scores(np.array([2.0, 4.0]), np.array([10.0, 40.0])) == pytest.approx([0.75, 1.0])
    assert hcr_scores(np.array([3.0, 3.0]), np.zeros(2)) == pytest.approx([0.0, 0.0])


HPCC_GRAPH = weights_of(4, {(0, 1): 2.0, (1, 3): 2.0, (0, 2): 4.0, (2, 3): 4.0})


def test_hpcc_path_costs_favour_idle_vertices_and_short_edges() -> None:
    idle = np.array([0.0, 10.0, 20.0, 40.0])  # Imax = 40, cmin = 2, cmax = 4
    c = hpcc_edge_costs(HPCC_GRAPH, idle)
    assert c[0, 1] == pytest.approx(0.75)  # (40-10)/40 + 0
    assert c[1, 3] == pytest.approx(0.0)  # the most idle vertex over a shortest edge
    assert c[0, 2] == pytest.approx(1.5)  # (40-20)/40 + 1
    assert c[2, 3] == pytest.approx(1.0)
    assert c[1, 0] == pytest.approx(1.0) and c[1, 2] == 0.0  # 1-2 is not an edge


def test_hpcc_picks_a_global_goal_and_walks_its_route() -> None:
    hpcc = build(HeuristicPathfinderStrategy, HPCC_GRAPH)
    v = view(HPCC_GRAPH, 0, {1: 10, 2: 20, 3: 40})
    # goal scores from 0: H1 = 0.5 + 0.25, H2 = 0 + 0.5, H3 = 0 + 1 -> goal 3; route 0-1-3 costs 0.75
    assert hpcc.plan(v) == [1, 3]
    assert hpcc.decide(v).target == 1 and hpcc.route == [3]
    at1 = view(HPCC_GRAPH, 1, {0: 2, 2: 22, 3: 42}, t=102.0)
    assert hpcc.decide(at1).target == 3 and hpcc.route == []  # no re-plan mid-route


# --- CBLS (§2.8) -----------------------------------------------------------------------------------
def test_cbls_entropy() -> None:
    assert normalised_entropy(np.array([0.5, 0.5])) == pytest.approx(1.0)
    assert normalised_entropy(np.array([0.75, 0.25])) == pytest.approx(0.811278, abs=1e-6)
    assert normalised_entropy(np.array([1.0, 0.0, 0.0])) == pytest.approx(0.0)


def test_cbls_decision_and_arc_update_by_hand() -> None:
    w = weights_of(3, {(0, 1): 5.0, (0, 2): 5.0})
    cbls = build(CblsStrategy, w)
    assert isinstance(cbls, CblsStrategy)
    # never visited: curavg = Î; leaves 1 and 2 have degree 1 -> priors 30/40, 10/40; h uniform
    d = cbls.decide(view(w, 0, {1: 30, 2: 10}))
    assert d.target == 1 and d.messages == [Arrive(0, 1)]
    assert cbls.last is not None and cbls.last.entropy == pytest.approx(0.811278, abs=1e-6)
    # next arrival, at 1: Î1 = 0 is the minimum (punished), Î2 the maximum (rewarded), by 1 - ε
    cbls.decide(view(w, 1, {0: 5, 2: 15}, t=105.0))
    assert cbls.arcs[0, 1] == pytest.approx(0.811278, abs=1e-6)
    assert cbls.arcs[0, 2] == pytest.approx(1.188722, abs=1e-6)
    assert cbls.arc_weights.sum() == pytest.approx(1.0)
    assert cbls.arc_weights[0, 2] == pytest.approx(1.188722 / 4, abs=1e-6)  # 4 arcs, total still 4
    # clipped to [0.5, 2]
    cbls.arcs[0, 1] = 0.6
    cbls.last = type(cbls.last)(0, [1, 2], 0.0)
    cbls.learn(np.array([0.0, 0.0, 9.0]))
    assert cbls.arcs[0, 1] == 0.5 and cbls.arcs[0, 2] == 2.0


def test_cbls_counts_visits_into_the_running_mean() -> None:
    w = weights_of(3, {(0, 1): 5.0, (0, 2): 5.0})
    cbls = build(CblsStrategy, w)
    assert isinstance(cbls, CblsStrategy)
    est = IdlenessEstimate(3)
    cbls.begin(est, 0)
    assert cbls.count[0] == 1
    cbls.arrived(est, 1, 20.0)  # Î1 = 20 at the visit; the agent then resets it
    est.visit(1, 20.0)
    cbls.receive(Inbox.holding([Message(1, 29.0, Arrive(1, 0), delivered_at=30.0)]), est)  # Î1 = 10 then
    assert cbls.count[1] == 2 and cbls.mean_idleness[1] == pytest.approx(15.0)
    assert cbls.current_mean(np.array([0.0, 6.0, 0.0]))[1] == pytest.approx((15 * 2 + 6) / 3)


# --- greedy family (§2.7) ----------------------------------------------------------------------------
def test_dta_greedy_utility_start_table_and_goal_cancel() -> None:
    p = DtaGreedyParams()
    u = dta_utility(np.array([100.0]), np.array([8.0]), np.array([2.0]), p)
    assert u == pytest.approx([100 - 0.75 * 8 - 5 * 2])
    w = weights_of(3, {(0, 1): 2.0, (1, 2): 2.0})
    dta = build(DtaGreedyStrategy, w, p)
    est = IdlenessEstimate(3)
    est.visit(0, 0.0)
    dta.begin(est, 0)
    assert est.at(0.0) == pytest.approx([0.0, 100.0, 100.0])
    # positions are all 0 here: U(1) = 100 - 1.5, U(2) = 100 - 3 -> goal 1
    d = dta.decide(view(w, 0, {1: 100, 2: 100}, t=0.0))
    assert d.target == 1 and d.messages[1] == GoingTo(1)
    # goal 2 taken by another agent: the agent avoids it
    dta2 = build(DtaGreedyStrategy, w, p)
    dta2.receive(Inbox.holding([Message(1, 0.0, GoingTo(2))]), est)
    assert dta2.decide(view(w, 1, {0: 50, 2: 200}, t=10.0)).target == 0
    # the agent drops its goal when another one announces it
    dta3 = build(DtaGreedyStrategy, w, p)
    dta3.decide(view(w, 0, {1: 0, 2: 100}))
    assert dta3.route == [2]
    dta3.receive(Inbox.holding([Message(2, 100.0, GoingTo(2))]), est)
    assert dta3.route == []


def test_gbs_g2_from_the_grid_table() -> None:
    assert gbs_table_g2(4, 0.075) == pytest.approx(11.15 / 0.075)
    assert gbs_table_g2(5, 0.075) == pytest.approx(11.15 / 0.075)  # largest listed team size below
    assert gbs_table_g2(30, 1.0) == pytest.approx(9.13)
    gbs = build(GbsStrategy, STAR, GbsParams(g2=50.0))
    assert isinstance(gbs, GbsStrategy) and gbs.g2 == 50.0
    assert gbs.decide(view(STAR, 0, {1: 30, 2: 60, 3: 10})).messages == []


def test_g_ratio_skips_targeted_neighbours_unless_all_are() -> None:
    g = build(GreedyRatioStrategy, STAR)
    est = IdlenessEstimate(4)
    assert g.decide(view(STAR, 0, {1: 10, 2: 60, 3: 30})).target == 2
    g.receive(Inbox.holding([Message(1, 99.0, Arrive(2, 2))]), est)
    assert g.decide(view(STAR, 0, {1: 10, 2: 60, 3: 30})).target == 3
    g.receive(Inbox.holding([Message(2, 99.0, Arrive(1, 1))]), est)
    g.receive(Inbox.holding([Message(3, 99.0, Arrive(3, 3))]), est)
    assert g.decide(view(STAR, 0, {1: 10, 2: 60, 3: 30})).target == 2


def test_every_strategy_has_a_summary_and_documented_params() -> None:
    from patrol_sumo.catalog import describe_params

    names = [name for name, _ in STRATEGIES]
    for expected in ("sebs", "gbs", "er", "mns", "suns", "cr", "hcr", "hpcc", "cbls", "random", "dta-greedy"):
        assert expected in names
    for _, cls in STRATEGIES:
        if not cls.__module__.startswith("patrol_sumo."):
            continue  # test doubles registered by other test modules
        assert cls.summary
        assert all(doc for *_, doc in describe_params(cls.Params))


def test_suns_aggregation_follows_the_formula_on_a_directed_graph() -> None:
    # n_v = Σ_q B_vq e_qv with f_qv = (ι_q, δ_q, A_qv): check the edge-list version term by term
    rng = np.random.default_rng(3)
    a = np.where(rng.random((6, 6)) < 0.4, rng.uniform(0.5, 2.0, (6, 6)), 0.0)
    np.fill_diagonal(a, 0.0)
    x = rng.random((6, 2))
    net = SunsNetwork()
    phi = torch.nn.functional.leaky_relu
    with torch.no_grad():
        _, n = net.branches(torch.tensor(x), torch.tensor(a))

        def e(q: int, v: int) -> float:
            f = torch.tensor([x[q, 0], x[q, 1], a[q, v]], dtype=DTYPE)
            return float(phi(net.edge_out(phi(net.edge_hidden(f), 0.3)), 0.3))

        expected = [sum(e(q, v) for q in range(6) if a[v, q] != 0) for v in range(6)]
    assert n.numpy() == pytest.approx(expected, abs=1e-12)


def test_mns_priorities_equal_the_torch_network_bit_for_bit() -> None:
    """MNS evaluates the network's hidden layer in torch and the rest in numpy: the same numbers."""
    import torch

    w = weights_of(4, {(0, 1): 2.0, (1, 2): 4.0, (2, 3): 4.0})
    mns = build(MinimalNetworkStrategy, w)
    rng = np.random.default_rng(2)
    for _ in range(300):
        n = int(rng.integers(1, 400))
        x = rng.random((n, 2)) * 10.0 ** float(rng.integers(-3, 3))
        x[rng.random(n) < 0.1] = 0.0
        mns.features = lambda view, x=x: x  # type: ignore[method-assign]
        with torch.inference_mode():
            expected = mns.network.forward(torch.from_numpy(x)).numpy()
        assert np.array_equal(mns.priorities(None), expected)  # type: ignore[arg-type]
    # the layer's buffers are reused per size: an earlier result must not change with the next call
    x1, x2 = rng.random((7, 2)), rng.random((7, 2))
    mns.features = lambda view: x1  # type: ignore[method-assign]
    first = mns.priorities(None)  # type: ignore[arg-type]
    kept = first.copy()
    mns.features = lambda view: x2  # type: ignore[method-assign]
    second = mns.priorities(None)  # type: ignore[arg-type]
    assert np.array_equal(first, kept) and not np.array_equal(first, second)


def random_views(rng: np.random.Generator, graphs: int, per_graph: int):  # type: ignore[no-untyped-def]
    """Random (directed or symmetric) graphs with views whose idleness often ties exactly."""
    from patrol_sumo.strategies import DecisionView
    from strategy_views import neighbours_of

    for _ in range(graphs):
        n = int(rng.integers(2, 30))
        lengths = rng.choice([1.0, 2.0, float(rng.uniform(0.5, 30))], size=(n, n))
        w = np.where(rng.random((n, n)) < 0.3, lengths, 0.0)
        if rng.random() < 0.5:
            w = np.maximum(w, w.T)
        np.fill_diagonal(w, 0.0)
        for i in range(n):  # every vertex has a way out
            if not w[i].any():
                w[i, (i + 1) % n] = 1.0
        w.setflags(write=False)
        team = int(rng.integers(1, 20))
        for k in range(per_graph):
            t, v = 100.0 + k, int(rng.integers(n))
            est = IdlenessEstimate(n)
            kind = k % 3  # coarse idleness (many exact ties), continuous, all zero (the start)
            est.last_visit[:] = t - (
                rng.integers(0, 4, n) * 10.0 if kind == 0 else rng.random(n) * 50 if kind == 1 else 0.0
            )
            targets = rng.integers(-1, n, team)
            yield w, team, targets, DecisionView(t, v, v, neighbours_of(w)[v], est, w)


#: Weights of another shape than the published ones: more and fewer units, a negative slope, a slope
#: above 1 (as a trained network may have), so the fast path is derived from the file, not assumed.
OTHER_WEIGHTS = {
    "mns": {
        "hidden": [[0.7, -1.2], [1.1, -0.2], [-0.5, -0.1], [0.3, 0.9], [-1.4, 0.6]],
        "negative_slopes": [-0.3, 2.1, 0.5, 1.7, 0.05],
    },
    "suns": {
        "negative_slope": 1.4,
        "self_hidden": [[0.4, 0.5], [-0.3, -1.1], [-2.0, 0.2]],
        "self_out": [0.8, -0.6, 1.3],
        "edge_hidden": [[0.2, -0.4, 0.9], [1.1, 0.3, -0.7], [-0.6, 0.8, 0.1], [0.5, 0.5, 0.5],
                        [-1.0, 0.2, 0.3], [0.7, -0.9, 0.4], [0.1, 0.6, -1.2]],
        "edge_out": [0.3, -0.8, 0.6, 0.2, -0.4, 0.9, 0.5],
        "combine": [1.1, -0.7],
    },
}  # fmt: skip


@pytest.mark.parametrize("weights", ["published", pytest.param("other", marks=pytest.mark.slow)])
@pytest.mark.parametrize("name", ["mns", "suns"])
def test_certain_choice_is_the_full_networks_choice(name: str, weights: str, tmp_path: Path) -> None:
    """The neighbours-only shortcut returns the torch network's choice, or None on a near tie."""
    from patrol_sumo.strategies import TargetBook
    from patrol_sumo.strategies.neural import SunsStrategy
    from patrol_sumo.strategies.pooled import choose_neighbour

    cls = {"mns": MinimalNetworkStrategy, "suns": SunsStrategy}[name]
    file = None
    if weights == "other":
        file = tmp_path / "weights.json"
        file.write_text(json.dumps(OTHER_WEIGHTS))
    params = cls.Params(weights=file)
    rng = np.random.default_rng(5)
    certain = 0
    built: dict[int, object] = {}
    for w, team, targets, v in random_views(rng, 150, 30):
        s = built.get(id(w))
        if s is None:
            built.clear()
            s = built[id(w)] = build(cls, w, params=params, team=team)
        s.targets = TargetBook(team, 0)  # type: ignore[attr-defined]
        said = [Message(a, 0.0, GoingTo(int(x))) for a, x in enumerate(targets.tolist()) if x >= 0]
        s.targets.hear(Inbox.holding(said), GoingTo, "target")  # type: ignore[attr-defined]
        counts = s.targets.counts_at(v.neighbours, v.time)  # type: ignore[attr-defined]
        choice = s.certain_choice(v, v.idleness.at(v.time), counts)  # type: ignore[attr-defined]
        full = choose_neighbour(s.priorities(v), v.neighbours, np.array(counts))  # type: ignore[attr-defined]
        if choice is not None:
            certain += 1
            assert choice == full
    assert certain > 0.9 * 150 * 30  # the shortcut is the rule, the full network the exception


BAD_WEIGHTS = [
    (
        {"mns": {"hidden": [[1.0, 2.0, 3.0]], "negative_slopes": [0.1]}},
        "mns.hidden: expected one [w_idleness, w_distance] row per hidden unit",
    ),
    (
        {"mns": {"hidden": [[1.0, 2.0], [0.5, 0.5]], "negative_slopes": [0.1]}},
        "mns.negative_slopes: expected 2 slopes, one per hidden unit",
    ),
    (
        {"suns": {**OTHER_WEIGHTS["suns"], "edge_out": [1.0, 2.0]}},
        "suns.edge_out: expected 7 weights, one per edge_hidden unit",
    ),
    (
        {"mns": {"hidden": [[1.0, float("nan")]], "negative_slopes": [0.1]}},
        "mns.hidden: expected one [w_idleness",
    ),
    ({}, "mns: expected a table of the MNS network's weights"),
]


@pytest.mark.parametrize(("change", "line"), BAD_WEIGHTS)
def test_a_weight_file_of_the_wrong_shape_is_refused_naming_the_key(
    change: dict[str, object], line: str, tmp_path: Path
) -> None:
    from patrol_sumo import Scenario
    from patrol_sumo.errors import InputError

    file = tmp_path / "w.json"
    file.write_text(json.dumps(change))
    name = "suns" if "suns" in change else "mns"
    doc = {"graph": {"source": "grid"}, "strategy": {"name": name, "params": {"weights": str(file)}}}
    with pytest.raises(InputError) as info:
        Scenario.from_dict(doc)
    assert str(info.value).startswith(f"Scenario.from_dict(data): strategy.params.weights: {file}: {line}")


def test_certain_argmax_refuses_near_ties_and_keeps_exact_ones() -> None:
    from patrol_sumo.strategies.pooled import TARGET_PENALTY, certain_argmax

    same = lambda j, k: True  # noqa: E731
    different = lambda j, k: False  # noqa: E731
    assert certain_argmax([0.1, 0.5, 0.3], [0, 0, 0], 1e-9, different) == 1
    assert certain_argmax([0.1, 0.5, 0.5 - 1e-10], [0, 0, 0], 1e-9, different) is None  # within 2 errors
    assert certain_argmax([0.1, 0.5, 0.5 - 1e-8], [0, 0, 0], 1e-9, different) == 1
    assert certain_argmax([0.5, 0.5], [0, 0], 1e-9, same) == 0  # an exact tie: the first, as argmax
    assert certain_argmax([0.5, 0.5], [0, 0], 1e-9, different) is None
    assert certain_argmax([0.5, 0.5], [1, 0], 1e-9, same) == 1  # the penalty decides
    # a teammate on each: compared after the penalty, whose rounding counts in the margin
    assert certain_argmax([0.5, 0.5 + 1e-13], [1, 1], 0.0, different) is None
    assert certain_argmax([0.5, 0.7], [3, 3], 1e-9, different) == 1
    assert TARGET_PENALTY > 1


def test_pooled_inbox_equals_one_by_one() -> None:
    from patrol_sumo.comms import CommsBus

    w = weights_of(6, {(i, i + 1): 1.0 for i in range(5)})
    rng = np.random.default_rng(4)
    bus = CommsBus(30, latency=1.0)
    for k in range(200):
        sender, t = int(rng.integers(1, 30)), k / 5
        bus.broadcast(sender, t, IdleTable(rng.random(6) * 50))
        bus.broadcast(sender, t, GoingTo(int(rng.integers(6))))
    one, merged = (build(MinimalNetworkStrategy, w, team=30) for _ in range(2))
    est_one, est_merged = IdlenessEstimate(6), IdlenessEstimate(6)
    inbox = bus.collect(0, 1e9)
    for m in inbox.messages:
        one.receive(Inbox.holding([m]), est_one)
    merged.receive(inbox, est_merged)
    assert np.array_equal(est_one.last_visit, est_merged.last_visit) and est_one.last_visit.max() > 0
    assert np.array_equal(one.targets.targets, merged.targets.targets)


@pytest.mark.parametrize("timeout", [float("inf"), 12.0])
def test_pooled_digest_equals_receiving_every_message(timeout: float) -> None:
    """On a perfect bus the pooled strategies read the tables' and targets' digests; same end state."""
    from strategy_views import Team, arrive_in_both

    rng = np.random.default_rng(12)
    team, n = 10, 7
    w = weights_of(n, {(i, i + 1): 1.0 for i in range(n - 1)})
    nbrs = tuple(tuple(int(j) for j in np.flatnonzero(row > 0)) for row in w)
    fast, slow = (
        Team(lambda c: MinimalNetworkStrategy(MinimalNetworkStrategy.Params(), c), team, n, nbrs, timeout)
        for _ in range(2)
    )
    t, used = 0.0, 0
    for _ in range(2000):
        t += float(rng.choice([0.0, 0.1, 0.7, 1.3]))  # non-integer times: tables' implied visits round
        a, v, target = (int(x) for x in rng.integers((team, n, n)))

        def payloads(est: IdlenessEstimate, t: float, target: int = target) -> list[object]:
            return [IdleTable.of(est, t), GoingTo(target)]

        used += arrive_in_both(fast, slow, a, t, v, payloads, IdleTable)
        one, other = fast.strategies[a], slow.strategies[a]
        assert np.array_equal(fast.estimates[a].last_visit, slow.estimates[a].last_visit)
        assert np.array_equal(one.targets.targets, other.targets.targets)
        everywhere = tuple(range(n))
        assert one.targets.counts_at(everywhere, t) == other.targets.counts_at(everywhere, t)
    assert used > 1900 and fast.bus.delivered == slow.bus.delivered > 0


def test_table_digest_leaves_out_the_readers_own_tables() -> None:
    """A table's implied last visits can round above the sender's own (t - (t - lv) > lv), so a
    reader's own tables must never enter what the others' tables say."""
    from patrol_sumo.strategies.messages import TableDigest

    t, lv = 2.1, 0.1
    assert t - (t - lv) > lv  # the rounding the exclusion guards against
    digest = TableDigest(3)
    for sender, table in ((0, [9.0, 1.0]), (1, [2.0, 3.0]), (2, [4.0, 0.5]), (1, [1.0, 5.0])):
        digest.add(Message(sender, 10.0, IdleTable(10.0 - np.array(table))))
    assert digest.others(0).tolist() == [4.0, 5.0]  # type: ignore[union-attr]
    assert digest.others(1).tolist() == [9.0, 1.0]  # type: ignore[union-attr]
    assert digest.others(2).tolist() == [9.0, 5.0]  # type: ignore[union-attr]
    assert TableDigest(1).others(0) is None


def test_coordination_stays_among_neighbours_when_every_one_is_crowded() -> None:
    from patrol_sumo.strategies.pooled import choose_neighbour

    y = np.array([5.0, 0.1, 0.9, 0.3])  # vertex 0, not a neighbour of 2, scores highest
    assert choose_neighbour(y, (1, 3), np.array([0, 0])) == 3
    assert choose_neighbour(y, (1, 3), np.array([1, 0])) == 3  # a teammate heads for 1
    # twelve teammates on each neighbour: 12 x 9999 below MAGESim's -99999 non-neighbour mark
    assert choose_neighbour(y, (1, 3), np.array([12, 13])) == 1


def test_shortest_paths_equal_networkx_and_follow_a_changed_edge_set() -> None:
    import networkx as nx

    from patrol_sumo.strategies.paths import ShortestPaths, dijkstra, out_edges, path_to

    rng = np.random.default_rng(11)
    paths = ShortestPaths()
    for trial in range(30):
        n = int(rng.integers(2, 25))
        w = np.where(rng.random((n, n)) < 0.3, rng.integers(1, 6, (n, n)).astype(float), 0.0)
        np.fill_diagonal(w, 0.0)
        g = nx.DiGraph()
        g.add_nodes_from(range(n))
        g.add_weighted_edges_from((u, v, w[u, v]) for u, v in zip(*np.nonzero(w), strict=True))
        want = nx.single_source_dijkstra_path_length(g, 0)
        got = paths.distances(w, 0)  # same ShortestPaths on graphs of changing size and edge set
        assert [got[v] for v in range(n)] == [want.get(v, np.inf) for v in range(n)]
        dist, pred = dijkstra(out_edges(w), 0)
        for v in want:
            p = path_to(pred, 0, v)  # a real path of the shortest length
            assert p[0] == 0 and sum(w[a, b] for a, b in zip(p, p[1:], strict=False)) == want[v]
        if trial == 0:
            w2 = w.copy()
            w2[w2 > 0] *= 2.0  # same edges, new weights: the cached edge set is reused
            assert np.array_equal(paths.distances(w2, 0), 2.0 * paths.distances(w, 0))
    # ties between equal-length paths go to the lower vertex id: 0->1->3 and 0->2->3 both cost 2
    tie = np.zeros((4, 4))
    tie[0, 1] = tie[0, 2] = tie[1, 3] = tie[2, 3] = 1.0
    assert paths.path(tie, 0, 3) == [0, 1, 3]
    assert out_edges(tie, tie >= 0).indptr[-1] == 16  # an explicit edge set may include zero weights


@pytest.mark.parametrize("size", [7, 40])  # the plain-float path for a few scores, numpy's for many
@pytest.mark.parametrize("as_list", [False, True])
def test_random_ties_draw_what_generator_choice_draws(size: int, as_list: bool) -> None:
    """The tie-break takes the index Generator.choice would (so results match earlier versions)."""
    from patrol_sumo.strategies.conscientious import ConscientiousReactiveStrategy

    w = weights_of(8, {(0, k): 1.0 for k in range(1, 8)})
    cr = build(ConscientiousReactiveStrategy, w)
    twin = np.random.default_rng(0)  # build() seeds the agent's generator with 0
    rng = np.random.default_rng(9)
    ties = 0
    for _ in range(2000):
        scores = rng.integers(0, 3, size).astype(float)
        best = np.flatnonzero(scores == scores.max())
        expected = int(best[0]) if len(best) == 1 else int(twin.choice(best))
        ties += len(best) > 1
        given = scores.tolist() if as_list else scores
        assert cr.argmax_random_ties(tuple(range(size)), given) == expected
    assert ties > 1000


def test_a_target_book_follows_a_digest_until_it_is_written() -> None:
    from patrol_sumo.comms import CommsBus
    from patrol_sumo.strategies.books import TargetBook

    bus = CommsBus(4)  # perfect: the inbox offers GOING_TO's digest
    bus.broadcast(1, 1.0, GoingTo(5))
    bus.broadcast(0, 1.5, GoingTo(2))  # the book's own announcement: never counted
    book = TargetBook(4, me=0)
    book.hear(bus.collect(0, 1.5), GoingTo, "target")
    assert book.counts_at((2, 5)) == [0, 1]
    bus.broadcast(2, 2.0, GoingTo(5))  # a later broadcast: the book reads the record as it is
    assert book.counts_at((2, 5)) == [0, 2]
    assert book.targets.tolist() == [-1, 5, 5, -1] and not book.targets.flags.writeable
    # written by a message outside the bus: the record's announcements first, then it
    book.hear(Inbox.holding([Message(3, 2.5, GoingTo(2))]), GoingTo, "target")
    assert book.targets.tolist() == [-1, 5, 5, 2]
    assert book.times.tolist() == [-np.inf, 1.0, 2.0, 2.5]
    assert book.counts_at((2, 5)) == [1, 2]
    bus.broadcast(1, 3.0, GoingTo(2))  # no longer followed
    assert book.targets.tolist() == [-1, 5, 5, 2] and book.counts_at((2, 5)) == [1, 2]
    timed = TargetBook(4, me=0, timeout=60.0)  # with a timeout the book copies the record at once
    timed.hear(bus.collect(1, 3.0), GoingTo, "target")
    bus.broadcast(3, 4.0, GoingTo(5))
    assert timed.targets.tolist() == [-1, 2, 5, -1] and timed.counts_at((2, 5), 4.0) == [1, 1]
