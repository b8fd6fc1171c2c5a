"""Communication between agents: :class:`Message` and the :class:`CommsBus` (latency, range, loss).

Strategies and beliefs define the payloads; this package only carries them, so it imports neither.
What a payload kind may declare for the bus is in :mod:`patrol_sumo.comms.message`.
"""

from patrol_sumo.comms.bus import CommsBus, Inbox, PositionsFn
from patrol_sumo.comms.message import Digest, Message, Payload, columns_of, digest_of

__all__ = ["CommsBus", "Digest", "Inbox", "Message", "Payload", "PositionsFn", "columns_of", "digest_of"]
