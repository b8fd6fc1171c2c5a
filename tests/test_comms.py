"""The comms bus: latency, range (vehicle positions at send time) and seeded loss."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import pytest

from conftest import write_scenario
from patrol_sumo.agents import CommsBus
from patrol_sumo.comms import Inbox
from patrol_sumo.errors import InputError
from patrol_sumo.run.runner import build_layout
from patrol_sumo.scenario import load_scenario
from patrol_sumo.strategies import IdleTable
from patrol_sumo.world.sumo_world import SumoOptions, SumoWorld
from test_sumo_runs import GRID

LINE = np.array([[0.0, 0.0], [3.0, 4.0], [30.0, 0.0]])  # 5 m and 30 m from agent 0


def inbox_sizes(bus: CommsBus, t: float = 0.0) -> list[int]:
    return [len(bus.collect(i, t).messages) for i in range(3)]


def test_range_uses_distance_at_send_time() -> None:
    where = LINE.copy()
    bus = CommsBus(3, range_m=5.0, positions=lambda: where)
    bus.broadcast(0, 0.0, "hello")
    assert inbox_sizes(bus) == [0, 1, 0] and bus.out_of_range == 1
    where[2] = [0.0, 5.0]  # agent 2 drives closer before the next broadcast
    bus.broadcast(0, 1.0, "again")
    assert inbox_sizes(bus, 1.0) == [0, 1, 1]


def test_range_zero_reaches_nobody_and_unlimited_everybody() -> None:
    same_spot = np.zeros((3, 2))
    deaf = CommsBus(3, range_m=0.0, positions=lambda: same_spot)
    deaf.broadcast(1, 0.0, "x")
    assert inbox_sizes(deaf) == [0, 0, 0]
    loud = CommsBus(3, range_m=None)
    loud.broadcast(1, 0.0, "x")
    assert inbox_sizes(loud) == [1, 0, 1]


def test_latency_delays_delivery() -> None:
    bus = CommsBus(2, latency=2.0)
    bus.broadcast(0, 10.0, "x")
    assert bus.collect(1, 11.0).messages == []
    (msg,) = bus.collect(1, 12.0).messages
    assert msg.sent_at == 10.0 and msg.delivered_at == 12.0


def test_loss_is_one_seeded_draw_per_broadcast() -> None:
    def run(seed: int) -> list[list[int]]:
        bus = CommsBus(3, loss=0.5, rng=np.random.default_rng(seed))
        out = []
        for k in range(1000):
            bus.broadcast(0, float(k), k)
            out.append(inbox_sizes(bus, float(k)))
        assert bus.lost + sum(1 for o in out if o == [0, 1, 1]) == 1000
        return out

    a = run(7)
    assert all(o in ([0, 0, 0], [0, 1, 1]) for o in a)  # all receivers together, or none
    assert 400 < sum(o == [0, 0, 0] for o in a) < 600
    assert run(7) == a and run(8) != a
    everything_lost = CommsBus(3, loss=1.0, rng=np.random.default_rng(0))
    everything_lost.broadcast(0, 0.0, "x")
    assert inbox_sizes(everything_lost) == [0, 0, 0] and everything_lost.lost == 1


def test_bus_rejects_bad_settings() -> None:
    with pytest.raises(ValueError, match="loss"):
        CommsBus(2, loss=1.5, rng=np.random.default_rng(0))
    with pytest.raises(ValueError, match="positions"):
        CommsBus(2, range_m=10.0)


def test_sumo_world_reports_vehicle_positions() -> None:
    sc = load_scenario(GRID, {"team.size": 2})
    layout = build_layout(sc)
    g = layout.graph
    with SumoWorld(layout, sc.vehicle, SumoOptions()) as world:
        world.start([0, 12])
        assert world.agent_positions() == pytest.approx(np.array([g.position(0), g.position(12)]))
        world.dispatch(0, 1)
        world.dispatch(1, 13)
        world.advance(until=3.0)
        p = world.agent_positions()
        # mid-trip: between the two vertices (within the lane offset)
        assert g.position(1)[1] - 1 < p[0, 1] < g.position(0)[1] - 1 and abs(p[0, 0] - g.position(0)[0]) < 1
        world.advance(until=100.0)
        p = world.agent_positions()
        for agent, v in ((0, 1), (1, 13)):
            assert np.hypot(*(p[agent] - g.position(v))) < 1.5  # at the stop, just before the vertex


def test_scenario_comms_settings_are_validated(tmp_path: Path) -> None:
    body = (
        (GRID / "scenario.toml").read_text().replace("latency = 0.0", "latency = 0.0\nrange = -3\nloss = 1.5")
    )
    folder = write_scenario(tmp_path / "bad", body)
    with pytest.raises(InputError) as err:
        load_scenario(folder)
    text = str(err.value)
    assert "comms.range" in text and "a number >= 0" in text
    assert "comms.loss" in text and "probability" in text
    ok = write_scenario(tmp_path / "ok", body.replace("range = -3", "range = inf").replace("1.5", "0.25"))
    sc = load_scenario(ok)
    assert sc.comms.range is None and sc.comms.loss == 0.25


@pytest.mark.parametrize("n_messages", [5, 400])  # the bus's list path and its array path
def test_inbox_is_the_messages_in_order_without_own_or_unheard(n_messages: int) -> None:
    rng = np.random.default_rng(3)
    where = rng.uniform(0, 100, size=(6, 2))
    bus = CommsBus(6, latency=1.0, range_m=60.0, positions=lambda: where)
    sent = []
    for k in range(n_messages):
        sender = int(rng.integers(6))
        bus.broadcast(sender, float(k // 3), ("payload", k))
        sent.append((sender, k))
    t = float(n_messages // 3) - 1.0  # the last few are still on their way
    dist = np.hypot(*(where - where[2]).T)
    expected = [
        ("payload", k) for sender, k in sent if sender != 2 and dist[sender] <= 60.0 and k // 3 + 1.0 <= t
    ]
    inbox = bus.collect(2, t)
    assert [m.payload for m in inbox.messages] == expected and len(inbox) == len(expected)
    assert bus.collect(2, t).messages == []  # read once
    later = bus.collect(2, 1e9).messages
    assert all(m.sent_at >= t - 1.0 for m in later) and len(later) > 0


@pytest.mark.parametrize("n_messages", [9, 300])  # the list path and the array path
@pytest.mark.parametrize("kinds", [1, 2, 3])
def test_inbox_split_is_of_and_excluding(n_messages: int, kinds: int) -> None:
    from dataclasses import dataclass

    @dataclass(frozen=True)
    class A:
        k: int

    @dataclass(frozen=True)
    class B:
        k: int

    @dataclass(frozen=True)
    class C:
        k: int

    types = (A, B, C)[:kinds]
    bus = CommsBus(4, latency=0.0)
    for k in range(n_messages):
        bus.broadcast(k % 4, float(k), types[k % kinds](k))
    inbox = bus.collect(0, 1e9)
    for kind in (A, B, C):
        mine, rest = inbox.split(kind)
        assert [m.payload for m in mine.messages] == [m.payload for m in inbox.of(kind).messages]
        assert [m.payload for m in rest.messages] == [m.payload for m in inbox.excluding(kind).messages]
        assert len(mine) + len(rest) == len(inbox)
        assert all(type(m.payload) is kind for m in mine.messages)
        assert not any(type(m.payload) is kind for m in rest.messages)
        for other in (A, B, C):  # a part asked again: itself for its kind, nothing for another
            again = inbox.of(kind).of(other).messages
            assert [m.payload for m in again] == ([m.payload for m in mine.messages] if other is kind else [])
            assert len(inbox.of(kind).excluding(other)) == (0 if other is kind else len(mine))


def test_array_receipt_equals_one_by_one() -> None:
    """SEBS merges a large inbox with arrays: the same idleness and intentions as receive() per message."""
    from patrol_sumo.strategies import AgentContext, IdlenessEstimate
    from patrol_sumo.strategies.sebs import Arrive, SebsParams, SebsStrategy

    rng = np.random.default_rng(11)
    n, team = 12, 80
    nbrs = tuple(tuple(j for j in range(n) if j != i) for i in range(n))
    for variant in ("magesim", "patrolling_sim"):
        bus = CommsBus(team, latency=1.0)
        for k in range(600):  # senders repeat, so only each one's last intention may count
            bus.broadcast(
                int(rng.integers(1, team)), k / 10, Arrive(int(rng.integers(n)), int(rng.integers(n)))
            )
        ctx = AgentContext(0, team, nbrs, np.zeros((n, 2)), np.random.default_rng(0))
        one, merged = (SebsStrategy(SebsParams(variant=variant), ctx) for _ in range(2))  # type: ignore[arg-type]
        est_one, est_merged = IdlenessEstimate(n), IdlenessEstimate(n)
        inbox = bus.collect(0, 60.0)
        assert len(inbox) > 32  # the array path
        for m in inbox.messages:
            one.receive(Inbox.holding([m]), est_one)
        merged.receive(inbox, est_merged)
        assert np.array_equal(est_one.last_visit, est_merged.last_visit)
        assert np.array_equal(one.intent.targets, merged.intent.targets)
        assert np.array_equal(one.intent.times, merged.intent.times)
        assert (merged.intent.targets >= 0).sum() > 40


@dataclass(frozen=True)
class _Numbered:
    """A payload with a numeric column (appears only after the log has other messages)."""

    value: int
    columns: ClassVar[tuple[str, ...]] = ("value",)


def test_every_inbox_is_the_others_messages_delivered_since_the_last_read() -> None:
    """Small and large inboxes, own messages skipped, across log trims: against a brute-force list.

    Large inboxes are also read by their columns (filled in from the messages only when a large
    read first needs them, so across trims too) and by kind.
    """
    rng = np.random.default_rng(8)
    team = 5
    bus = CommsBus(team, latency=1.5)
    sent: list[tuple[int, float, Any]] = []  # sender, delivered_at, payload
    last_read = [-1.0] * team
    t, checked, by_columns, heard = 0.0, 0, 0, 0
    for k in range(12_000):
        t += float(rng.choice([0.0, 0.05, 0.5]))
        sender = int(rng.integers(team))
        payload = _Numbered(k) if k > 300 and k % 3 == 0 else k
        bus.broadcast(sender, t, payload)
        sent.append((sender, t + 1.5, payload))
        if rng.random() < (0.02 if k < 6000 else 0.4):  # sparse reads first: large inboxes
            r = int(rng.integers(team))
            inbox = bus.collect(r, t)
            mine = [(s, d, p) for s, d, p in sent if s != r and last_read[r] + 1e-9 < d <= t + 1e-9]
            assert [m.payload for m in inbox.messages] == [p for *_, p in mine]
            numbered = inbox.of(_Numbered)
            assert numbered.column("value", _Numbered).tolist() == [
                p.value for *_, p in mine if isinstance(p, _Numbered)
            ]
            for kind in (_Numbered, int, str):  # by kind, each less the receiver's own
                expected = [p for *_, p in mine if type(p) is kind]
                assert [m.payload for m in inbox.of(kind).messages] == expected
            assert inbox.column("sender").tolist() == [s for s, *_ in mine]
            assert inbox.column("delivered_at").tolist() == [d for _, d, _ in mine]
            assert len(inbox) == len(mine)
            heard += len(mine)
            last_read[r] = t
            checked += len(mine) > 0
            by_columns += len(mine) > 48  # the array path
    assert checked > 500 and by_columns > 20 and bus.delivered == heard


def test_log_forgets_what_everybody_read() -> None:
    bus = CommsBus(3)
    got = [0, 0, 0]
    for k in range(10_000):
        bus.broadcast(k % 3, float(k), k)
        for r in range(3):
            got[r] += sum(1 for m in bus.collect(r, float(k)).messages if m.payload == k)
    assert got == [6666, 6667, 6667]  # everybody heard everything but its own
    assert len(bus._log.messages) <= 4096 and bus.delivered == 20_000


def test_er_inbox_receipt_equals_one_by_one() -> None:
    from patrol_sumo.strategies import AgentContext, IdlenessEstimate
    from patrol_sumo.strategies.er import ErParams, Eta, ExpectedReactiveStrategy, Visited

    rng = np.random.default_rng(5)
    n, team = 10, 60
    nbrs = tuple(tuple(j for j in range(n) if j != i) for i in range(n))
    for messages in (20, 500):  # the inlined loop and the array path
        bus = CommsBus(team, latency=1.0)
        for k in range(messages):
            sender, t = int(rng.integers(1, team)), k / 10
            bus.broadcast(sender, t, Visited(int(rng.integers(n))))
            bus.broadcast(sender, t, Eta(int(rng.integers(n)), t + float(rng.integers(0, 3))))
        ctx = AgentContext(0, team, nbrs, np.zeros((n, 2)), np.random.default_rng(0))
        one, merged = (ExpectedReactiveStrategy(ErParams(), ctx) for _ in range(2))
        est_one, est_merged = IdlenessEstimate(n), IdlenessEstimate(n)
        inbox = bus.collect(0, 1e9)
        for m in inbox.messages:
            one.receive(Inbox.holding([m]), est_one)
        merged.receive(inbox, est_merged)
        assert np.array_equal(est_one.last_visit, est_merged.last_visit)
        assert one.queue == merged.queue and any(one.queue)
        assert np.array_equal(one.intent.targets, merged.intent.targets)
        assert np.array_equal(one.intent.times, merged.intent.times) and np.isfinite(one.intent.times).any()


@dataclass(frozen=True)
class _Note:
    """A plug-in subclass's own payload."""

    text: str


