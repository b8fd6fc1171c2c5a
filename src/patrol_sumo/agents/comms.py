"""The message bus between agents: broadcast to all others, delivered after a latency."""

from __future__ import annotations

from collections import deque
from typing import Any

from patrol_sumo.strategies.base import Message


class CommsBus:
    """All-to-all broadcast with a fixed latency.

    A message broadcast at ``t`` reaches every other agent at ``t + latency``; an agent reads its
    inbox when it next decides, in send order (senders in ascending id within a time).

    Args:
        n_agents: Team size.
        latency: Delivery delay (s), at least 0.
    """

    def __init__(self, n_agents: int, latency: float = 0.0) -> None:
        if latency < 0:
            raise ValueError("latency must be >= 0")
        self.latency = latency
        self._inboxes: list[deque[Message]] = [deque() for _ in range(n_agents)]
        self.sent = 0
        self.delivered = 0

    def broadcast(self, sender: int, t: float, payload: Any) -> None:
        """Send ``payload`` from ``sender`` at time ``t`` to every other agent."""
        msg = Message(sender, t, payload, delivered_at=t + self.latency)
        self.sent += 1
        for receiver, inbox in enumerate(self._inboxes):
            if receiver != sender:
                inbox.append(msg)

    def receive(self, receiver: int, t: float) -> list[Message]:
        """Messages for ``receiver`` delivered by time ``t``, oldest first, removed from its inbox."""
        inbox = self._inboxes[receiver]
        out = []
        while inbox and inbox[0].delivered_at <= t + 1e-9:
            out.append(inbox.popleft())
        self.delivered += len(out)
        return out
