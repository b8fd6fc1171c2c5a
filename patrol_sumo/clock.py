"""Times of day: SUMO's clock is seconds since midnight; a run's own times are seconds since its begin."""

from __future__ import annotations

import math
import re

DAY = 86400.0
_CLOCK = re.compile(r"^(\d{1,3}):([0-5]\d)(?::([0-5]\d(?:\.\d+)?))?$")


def parse_clock(value: object) -> float | None:
    """Seconds since midnight from SUMO seconds (a number >= 0) or ``"HH:MM"`` / ``"HH:MM:SS"``.

    Hours may pass 24 (SUMO's clock does: ``"25:30"`` is 01:30 the next day). ``None`` if ``value``
    is neither.
    """
    if isinstance(value, bool):
        return None
    if isinstance(value, int | float):
        return float(value) if math.isfinite(value) and value >= 0 else None
    if isinstance(value, str):
        m = _CLOCK.match(value.strip())
        if m:
            return int(m.group(1)) * 3600.0 + int(m.group(2)) * 60.0 + float(m.group(3) or 0.0)
    return None


def format_clock(seconds: float) -> str:
    """``"07:00:00"`` for 25200 s (hours beyond 24 as SUMO counts them: ``"25:00:00"``)."""
    s = round(seconds)
    return f"{s // 3600:02d}:{s % 3600 // 60:02d}:{s % 60:02d}"
