"""The message bus between agents: broadcast to the others in range, delivered after a latency.

Every broadcast is written once to a shared log; each receiver keeps a cursor into it and reads
the messages delivered since its last read as an :class:`Inbox`. Payload types that name
``columns`` also get one numeric column per field in the log, so a strategy can merge a whole inbox
with array operations instead of one Python call per message (a team of 1,000 reads about a
thousand messages per decision). A payload type may also name a ``digest``: a running summary of
every message of that kind, kept by the log as they are sent, which a receiver may read instead of
its messages when every broadcast reaches every other agent at once (see :meth:`Inbox.digest`).
"""

from __future__ import annotations

import bisect
import math
from abc import ABC, abstractmethod
from collections import deque
from collections.abc import Callable, Sequence
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms.message import Digest, Message, columns_of, digest_of

#: Where every agent is now, ``(n_agents, 2)`` in metres.
PositionsFn = Callable[[], NDArray[np.float64]]


#: The messages of one kind in the log, with their log indices (ascending).
_Stream = tuple[list[Message], list[int]]

#: An inbox of up to this many messages is a list of them, filtered in Python; a larger one names
#: its rows of the log and filters them with arrays (about where the two cost the same).
FILTER_IN_PYTHON_UP_TO = 48


class _Log:
    """The messages of a run, with a column per header field and per numeric payload field.

    Only the messages and their delivery times are kept on every append; the other columns are
    Python lists filled in from the messages when a large read first needs them (most inboxes
    are small and read the messages themselves), and mirrored into arrays.

    Args:
        n_agents: Team size (digests are made with it).
        perfect: Every message reaches every other agent at its send time; digests are kept
            only then, as only then are they offered.
    """

    HEADER = ("kind", "sender", "sent_at", "delivered_at")

    def __init__(self, n_agents: int, perfect: bool) -> None:
        self.n_agents = n_agents
        self.perfect = perfect
        self.digests: dict[type, Digest] = {}  # per payload type that names one: every message's summary
        self.messages: list[Message] = []
        self.delivered_at: list[float] = []  # kept on every append: reads bisect it
        self.base = 0  # log index of messages[0] (earlier ones were read by everybody and dropped)
        self.kinds: dict[type, int] = {}
        # per kind: its messages and their log indices, so that a receiver finds its inbox's
        # messages of one kind by bisection instead of a test of each (a trim makes new lists)
        self.streams: dict[type, _Stream] = {}
        self._lists: dict[str, list[Any]] = {name: [] for name in self.HEADER if name != "delivered_at"}
        self._filled = 0  # how many messages the lists hold
        self.hidden: dict[int, NDArray[np.bool_]] = {}  # log index -> receivers that must not read it
        self._arrays: dict[str, tuple[NDArray[Any], int]] = {}  # column -> (buffer, values filled in)
        # how many trims so far: an inbox that names its messages by position in the log knows by it
        # whether the columns have shifted since (its own list of messages stays as it was: a trim
        # starts a new list instead of cutting the old one)
        self.trims = 0

    def add_kind(self, payload_type: type) -> None:
        """Give ``payload_type`` its kind number, columns and (on a perfect bus) digest."""
        self.kinds[payload_type] = len(self.kinds)
        self.streams[payload_type] = ([], [])
        for name in columns_of(payload_type):  # a payload field: NaN in other kinds' rows
            self._lists[f"{self.kinds[payload_type]}.{name}"] = [math.nan] * self._filled
        digest = digest_of(payload_type) if self.perfect else None
        if digest is not None:  # from the kind's first message on, so it sees every one
            self.digests[payload_type] = digest(self.n_agents)

    def append(self, msg: Message) -> int:
        payload_type = type(msg.payload)
        if payload_type not in self.kinds:
            self.add_kind(payload_type)
        digest = self.digests.get(payload_type)
        if digest is not None:
            digest.add(msg)
        self.messages.append(msg)
        self.delivered_at.append(msg.delivered_at)
        index = self.base + len(self.messages) - 1
        same, indices = self.streams[payload_type]
        same.append(msg)
        indices.append(index)
        return index

    def column_list(self, name: str) -> list[Any]:
        """The column ``name`` as a list, one value per message in the log."""
        if name == "delivered_at":
            return self.delivered_at
        if self._filled < len(self.messages):
            self._fill()
        return self._lists[name]

    def _fill(self) -> None:
        """Append the messages not yet in the column lists to them."""
        new = self.messages[self._filled :]
        kinds = self.kinds
        self._lists["kind"] += [kinds[type(m.payload)] for m in new]
        self._lists["sender"] += [m.sender for m in new]
        self._lists["sent_at"] += [m.sent_at for m in new]
        for payload_type, kind in kinds.items():
            for name in columns_of(payload_type):
                self._lists[f"{kind}.{name}"] += [
                    getattr(m.payload, name) if type(m.payload) is payload_type else math.nan for m in new
                ]
        self._filled = len(self.messages)

    def array(self, name: str) -> NDArray[Any]:
        """The whole column ``name`` as an array (filled in from its list as the log grows)."""
        values = self.column_list(name)
        n = len(values)
        buf, filled = self._arrays.get(name, (None, 0))
        if buf is None or len(buf) < n:  # room for twice as many, so growing costs O(1) per message
            grown = np.empty(max(64, 2 * n), dtype=np.int64 if name in ("kind", "sender") else np.float64)
            if buf is not None:
                grown[:filled] = buf[:filled]
            buf = grown
        if filled < n:
            buf[filled:n] = values[filled:n]
            self._arrays[name] = (buf, n)
        return buf[:n]

    def trim(self, upto: int) -> None:
        """Drop messages before log index ``upto`` (everybody has read them)."""
        k = upto - self.base
        if k <= 0:
            return
        self.trims += 1
        self.messages = self.messages[k:]  # a new list: inboxes still holding the old one read on in it
        del self.delivered_at[:k]
        gone = min(k, self._filled)  # the lists may not hold every dropped message yet
        for values in self._lists.values():
            del values[:gone]
        self._filled -= gone
        self._arrays.clear()
        self.hidden = {i: h for i, h in self.hidden.items() if i >= upto}
        self.streams = {kind: _after(stream, upto) for kind, stream in self.streams.items()}
        self.base = upto


