"""Message payloads that several strategies share, and the bus's digests of them.

A digest says which payload field it follows (``intended``: the announced target; ``visited``: the
vertex whose latest visit it keeps), so that a book (:mod:`patrol_sumo.strategies.books`) uses it
only for that field.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Message

if TYPE_CHECKING:
    from patrol_sumo.strategies.books import IdlenessEstimate


def _covering(values: NDArray[Any], index: int, fill: float) -> NDArray[Any]:
    """``values``, or a copy at least twice as long padded with ``fill``, so that ``index`` is in it."""
    if index < len(values):
        return values
    more = max(index + 1, 2 * len(values)) - len(values)
    return np.concatenate([values, np.full(more, fill, dtype=values.dtype)])


class IntentionDigest:
    """Every sender's last announced target and its time, with a tally of the targets per vertex.

    The team-wide record that a :class:`~patrol_sumo.strategies.books.TargetBook` follows.

    Args:
        n_agents: Team size.
    """

    #: The payload field that names the announced target.
    intended: ClassVar[str]

    def __init__(self, n_agents: int) -> None:
        self.next = np.full(n_agents, -1, dtype=int)  #: each sender's last announced target
        self.sent_at = np.full(n_agents, -np.inf)  #: and when it said so
        self.heading = np.zeros(16, dtype=np.int64)  #: how many senders' last target each vertex is

    def announce(self, sender: int, target: int, t: float) -> None:
        """Record ``sender``'s announcement of ``target`` at ``t``."""
        self.heading = _covering(self.heading, target, 0)
        before = self.next[sender]
        if before >= 0:
            self.heading[before] -= 1
        self.heading[target] += 1
        self.next[sender] = target
        self.sent_at[sender] = t


class ArriveDigest(IntentionDigest):
    """Every ``ARRIVE`` sent so far: the latest send time at each vertex, and the senders' intentions.

    The bus keeps one per run from the first ``ARRIVE`` on (see ``Inbox.digest``).

    Args:
        n_agents: Team size.
    """

    intended = "next"
    #: The payload field whose latest send time per vertex :attr:`visits` keeps.
    visited: ClassVar[str] = "vertex"

    def __init__(self, n_agents: int) -> None:
        super().__init__(n_agents)
        self.visits = np.full(16, -np.inf)  #: latest send time of an ARRIVE at each vertex (grows)

    def add(self, message: Message) -> None:
        """Fold one ``ARRIVE`` in."""
        p = message.payload
        self.visits = _covering(self.visits, p.vertex, -np.inf)
        if message.sent_at > self.visits[p.vertex]:
            self.visits[p.vertex] = message.sent_at
        self.announce(message.sender, p.next, message.sent_at)


class GoingToDigest(IntentionDigest):
    """Every ``GOING_TO`` sent so far: the senders' intentions (see ``Inbox.digest``)."""

    intended = "target"

    def add(self, message: Message) -> None:
        """Fold one ``GOING_TO`` in."""
        self.announce(message.sender, message.payload.target, message.sent_at)


class TableDigest:
    """Every ``IDLE_TABLE`` sent so far: per sender, the running maximum of its tables' last visits.

    A table implies the last visits ``sent_at - Î``; what the others' tables say is then one maximum
    over the other senders' rows.

    Args:
        n_agents: Team size.
    """

    def __init__(self, n_agents: int) -> None:
        self.n_agents = n_agents
        self.highest: NDArray[np.float64] | None = None  #: (senders, vertices), sized by the first table

    def add(self, message: Message) -> None:
        """Fold one ``IDLE_TABLE`` in."""
        last = message.payload.last_visits(message.sent_at)
        if self.highest is None:
            self.highest = np.full((self.n_agents, len(last)), -np.inf)
        row = self.highest[message.sender]
        np.maximum(row, last, out=row)

    def others(self, me: int) -> NDArray[np.float64] | None:
        """The largest last visit of each vertex in any table but ``me``'s (``None``: no others)."""
        h = self.highest
        if h is None or self.n_agents < 2:
            return None
        # one maximum over every row, ``me``'s set to -inf for it (the same value as over the others)
        mine = h[me].copy()
        h[me] = -np.inf
        out: NDArray[np.float64] = h.max(axis=0)
        h[me] = mine
        return out


@dataclass(frozen=True, eq=False)
class IdleTable:
    """``IDLE_TABLE(Î)``: the sender's whole idleness table at the send time (a read-only copy).

    Attributes:
        idleness: ``Î`` of every vertex, in seconds, at the message's ``sent_at``.
    """

    idleness: NDArray[np.float64]
    _implied: dict[float, NDArray[np.float64]] = field(default_factory=dict, repr=False, compare=False)
    digest: ClassVar[type[TableDigest]] = TableDigest

    @classmethod
    def of(cls, estimate: IdlenessEstimate, t: float) -> IdleTable:
        """A snapshot of ``estimate`` at time ``t``."""
        return cls.snapshot(estimate.at(t))

    @classmethod
    def snapshot(cls, idleness: NDArray[np.float64]) -> IdleTable:
        """The table of ``idleness``, a fresh array that becomes read-only (the sender keeps no alias)."""
        idleness.setflags(write=False)
        return cls(idleness)

    def last_visits(self, sent_at: float) -> NDArray[np.float64]:
        """``sent_at - Î``: the last visits the table says, for a message sent at ``sent_at`` (read-only).

        Every receiver of a broadcast needs the same array, so it is computed once.
        """
        last = self._implied.get(sent_at)
        if last is None:
            last = sent_at - self.idleness
            last.setflags(write=False)
            self._implied[sent_at] = last
        return last


@dataclass(frozen=True)
class GoingTo:
    """``GOING_TO(x)``: the sender's next target.

    Attributes:
        target: The vertex the sender heads for.
    """

    target: int

    digest: ClassVar[type[GoingToDigest]] = GoingToDigest


@dataclass(frozen=True)
class Arrive:
    """``ARRIVE(v, next)`` (the spec's ``ARRIVE_SEBS``): the sender is at ``vertex``, going to ``next``.

    Attributes:
        vertex: The vertex the sender just reached.
        next: The vertex it chose.
    """

    vertex: int
    next: int

    columns: ClassVar[tuple[str, ...]] = ("vertex", "next")
    digest: ClassVar[type[ArriveDigest]] = ArriveDigest
