"""Message payloads that several strategies share."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Message
from patrol_sumo.strategies.base import IdlenessEstimate


def _covering(values: NDArray[Any], index: int, fill: float) -> NDArray[Any]:
    """``values``, or a copy at least twice as long padded with ``fill``, so that ``index`` is in it."""
    if index < len(values):
        return values
    more = max(index + 1, 2 * len(values)) - len(values)
    return np.concatenate([values, np.full(more, fill, dtype=values.dtype)])


class IntentionDigest:
    """Every sender's last announced target and its time, with a tally of the targets per vertex.

    The team-wide record that :meth:`TargetBook.adopt` takes.

    Args:
        n_agents: Team size.
    """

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


def pool_idleness(estimate: IdlenessEstimate, message: Message) -> None:
    """Pool a received table into ``estimate`` by elementwise minimum.

    The sender's values are aged by the delivery delay, i.e. the minimum is taken on last-visit
    times (``max``), so latency never makes a vertex look fresher than it is.
    """
    table: IdleTable = message.payload
    np.maximum(estimate.last_visit, table.last_visits(message.sent_at), out=estimate.last_visit)


class TargetBook:
    """The last announced target of every other agent (-1 = none yet), forgotten after a timeout.

    Args:
        team_size: Number of agents.
        me: This agent's index (never recorded).
        timeout: How long an announcement counts (s); ``inf``: until the sender announces again.
    """

    def __init__(self, team_size: int, me: int, timeout: float = float("inf")) -> None:
        self.me = me
        self.timeout = timeout
        self._targets = np.full(team_size, -1, dtype=int)
        self._times = np.full(team_size, -np.inf)
        self._heading: NDArray[np.int64] | None = None
        # a team-wide record this book follows since :meth:`adopt` (its arrays are read, not copied)
        self._record: IntentionDigest | None = None

    @property
    def targets(self) -> NDArray[np.int64]:
        """Each agent's last announced target (-1: none, and always for this agent); writable."""
        if self._record is not None:
            self._take_record()
        return self._targets

    @property
    def times(self) -> NDArray[np.float64]:
        """When each agent announced it (``-inf``: never); writable."""
        if self._record is not None:
            self._take_record()
        return self._times

    @property
    def heading(self) -> NDArray[np.int64] | None:
        """How many other agents head for each vertex, when known along with ``targets``.

        Known after :meth:`adopt`; ``None`` otherwise. Code that writes ``targets`` itself must
        clear it.
        """
        return self._heading if self._record is None else self._heading_of(self._record)

    @heading.setter
    def heading(self, value: NDArray[np.int64] | None) -> None:
        if self._record is not None:
            self._take_record()
        self._heading = value

    def _take_record(self) -> None:
        """Copy the followed record's announcements into this book's own arrays, and stop following."""
        record, self._record = self._record, None
        assert record is not None
        self._copy(record)
        self._heading = self._heading_of(record)

    def _copy(self, record: IntentionDigest) -> None:
        """Write the record's announcements, less this agent's own, into this book's arrays."""
        self._targets[:] = record.next
        self._times[:] = record.sent_at
        self._targets[self.me], self._times[self.me] = -1, -np.inf

    def _heading_of(self, record: IntentionDigest) -> NDArray[np.int64]:
        """The record's tally of each vertex less this agent's own announcement (a new array)."""
        counts = record.heading.copy()
        own = int(record.next[self.me])
        if own >= 0:
            counts[own] -= 1
        return counts

    def announce(self, sender: int, target: int, t: float = 0.0) -> None:
        """Record that ``sender`` heads for ``target`` (said at time ``t``)."""
        if sender != self.me:
            self.targets[sender] = target
            self.times[sender] = t
            self._heading = None

    def adopt(self, record: IntentionDigest) -> None:
        """Take every agent's last announcement from a team-wide record that includes this agent's own.

        While announcements never expire, the book then follows the record instead of copying it:
        it reads the record's announcements, and its tally of each vertex less this agent's own, as
        they are when read, until something writes the book's targets. That is what a copy would
        say wherever a strategy reads it: the record changes only with the next broadcast, after
        the decision that reads it, and a book written later by messages gets every announcement
        since its last read, which the record already holds. With a timeout the book copies it.
        """
        if self.timeout == float("inf"):
            self._record = record
            return
        self._record = None
        self._copy(record)
        self._heading = None

    def announce_all(
        self, senders: NDArray[np.int64], targets: NDArray[np.int64], times: NDArray[np.float64]
    ) -> None:
        """:meth:`announce` each ``(sender, target, time)`` in order: the last one per sender counts."""
        if len(senders) == 0:
            return
        self.heading = None
        # the last row of each sender: a maximum of row numbers (ufunc.at applies every one)
        last_row = np.full(len(self.targets), -1, dtype=np.int64)
        np.maximum.at(last_row, senders, np.arange(len(senders)))
        last_row[self.me] = -1
        who = np.flatnonzero(last_row >= 0)
        rows = last_row[who]
        self.targets[who] = targets[rows]
        self.times[who] = times[rows]

    def current(self, now: float) -> NDArray[np.int64]:
        """Every agent's target still in force at ``now`` (-1 for none, or too old)."""
        if self.timeout == float("inf"):
            return self.targets
        return np.where(now - self.times <= self.timeout, self.targets, -1)

    def count_at(self, vertices: tuple[int, ...], now: float = 0.0) -> NDArray[np.int64]:
        """How many other agents target each of ``vertices``: :meth:`count` at those vertices."""
        return np.array(self.counts_at(vertices, now), dtype=np.int64)

    def counts_at(self, vertices: tuple[int, ...], now: float = 0.0) -> list[int]:
        """:meth:`count_at` as a list (for a loop over the vertices, which reads ints faster)."""
        record = self._record
        if record is not None:  # counted team-wide as the announcements came in (see adopt)
            # item() reads an entry as a Python int, at a fraction of int(array[v])'s cost
            tally, own, known = record.heading.item, record.next.item(self.me), len(record.heading)
            return [(tally(v) - (v == own)) if v < known else 0 for v in vertices]
        heading = self._heading
        if heading is not None:
            known, at = len(heading), heading.item
            return [at(v) if v < known else 0 for v in vertices]
        targets = self.current(now)
        if len(targets) <= 64:  # a small team: counting a list beats a bincount of every vertex
            listed = targets.tolist()
            return [listed.count(v) for v in vertices]
        counts: list[int] = np.bincount(targets[targets >= 0], minlength=max(vertices) + 1)[
            list(vertices)
        ].tolist()
        return counts

    def count(self, n: int, now: float = 0.0) -> NDArray[np.int64]:
        """How many other agents target each of the ``n`` vertices (announcements in force at ``now``)."""
        targets = self.current(now)
        known = targets[targets >= 0]
        return np.bincount(known, minlength=n)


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