def _after(stream: _Stream, upto: int) -> _Stream:
    """A kind's messages from log index ``upto`` on, as new lists (inboxes may hold the old ones)."""
    same, indices = stream
    k = bisect.bisect_left(indices, upto)
    return same[k:], indices[k:]


class Inbox(ABC):
    """The messages one receiver reads at once, oldest first.

    Two forms stand behind this interface: a few messages are a list of them; many are rows of the
    bus's log, whose columns (:meth:`column`) they read as arrays. Either gives the same answers;
    nothing here changes what an inbox holds.

    Make one of given messages with :meth:`holding` (for a test, or messages kept from elsewhere).
    """

    __slots__ = ("_log",)

    def __init__(self, log: _Log) -> None:
        self._log = log

    @staticmethod
    def holding(messages: Sequence[Message]) -> Inbox:
        """An inbox of ``messages`` outside any bus (it offers no digest)."""
        log = _Log(0, perfect=False)
        for m in messages:
            if type(m.payload) not in log.kinds:
                log.add_kind(type(m.payload))
        return _Listed(log, list(messages))

    @abstractmethod
    def __len__(self) -> int: ...

    @property
    @abstractmethod
    def messages(self) -> list[Message]:
        """The messages themselves, oldest first."""

    @abstractmethod
    def _select(self, kind: type, keep: bool) -> Inbox:
        """The messages whose payload is (``keep``) or is not a ``kind``."""

    @abstractmethod
    def column(self, name: str, kind: type | None = None) -> NDArray[Any]:
        """One value per message: ``sender``, ``sent_at``, ``delivered_at``, or a payload field.

        A payload field needs its payload type as ``kind``; the inbox should hold only that kind
        (see :meth:`of`). Payload fields come as floats (read from the log's columns where the kind
        lists the field in ``columns``).
        """

    def may_hold(self, kind: type) -> bool:
        """Whether this inbox can hold a ``kind`` message at all (the bus has carried one)."""
        return kind in self._log.kinds

    def digest(self, kind: type) -> Any | None:
        """The log's summary of every ``kind`` message so far, when it stands for this inbox.

        Offered only when every broadcast reaches every other agent at its send time (no latency,
        range, loss or blackout), so that every receiver has heard every message of the kind but
        its own; what a reader may then assume is the payload contract in
        :mod:`patrol_sumo.comms.message`. ``None`` otherwise, or if ``kind`` names no ``digest``.
        """
        return self._log.digests.get(kind)

    def of(self, kind: type) -> Inbox:
        """Only the messages whose payload is a ``kind``."""
        return self._select(kind, True)

    def excluding(self, kind: type) -> Inbox:
        """The messages whose payload is not a ``kind``."""
        return self._select(kind, False)

    def split(self, kind: type) -> tuple[Inbox, Inbox]:
        """``(of(kind), excluding(kind))``."""
        return self._select(kind, True), self._select(kind, False)

    def _trivial(self, kind: type, keep: bool) -> Inbox | None:
        """:meth:`_select` where the log's kinds settle it without looking at a message."""
        kinds = self._log.kinds
        if kind not in kinds:
            return _Listed(self._log, []) if keep else self
        if len(kinds) == 1:  # every message is of this kind
            return self if keep else _Listed(self._log, [])
        return None


