"""What an agent keeps from the messages it hears: its idleness estimates and its teammates' targets.

Each book takes a whole inbox at once and chooses inside how to merge it: a Python loop for a few
messages, array operations for many, or the bus's digest of every message of the kind where the
bus offers one (see :mod:`patrol_sumo.comms.message` for what that assumes). All three give the
same state, so a strategy calls a book once per inbox and never chooses.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms import Inbox
from patrol_sumo.strategies.messages import IdleTable, IntentionDigest, TableDigest

#: A batch of up to this many messages is merged in a Python loop, a larger one with array
#: operations (a loop step costs about 0.2 µs, a call into numpy about 5 µs).
LOOP_UP_TO = 32
#: Announcements of a team up to this size are counted in a list; larger teams with a bincount.
COUNT_IN_A_LIST_UP_TO = 64
#: A target book folds the inboxes it has heard into its arrays when read, or when more than this
#: many wait: a book nobody reads, such as ER's, keeps a few (kept longer, they would outlive the
#: young generations of Python's garbage collector and make its full collections more frequent).
FOLD_AFTER = 8
#: Where a message's times are in the :class:`~patrol_sumo.comms.Message` tuple.
_TIME_FIELD = {"sent_at": 1, "delivered_at": 3}


class IdlenessEstimate:
    """An agent's idleness estimates, stored as believed last-visit times.

    ``Î_v(t) = t - last_visit[v]``. All vertices start as last visited at time 0, so every
    estimate starts at 0 (spec §0.1: vertices are not "never visited = ∞").

    Args:
        n: Number of vertices.
        t0: Time of the start.
    """

    def __init__(self, n: int, t0: float = 0.0) -> None:
        self.last_visit: NDArray[np.float64] = np.full(n, t0, dtype=float)

    def at(self, t: float) -> NDArray[np.float64]:
        """The estimates ``Î(t)`` for all vertices (a new array)."""
        return t - self.last_visit

    def visit(self, v: int, t: float) -> None:
        """Record a visit of ``v`` at ``t`` (``Î_v(t) = 0``)."""
        self.last_visit[v] = t

    def set(self, v: int, idleness: float, t: float) -> None:
        """Set ``Î_v(t) = idleness``."""
        self.last_visit[v] = t - idleness

    def hear_visits(self, inbox: Inbox, kind: type, vertex: str = "vertex", at: str = "sent_at") -> None:
        """Each ``kind`` message says that its payload's ``vertex`` was visited at its ``at`` time.

        The estimate keeps the latest visit of each vertex (a heard visit older than the one it
        has changes nothing). Where the bus offers the kind's digest it is read instead, which
        assumes what ``ARRIVE`` guarantees: a message of the kind this agent sent reports its own
        visit, recorded in the estimate already.

        Args:
            inbox: What the agent read (messages of other kinds are left alone).
            kind: The payload type that reports visits.
            vertex: The payload field naming the visited vertex.
            at: ``"sent_at"`` (the visit happened when the message was sent) or ``"delivered_at"``
                (it counts from its receipt).
        """
        digest = inbox.digest(kind)
        if digest is not None and getattr(digest, "visited", None) == vertex:
            # every kind message so far at its send time (= its delivery: the bus is perfect); the
            # ones read before are merged already and the own ones are own visits: the same maximum
            visits = digest.visits
            k = min(len(visits), len(self.last_visit))
            np.maximum(self.last_visit[:k], visits[:k], out=self.last_visit[:k])
            return
        batch = inbox.of(kind)
        if len(batch) <= LOOP_UP_TO:
            last, when = self.last_visit, _TIME_FIELD[at]
            latest = last.item  # item(v): a Python float, read faster than last[v]
            for m in batch.messages:
                v, seen = getattr(m.payload, vertex), m[when]
                if seen > latest(v):
                    last[v] = seen
            return
        np.maximum.at(self.last_visit, batch.column(vertex, kind).astype(np.int64), batch.column(at))

    def pool_tables(self, inbox: Inbox, me: int) -> None:
        """Pool every received :class:`IdleTable` by elementwise minimum of idleness.

        The senders' values are aged by the delivery delay, i.e. the minimum is taken on last-visit
        times (a maximum), so latency never makes a vertex look fresher than it is.

        Args:
            inbox: What the agent read (messages of other kinds are left alone).
            me: This agent's index (its own tables, in a digest, are left out).
        """
        digest = inbox.digest(IdleTable)
        if isinstance(digest, TableDigest):
            # the others' tables merged by maximum say what this inbox's would: the earlier ones are
            # merged already and last visits only grow. The own table is left out: t - (t - v) can
            # round above v
            others = digest.others(me)
            if others is not None:
                np.maximum(self.last_visit, others, out=self.last_visit)
            return
        tables = [m.payload.last_visits(m.sent_at) for m in inbox.of(IdleTable).messages]
        if tables:
            pooled = tables[0] if len(tables) == 1 else np.maximum.reduce(tables)
            np.maximum(self.last_visit, pooled, out=self.last_visit)


class TargetBook:
    """The last announced target of every other agent (-1 = none yet), forgotten after a timeout.

    The inboxes it hears are kept as heard and folded into its arrays when the book is next read,
    or when more than ``FOLD_AFTER`` wait: only each sender's last announcement counts, so a fold
    walks back from the newest until it has one of every sender, and a book seldom read costs little.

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
        # a team-wide record this book follows (its arrays are read, not copied; see _follow)
        self._record: IntentionDigest | None = None
        # heard and not yet folded in: inboxes of one kind, which names its target in one field
        self._heard: list[Inbox] = []
        self._heard_kind: type = object  # that kind
        self._heard_field = ""  # and field

    @property
    def targets(self) -> NDArray[np.int64]:
        """Each agent's last announced target (-1: none, and always for this agent); read-only."""
        return self._read(self._targets, "next", -1)

    @property
    def times(self) -> NDArray[np.float64]:
        """When each agent announced it (``-inf``: never); read-only."""
        return self._read(self._times, "sent_at", -np.inf)

    def _read(self, own: NDArray[Any], field: str, mine: float) -> NDArray[Any]:
        """A read-only view of ``own``, or of the followed record's ``field`` with ``mine`` for this agent."""
        if self._heard:
            self._fold()
        record = self._record
        if record is None:
            out = own.view()
        else:
            out = getattr(record, field).copy()
            out[self.me] = mine
        out.setflags(write=False)
        return out

    def hear(self, inbox: Inbox, kind: type, target: str) -> None:
        """Each ``kind`` message announces that its sender heads for its payload's ``target``.

        The last announcement of each sender counts, from the message's send time.

        Args:
            inbox: What the agent read (messages of other kinds are left alone).
            kind: The payload type that announces targets.
            target: The payload field naming the target.
        """
        digest = inbox.digest(kind)
        if isinstance(digest, IntentionDigest) and digest.intended == target:
            self._heard.clear()  # the record holds every announcement so far
            self._follow(digest)
            return
        if kind is not self._heard_kind or target != self._heard_field:
            if self._heard:
                self._fold()
            self._heard_kind, self._heard_field = kind, target
        heard = self._heard
        heard.append(inbox.of(kind))
        if len(heard) > FOLD_AFTER:
            self._fold()

    def _fold(self) -> None:
        """Write each sender's last heard announcement into the book's arrays."""
        targets, times = self._writable()
        heard, kind, target = self._heard, self._heard_kind, self._heard_field
        if sum(map(len, heard)) > LOOP_UP_TO * len(heard):  # large inboxes: each with arrays, in order
            for batch in heard:
                if not len(batch):
                    continue
                senders = batch.column("sender")
                # the last row of each sender: a maximum of row numbers (ufunc.at applies every one)
                last_row = np.full(len(targets), -1, dtype=np.int64)
                np.maximum.at(last_row, senders, np.arange(len(senders)))
                last_row[self.me] = -1
                who = np.flatnonzero(last_row >= 0)
                rows = last_row[who]
                targets[who] = batch.column(target, kind).astype(np.int64)[rows]
                times[who] = batch.column("sent_at")[rows]
        else:  # newest first: each sender's first one seen counts, until every other sender has one
            me, others = self.me, len(targets) - 1
            seen: set[int] = set()
            for batch in reversed(heard):
                for m in reversed(batch.messages):
                    sender = m.sender
                    if sender != me and sender not in seen:
                        seen.add(sender)
                        targets[sender] = getattr(m.payload, target)
                        times[sender] = m.sent_at
                if len(seen) == others:
                    break
        heard.clear()

    def _writable(self) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        """The book's own arrays, to be written (a followed record copied in first)."""
        record, self._record = self._record, None
        if record is not None:
            self._copy(record)
        return self._targets, self._times

    def _copy(self, record: IntentionDigest) -> None:
        """Write the record's announcements, less this agent's own, into this book's arrays."""
        self._targets[:] = record.next
        self._times[:] = record.sent_at
        self._targets[self.me], self._times[self.me] = -1, -np.inf

    def _follow(self, record: IntentionDigest) -> None:
        """Take every agent's last announcement from a team-wide record that includes this agent's own.

        While announcements never expire, the book then follows the record instead of copying it:
        it reads the record's announcements, and its tally of each vertex less this agent's own, as
        they are when read, until something writes the book. That is what a copy would say wherever
        a strategy reads it: the record changes only with the next broadcast, after the decision
        that reads it, and a book written later by messages gets every announcement since its last
        read, which the record already holds. With a timeout the book copies it.
        """
        if self.timeout == float("inf"):
            self._record = record
            return
        self._record = None
        self._copy(record)

    def current(self, now: float) -> NDArray[np.int64]:
        """Every agent's target still in force at ``now`` (-1 for none, or too old)."""
        if self.timeout == float("inf"):
            return self.targets
        return np.where(now - self.times <= self.timeout, self.targets, -1)

    def counts_at(self, vertices: tuple[int, ...], now: float = 0.0) -> list[int]:
        """How many other agents target each of ``vertices`` (announcements in force at ``now``)."""
        if self._heard:
            self._fold()
        record = self._record
        if record is not None:  # counted team-wide as the announcements came in (see _follow)
            # item() reads an entry as a Python int, at a fraction of int(array[v])'s cost
            tally, own, known = record.heading.item, record.next.item(self.me), len(record.heading)
            return [(tally(v) - (v == own)) if v < known else 0 for v in vertices]
        targets = self.current(now)
        if len(targets) <= COUNT_IN_A_LIST_UP_TO:  # counting a list beats a bincount of every vertex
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