def test_a_subclass_adds_its_own_messages_and_keeps_the_base_receipt() -> None:
    """A subclass that extends receive() sees its own kind; the base's books see theirs, on one path."""
    from patrol_sumo.strategies import AgentContext, IdlenessEstimate
    from patrol_sumo.strategies.er import ErParams, ExpectedReactiveStrategy, Visited
    from patrol_sumo.strategies.neural import MinimalNetworkStrategy
    from patrol_sumo.strategies.sebs import Arrive, SebsParams, SebsStrategy

    n = 4
    nbrs = tuple(tuple(j for j in range(n) if j != i) for i in range(n))
    ctx = AgentContext(0, 3, nbrs, np.zeros((n, 2)), np.random.default_rng(0))
    for base, params, payload in (
        (SebsStrategy, SebsParams(), Arrive(1, 2)),
        (ExpectedReactiveStrategy, ErParams(), Visited(1)),
        (MinimalNetworkStrategy, None, IdleTable.snapshot(np.array([0.0, 5.0, 0.0, 0.0]))),
    ):

        class Noting(base):  # type: ignore[valid-type, misc]
            seen: list[str] = []

            def receive(self, inbox, idleness):  # type: ignore[no-untyped-def]
                super().receive(inbox, idleness)
                self.seen.extend(m.payload.text for m in inbox.of(_Note).messages)

        bus = CommsBus(3)
        bus.broadcast(1, 10.0, payload)
        bus.broadcast(2, 10.0, _Note("hello"))
        strategy, est = Noting(params if params is not None else base.Params(), ctx), IdlenessEstimate(n)
        strategy.receive(bus.collect(0, 10.0), est)
        assert Noting.seen == ["hello"], base.__name__
        assert est.last_visit[1] > 0, base.__name__  # vertex 1's visit heard by the base's books