class _Span(NamedTuple):
    """Where an inbox's messages are in the log: indices ``lo:hi`` less ``skipped``.

    Attributes:
        lo: Log index of the first message of the range.
        hi: Log index past its last.
        skipped: The receiver's own messages in the range (log indices, ascending).
        streams: The log's streams of each kind when the inbox was read.
    """

    lo: int
    hi: int
    skipped: tuple[int, ...]
    streams: dict[type, _Stream]


class _Listed(Inbox):
    """An inbox that is a list of its messages.

    An inbox the bus read from a span of its log finds its messages of one kind in the log's
    stream of that kind (two bisections and a slice, less the receiver's own); another tests each
    of its messages. A part knows its kind, so asking it again costs nothing. The messages are
    never changed.
    """

    # `messages` a plain attribute (the inbox's own list, nothing else holds it): read on every
    # receipt, so without a property's call
    __slots__ = ("messages", "_kind", "_span")
    messages: list[Message]

    def __init__(
        self, log: _Log, messages: list[Message], kind: type | None = None, span: _Span | None = None
    ) -> None:  # one per read: kept lean
        self._log = log
        self.messages = messages
        self._kind = kind  # every message's payload is a `kind` (None: not known to be one kind)
        self._span = span  # where in the log the messages are (None: not known)

    def __len__(self) -> int:
        return len(self.messages)

    def of(self, kind: type) -> Inbox:  # noqa: D102 (the books' call, kept short)
        if self._kind is not None:
            return self if kind is self._kind else _Listed(self._log, [], kind)
        settled = self._trivial(kind, True)
        if settled is not None:  # the log has no such kind, or only it
            return settled
        span = self._span
        if span is None:
            return _Listed(self._log, [m for m in self.messages if type(m.payload) is kind], kind)
        stream = span.streams.get(kind)
        if stream is None:  # no such kind in the log when the inbox was read
            return _Listed(self._log, [], kind)
        same, indices = stream
        a = bisect.bisect_left(indices, span.lo)
        b = bisect.bisect_left(indices, span.hi, a)
        start, out = a, []
        for own in span.skipped:  # the receiver's own messages, a few: cut out where of this kind
            k = bisect.bisect_left(indices, own, start, b)
            if k < b and indices[k] == own:
                out += same[start:k]
                start = k + 1
        return _Listed(self._log, same[start:b] if not out else out + same[start:b], kind)

    def _select(self, kind: type, keep: bool) -> Inbox:
        if keep:
            return self.of(kind)
        if self._kind is not None:
            return _Listed(self._log, []) if kind is self._kind else self
        settled = self._trivial(kind, keep)
        if settled is not None:
            return settled
        return _Listed(self._log, [m for m in self.messages if type(m.payload) is not kind])

    def split(self, kind: type) -> tuple[Inbox, Inbox]:  # noqa: D102 (one pass over the list)
        if self._kind is not None or kind not in self._log.kinds or len(self._log.kinds) == 1:
            return super().split(kind)
        mine: list[Message] = []
        others: list[Message] = []
        for m in self.messages:
            (mine if type(m.payload) is kind else others).append(m)
        return _Listed(self._log, mine, kind), _Listed(self._log, others)

    def column(self, name: str, kind: type | None = None) -> NDArray[Any]:  # noqa: D102
        if kind is None:
            return np.array([getattr(m, name) for m in self.messages])
        return np.array([getattr(m.payload, name) for m in self.messages], dtype=float)


