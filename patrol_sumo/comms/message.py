"""What travels on the comms bus: a payload with its sender and times; what a payload may declare.

A payload is any object; its class (the message's *kind*) may declare two class variables that
the bus reads (:func:`columns_of`, :func:`digest_of`), both optional:

- ``columns``: names of numeric fields that the bus keeps as one log column each, so that a large
  inbox reads them as arrays (:meth:`Inbox.column <patrol_sumo.comms.Inbox.column>`).
- ``digest``: a class taking the team size whose instances follow every message of the kind as it
  is sent (:class:`Digest`). The bus keeps one per run only where every broadcast reaches every
  other agent at its send time (no latency, range, loss or blackout), and an inbox offers it then
  (:meth:`Inbox.digest <patrol_sumo.comms.Inbox.digest>`).

What a consumer of a digest may assume: it has folded in every message of the kind sent so far,
the receiver's own ones and the ones it read before included, in send order. So a receiver may read
it instead of the messages only for state in which those change nothing: a maximum of times (a
receiver's own visits are in its estimate already, and earlier merges only raised it), or each
other sender's last value. A value the receiver computes differently from its sender may round
differently (``t - (t - v)`` need not be ``v``): a reader leaves its own contribution out rather
than trust it to be a no-op (``TableDigest.others``). ``tests/test_digests.py`` holds every digest
to this contract.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple, Protocol


class Message(NamedTuple):
    """A message on the comms bus (immutable: one object is shared by all its receivers).

    A named tuple rather than a frozen dataclass: a run makes hundreds of thousands of them, and a
    tuple is made in half the time.

    Attributes:
        sender: Sending agent's index.
        sent_at: Send time (s).
        payload: The typed content (a frozen dataclass defined by the strategy or belief).
        delivered_at: Delivery time at the receiver (s).
    """

    sender: int
    sent_at: float
    payload: Any  # a Payload: receivers read its fields by its kind, so typed as any
    delivered_at: float = 0.0


class Digest(Protocol):
    """A running summary of every message of one payload kind (named by the kind's ``digest``).

    Made with the team size when the kind's first message is logged; :meth:`add` then sees every
    message of the kind in send order, including those later dropped from the log.
    """

    def add(self, message: Message) -> None:
        """Fold one message into the summary."""


class Payload(Protocol):
    """What a message carries: any object, usually a frozen dataclass of the sender's own.

    Its class may declare, both optional (read with :func:`columns_of` and :func:`digest_of`)::

        columns: ClassVar[tuple[str, ...]] = ("vertex", "next")  # numeric fields, as log columns
        digest: ClassVar[type[Digest]] = ArriveDigest  # a running summary of every such message

    A consumer may assume what this module's docstring says of a digest, and nothing else: a
    payload without them is carried and delivered the same way.
    """


def columns_of(kind: type) -> tuple[str, ...]:
    """The numeric payload fields ``kind`` declares for log columns (``columns``; none by default)."""
    columns: tuple[str, ...] = getattr(kind, "columns", ())
    return columns


def digest_of(kind: type) -> Callable[[int], Digest] | None:
    """The digest class ``kind`` declares (``digest``), or ``None``."""
    digest: Callable[[int], Digest] | None = getattr(kind, "digest", None)
    return digest
