"""The digest contract (patrol_sumo/comms/message.py): a book that reads a payload kind's digest
ends where reading every message one by one ends, whatever came before and whatever it sent."""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

import patrol_sumo.strategies as strategies_package
from patrol_sumo.comms import CommsBus, Inbox, digest_of
from patrol_sumo.strategies import Arrive, GoingTo, IdlenessEstimate, IdleTable, TargetBook

TEAM, N = 9, 7

# per payload kind with a digest: a random payload (from the sender's estimate), and what the books
# keep from it (the state compared)
CASES: dict[type, tuple[Callable[..., Any], Callable[..., Any]]] = {
    Arrive: (
        lambda rng, est, t, v: Arrive(v, int(rng.integers(N))),  # the sender's own visit, as SEBS says
        lambda inbox, est, book, me: (
            est.hear_visits(inbox, Arrive, "vertex", "sent_at"),
            book.hear(inbox, Arrive, "next"),
        ),
    ),
    GoingTo: (
        lambda rng, est, t, v: GoingTo(int(rng.integers(N))),
        lambda inbox, est, book, me: book.hear(inbox, GoingTo, "target"),
    ),
    IdleTable: (
        lambda rng, est, t, v: IdleTable.of(est, t),
        lambda inbox, est, book, me: est.pool_tables(inbox, me),
    ),
}


def _digest_kinds() -> set[type]:
    """Every payload class in the strategies package that names a digest."""
    found = set()
    for info in pkgutil.iter_modules(strategies_package.__path__):
        module = importlib.import_module(f"{strategies_package.__name__}.{info.name}")
        for _, cls in inspect.getmembers(module, inspect.isclass):
            if cls.__module__ == module.__name__ and digest_of(cls) is not None:
                found.add(cls)
    return found


def test_every_digest_is_held_to_the_contract() -> None:
    assert _digest_kinds() == set(CASES)


@pytest.mark.parametrize("kind", list(CASES), ids=lambda k: k.__name__)
@pytest.mark.parametrize("timeout", [float("inf"), 5.0])
def test_reading_a_digest_ends_where_reading_every_message_ends(kind: type, timeout: float) -> None:
    make, keep = CASES[kind]
    rng = np.random.default_rng(7)
    # the same deliveries, with and without a digest: a blackout that never comes makes a bus imperfect
    buses = {"digest": CommsBus(TEAM), "messages": CommsBus(TEAM, blackouts=[(1e12, 2e12, 0)])}
    state = {
        name: [(IdlenessEstimate(N), TargetBook(TEAM, a, timeout)) for a in range(TEAM)] for name in buses
    }
    t, offered = 0.0, 0
    for _ in range(1500):
        t += float(rng.choice([0.0, 0.0, 0.25, 1.0]))  # simultaneous sends, as on an arrival
        a, v = int(rng.integers(TEAM)), int(rng.integers(N))
        payload = None
        for name, bus in buses.items():
            est, book = state[name][a]
            inbox = bus.collect(a, t)
            offered += name == "digest" and inbox.digest(kind) is not None
            if name == "digest":
                keep(inbox, est, book, a)
            else:
                assert inbox.digest(kind) is None
                for m in inbox.messages:
                    keep(Inbox.holding([m]), est, book, a)
            est.visit(v, t)  # an own visit, which the digest's reader must not be thrown by
            payload = payload if payload is not None else make(rng, est, t, v)
            bus.broadcast(a, t, payload)
        fast, slow = state["digest"][a], state["messages"][a]
        assert np.array_equal(fast[0].last_visit, slow[0].last_visit)
        assert np.array_equal(fast[1].current(t), slow[1].current(t))
        assert fast[1].counts_at(tuple(range(N)), t) == slow[1].counts_at(tuple(range(N)), t)
    assert offered > 1000
    assert any(book.targets.max() >= 0 for _, book in state["digest"]) or kind is IdleTable
    assert max(est.last_visit.max() for est, _ in state["digest"]) > 0