class _Rows(Inbox):
    """An inbox that is rows ``lo:hi`` of the log as it was when the inbox was made.

    Either every row but the receiver's own (``rows`` is ``None``: found when first needed, as a
    receiver reading a digest never needs them), or the given ``rows``. The inbox keeps the
    log's list of messages of that time, so it reads on after the log is trimmed (from that list,
    not from the log's columns, whose positions have moved).
    """

    __slots__ = ("_held", "_trims", "_lo", "_hi", "_receiver", "_count", "_rows")

    def __init__(
        self,
        log: _Log,
        lo: int,
        hi: int,
        count: int,
        receiver: int,
        rows: NDArray[np.int64] | None = None,
        held: tuple[list[Message], int] | None = None,
    ) -> None:
        super().__init__(log)
        self._held, self._trims = held if held is not None else (log.messages, log.trims)
        self._lo, self._hi, self._receiver, self._count, self._rows = lo, hi, receiver, count, rows

    def _current(self) -> bool:
        """Whether the log's columns still have this inbox's rows where it names them."""
        return self._trims == self._log.trims

    def rows(self) -> NDArray[np.int64]:
        """The positions of the messages in the log as it was when the inbox was made."""
        if self._rows is None:  # a cache: the same rows whenever worked out
            lo, hi, me = self._lo, self._hi, self._receiver
            if self._current():
                self._rows = lo + np.flatnonzero(self._log.array("sender")[lo:hi] != me)
            else:
                held = self._held
                self._rows = np.array([i for i in range(lo, hi) if held[i].sender != me], dtype=np.int64)
        return self._rows

    def __len__(self) -> int:
        return self._count

    @property
    def messages(self) -> list[Message]:  # noqa: D102
        held = self._held
        return [held[i] for i in self.rows().tolist()]

    def _select(self, kind: type, keep: bool) -> Inbox:
        settled = self._trivial(kind, keep)
        if settled is not None:
            return settled
        if not self._current():
            return _Listed(self._log, [m for m in self.messages if (type(m.payload) is kind) == keep])
        log, rows = self._log, self.rows()
        chosen = rows[(log.array("kind")[rows] == log.kinds[kind]) == keep]
        held = (self._held, self._trims)
        return _Rows(log, self._lo, self._hi, len(chosen), self._receiver, chosen, held)

    def column(self, name: str, kind: type | None = None) -> NDArray[Any]:  # noqa: D102
        if not self._current() or (kind is not None and name not in columns_of(kind)):
            return _Listed(self._log, self.messages).column(name, kind)
        log = self._log
        key = name if kind is None else f"{log.kinds[kind]}.{name}"
        return log.array(key)[self.rows()]