def test_a_digest_is_offered_only_when_everybody_hears_everything_at_once() -> None:
    from patrol_sumo.strategies.messages import Arrive

    def digest_of(bus: CommsBus) -> object:
        bus.broadcast(0, 1.0, Arrive(2, 3))
        bus.broadcast(1, 1.0, _Numbered(1))  # a kind without a digest
        inbox = bus.collect(2, 5.0)
        assert inbox.digest(_Numbered) is None
        return inbox.digest(Arrive)

    perfect = digest_of(CommsBus(3))
    assert perfect is not None and perfect.visits[2] == 1.0 and perfect.next.tolist() == [3, -1, -1]  # type: ignore[attr-defined]
    rng = np.random.default_rng(0)
    for bus in (
        CommsBus(3, latency=0.5),
        CommsBus(3, loss=0.1, rng=rng),
        CommsBus(3, range_m=10.0, positions=lambda: np.zeros((3, 2))),
        CommsBus(3, blackouts=[(100.0, 200.0, 1)]),
    ):
        assert digest_of(bus) is None


@pytest.mark.parametrize("range_m", [None, 10.0])  # rows found when read; rows found at once (hidden)
def test_an_inbox_held_across_another_receivers_trim_keeps_its_messages(range_m: float | None) -> None:
    where = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1000.0, 0.0]])  # agent 3 is out of range
    bus = CommsBus(4, range_m=range_m, positions=lambda: where)
    t, first = 0.0, []
    for k in range(5000):
        t += 0.001
        sender = 1 + k % 3
        bus.broadcast(sender, t, _Numbered(k))
        if range_m is None or sender != 3:
            first.append((sender, t, k))
    held = bus.collect(0, t)  # large: positions in the log
    logged = bus._log.base + len(bus._log.messages)  # a broadcast nobody can hear is not logged
    for r in (1, 2, 3):
        bus.collect(r, t)
    for k in range(6000):
        t += 0.001
        bus.broadcast(1 + k % 3, t, _Numbered(-k))
    for r in (1, 2, 3):
        bus.collect(r, t)  # the log drops what everybody has read, the held inbox's messages too
    assert bus._log.base >= logged
    assert [m.payload.value for m in held.messages] == [k for *_, k in first] and len(held) == len(first)
    assert held.column("sender").tolist() == [s for s, *_ in first]
    assert held.column("sent_at").tolist() == [s for _, s, _ in first]
    assert held.of(_Numbered).column("value", _Numbered).tolist() == [float(k) for *_, k in first]
    assert [m.payload.value for m in bus.collect(0, t).messages][:2] == [0, -1]  # then the new ones


