"""What travels on the comms bus: a typed payload with its sender and times."""

from __future__ import annotations

from typing import Any, NamedTuple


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
    payload: Any
    delivered_at: float = 0.0
