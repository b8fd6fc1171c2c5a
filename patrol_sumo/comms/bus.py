"""The message bus between agents: broadcast to the others in range, delivered after a latency."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.comms.message import Message

#: Where every agent is now, ``(n_agents, 2)`` in metres.
PositionsFn = Callable[[], NDArray[np.float64]]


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
        self.latency = latency
        self.range_m = None if range_m is None or math.isinf(range_m) else range_m
        self.loss = loss
        self._rng = rng
        self._positions = positions
        self._inboxes: list[deque[Message]] = [deque() for _ in range(n_agents)]
        self.sent = 0  #: broadcasts
        self.lost = 0  #: broadcasts dropped by the loss draw
        self.out_of_range = 0  #: receiver copies not delivered because of the range
        self.delivered = 0  #: receiver copies read
        self.blacked_out = 0  #: receiver copies not delivered because of a blackout
        self._blackouts = tuple(blackouts)

    def broadcast(self, sender: int, t: float, payload: Any) -> None:
        """Send ``payload`` from ``sender`` at time ``t`` to the other agents that can hear it."""
        self.sent += 1
        if self.loss > 0 and self._rng is not None and self._rng.random() < self.loss:
            self.lost += 1
            return
        msg = Message(sender, t, payload, delivered_at=t + self.latency)
        hears = self._in_range(sender)
        dark = self._dark(t) if self._blackouts else None
        for receiver, inbox in enumerate(self._inboxes):
            if receiver == sender:
                continue
            if dark is not None and (sender in dark or receiver in dark):
                self.blacked_out += 1
            elif hears is None or hears[receiver]:
                inbox.append(msg)
            else:
                self.out_of_range += 1

    def _dark(self, t: float) -> set[int] | None:
        """Who is blacked out at ``t`` (every agent for a team-wide blackout), or ``None``."""
        out: set[int] = set()
        for start, end, agent in self._blackouts:
            if start <= t < end:
                out |= set(range(len(self._inboxes))) if agent is None else {agent}
        return out or None

    def _in_range(self, sender: int) -> NDArray[np.bool_] | None:
        if self.range_m is None or self._positions is None:
            return None
        pos = self._positions()
        if self.range_m == 0:  # range 0: nobody hears anybody, even a vehicle on the same spot
            return np.zeros(len(pos), dtype=bool)
        dist = np.hypot(*(pos - pos[sender]).T)
        return np.asarray(dist <= self.range_m)

    def receive(self, receiver: int, t: float) -> list[Message]:
        """Messages for ``receiver`` delivered by time ``t``, oldest first, removed from its inbox."""
        inbox = self._inboxes[receiver]
        out = []
        while inbox and inbox[0].delivered_at <= t + 1e-9:
            out.append(inbox.popleft())
        self.delivered += len(out)
        return out