class CommsBus:
    """Broadcast with a latency, a range and a loss probability.

    A message broadcast at ``t`` reaches every other agent within ``range_m`` metres of the sender
    (vehicle positions at the send time) at ``t + latency``; range 0 means nobody hears anybody.
    With probability ``loss`` a broadcast is lost for all receivers together: one draw per
    broadcast from ``rng``. An agent reads its
    inbox when it next decides, in send order (senders in ascending id within a time).

    Args:
        n_agents: Team size.
        latency: Delivery delay (s), at least 0.
        range_m: Largest sender-receiver distance (m); ``None`` is unlimited.
        loss: Probability in [0, 1] that a broadcast is lost.
        rng: Generator for the loss draws (needed when ``loss > 0``).
        positions: Where the agents are (needed when ``range_m`` is set).
        blackouts: ``(start, end, agent)`` windows in which ``agent`` (``None``: everybody) sends
            and hears nothing; a message sent in a window is not delivered to or from that agent.
    """

    def __init__(
        self,
        n_agents: int,
        latency: float = 0.0,
        *,
        range_m: float | None = None,
        loss: float = 0.0,
        rng: np.random.Generator | None = None,
        positions: PositionsFn | None = None,
        blackouts: Sequence[tuple[float, float, int | None]] = (),
    ) -> None:
        if latency < 0:
            raise ValueError("latency must be >= 0")
        if range_m is not None and not range_m >= 0:
            raise ValueError("range must be >= 0 or None")
        if not 0.0 <= loss <= 1.0:
            raise ValueError("loss must be a probability in [0, 1]")
        if loss > 0 and rng is None:
            raise ValueError("a loss probability needs a seeded generator")
        if range_m is not None and math.isfinite(range_m) and positions is None:
            raise ValueError("a finite range needs the agents' positions")
        self.n_agents = n_agents
        self.latency = latency
        self.range_m = None if range_m is None or math.isinf(range_m) else range_m
        self.loss = loss
        self._rng = rng
        self._positions = positions
        # every broadcast reaches every other agent, and (perfect) at its send time
        self._blackouts = tuple(blackouts)
        self._open = loss == 0 and self.range_m is None and not self._blackouts
        self._log = _Log(n_agents, perfect=self._open and latency == 0)
        self._cursor = [0] * n_agents  # per receiver: log index of its next message
        # per agent: log indices of its own messages at or after its cursor (skipped when it reads)
        self._own: list[deque[int]] = [deque() for _ in range(n_agents)]
        self._last_sent = -math.inf
        self._trim_at = 4096  # trim the log when it grows past this many messages
        self.sent = 0  #: broadcasts
        self.lost = 0  #: broadcasts dropped by the loss draw
        self.out_of_range = 0  #: receiver copies not delivered because of the range
        self.delivered = 0  #: receiver copies read
        self.blacked_out = 0  #: receiver copies not delivered because of a blackout

    def broadcast(self, sender: int, t: float, payload: Any) -> None:
        """Send ``payload`` from ``sender`` at time ``t`` to the other agents that can hear it."""
        if t < self._last_sent:
            raise ValueError(f"broadcast at t = {t:g} after one at t = {self._last_sent:g}")
        self._last_sent = t
        self.sent += 1
        if self._open:  # every broadcast reaches every other agent (after the latency)
            self._own[sender].append(
                self._log.append(Message(sender, t, payload, delivered_at=t + self.latency))
            )
            return
        if self.loss > 0 and self._rng is not None and self._rng.random() < self.loss:
            self.lost += 1
            return
        hears = self._in_range(sender)
        dark = self._dark(t) if self._blackouts else None
        if hears is None and dark is None:
            self._own[sender].append(
                self._log.append(Message(sender, t, payload, delivered_at=t + self.latency))
            )
            return
        deaf = np.zeros(self.n_agents, dtype=bool)
        if dark is not None:
            blacked = np.full(self.n_agents, sender in dark)  # a dark sender reaches nobody
            blacked[list(dark)] = True
            blacked[sender] = False
            self.blacked_out += int(blacked.sum())
            deaf |= blacked
        if hears is not None:
            unheard = ~hears & ~deaf
            unheard[sender] = False
            self.out_of_range += int(unheard.sum())
            deaf |= unheard
        if int(deaf.sum()) == self.n_agents - 1:  # nobody hears it
            return
        index = self._log.append(Message(sender, t, payload, delivered_at=t + self.latency))
        self._own[sender].append(index)
        if deaf.any():
            self._log.hidden[index] = deaf

    def _dark(self, t: float) -> set[int] | None:
        """Who is blacked out at ``t`` (every agent for a team-wide blackout), or ``None``."""
        out: set[int] = set()
        for start, end, agent in self._blackouts:
            if start <= t < end:
                out |= set(range(self.n_agents)) if agent is None else {agent}
        return out or None

    def _in_range(self, sender: int) -> NDArray[np.bool_] | None:
        if self.range_m is None or self._positions is None:
            return None
        pos = self._positions()
        if self.range_m == 0:  # range 0: nobody hears anybody, even a vehicle on the same spot
            return np.zeros(len(pos), dtype=bool)
        dist = np.hypot(*(pos - pos[sender]).T)
        return np.asarray(dist <= self.range_m)

    def collect(self, receiver: int, t: float) -> Inbox:
        """The messages for ``receiver`` delivered by time ``t``, oldest first; they count as read."""
        log = self._log
        if len(log.messages) > self._trim_at:
            self._trim()
        lo = self._cursor[receiver] - log.base
        hi = bisect.bisect_right(log.delivered_at, t + 1e-9, lo)
        self._cursor[receiver] = log.base + max(hi, lo)
        own = self._own[receiver]
        while own and own[0] < log.base + lo:  # read (or dropped) before: not in this inbox
            own.popleft()
        if 0 < hi - lo <= FILTER_IN_PYTHON_UP_TO and not log.hidden:  # the common read, inline
            messages, skipped = self._without_own(lo, hi, own)
            self.delivered += len(messages)
            base = log.base
            return _Listed(log, messages, None, _Span(base + lo, base + hi, skipped, log.streams))
        inbox = self._inbox(receiver, lo, hi, own)
        self.delivered += len(inbox)
        return inbox

    def _inbox(self, receiver: int, lo: int, hi: int, own: deque[int]) -> Inbox:
        """The log's messages ``lo:hi`` that ``receiver`` hears (not its own, not hidden from it)."""
        log = self._log
        if hi <= lo:
            return _Listed(log, [])
        if hi - lo <= FILTER_IN_PYTHON_UP_TO:  # (collect reads a small span without hidden inline)
            base, hidden = log.base, log.hidden
            return _Listed(
                log,
                [
                    m
                    for i, m in zip(range(lo, hi), log.messages[lo:hi], strict=True)
                    if m.sender != receiver and ((h := hidden.get(base + i)) is None or not h[receiver])
                ],
            )
        if not log.hidden:  # the range less the receiver's own: counted now, the rows found if read
            mine = 0
            for index in own:
                if index >= log.base + hi:
                    break
                mine += 1
            return _Rows(log, lo, hi, hi - lo - mine, receiver)
        keep = log.array("sender")[lo:hi] != receiver
        base = log.base
        for index, deaf in log.hidden.items():
            if lo <= index - base < hi and deaf[receiver]:
                keep[index - base - lo] = False
        rows = lo + np.flatnonzero(keep)
        return _Rows(log, lo, hi, len(rows), receiver, rows)

    def _without_own(self, lo: int, hi: int, own: deque[int]) -> tuple[list[Message], tuple[int, ...]]:
        """The log's messages ``lo:hi`` but those at the (log) indices in ``own``, and those indices.

        The indices are taken off ``own``. A receiver's own messages are a few of the range (its
        last decision's), so the range is a few slices joined, not a test of every message's sender.
        """
        log = self._log
        messages, base = log.messages, log.base
        if not own or own[0] >= base + hi:
            return messages[lo:hi], ()
        out: list[Message] = []
        skipped: list[int] = []
        start = lo
        while own and own[0] < base + hi:
            index = own.popleft()
            skipped.append(index)
            out += messages[start : index - base]
            start = index - base + 1
        out += messages[start:hi]
        return out, tuple(skipped)

    def _trim(self) -> None:
        """Drop the log's messages every receiver has read (those nobody reads are kept)."""
        self._log.trim(min(self._cursor))
        self._trim_at = max(4096, 2 * len(self._log.messages))
