"""Communication between agents: :class:`Message` and the :class:`CommsBus` (latency, range, loss).

Strategies and beliefs define the payloads; this package only carries them, so it imports neither.
"""

from patrol_sumo.comms.bus import CommsBus, Inbox, PositionsFn
from patrol_sumo.comms.message import Message

__all__ = ["CommsBus", "Inbox", "Message", "PositionsFn"]
