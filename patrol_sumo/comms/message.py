"""What travels on the comms bus: a typed payload with its sender and times."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Message:
    """A message on the comms bus.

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