@pytest.mark.parametrize("timeout", [float("inf"), 3.0])
def test_a_target_book_holds_each_senders_last_announcement_however_often_read(timeout: float) -> None:
    """Heard inboxes of every size, read now and then or not for a long while (past many folds)."""
    from patrol_sumo.strategies import TargetBook
    from patrol_sumo.strategies.books import FOLD_AFTER
    from patrol_sumo.strategies.sebs import Arrive

    rng = np.random.default_rng(21)
    team = 40
    bus = CommsBus(team, latency=0.5)
    book = TargetBook(team, 0, timeout)
    last: dict[int, tuple[int, float]] = {}  # sender -> (target, sent at): the brute-force answer
    t, reads, since_read, longest = 0.0, 0, 0, 0  # inboxes heard between reads
    for k in range(30_000):
        t += 0.01
        sender = int(rng.integers(team))
        target = int(rng.integers(50))
        bus.broadcast(sender, t, Arrive(int(rng.integers(50)), target))
        # read often, then hear for a long while unread (past a fold), then read large inboxes
        if rng.random() < (0.3 if k < 20_000 else 0.002):
            inbox = bus.collect(0, t)
            for m in inbox.messages:
                last[m.sender] = (m.payload.next, m.sent_at)
            book.hear(inbox, Arrive, "next")
            since_read += 1
            if not 10_000 <= k < 20_000 and rng.random() < 0.5:
                expect = np.full(team, -1)
                for s, (v, sent) in last.items():
                    expect[s] = v if t - sent <= timeout else -1
                assert np.array_equal(book.current(t), expect)
                assert book.counts_at((1, 2, 3), t) == [int((expect == v).sum()) for v in (1, 2, 3)]
                longest, since_read, reads = max(longest, since_read), 0, reads + 1
    assert reads > 50 and longest > 10 * FOLD_AFTER and 0 not in last
