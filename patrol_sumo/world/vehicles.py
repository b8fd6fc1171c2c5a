"""Vehicle types for patrol vehicles: an indoor robot and a road car."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np

from patrol_sumo.kinematics import rest_to_rest

# sigma = 0 and speed deviation = 0 make trips deterministic (sumo-notes §2).
_PRESETS: dict[str, dict[str, float]] = {
    "robot": {"max_speed": 1.0, "accel": 1.0, "decel": 1.0, "length": 0.5, "min_gap": 0.2, "width": 0.5},
    "car": {"max_speed": 13.89, "accel": 2.6, "decel": 4.5, "length": 5.0, "min_gap": 2.5, "width": 1.8},
}


@dataclass(frozen=True)
class VehicleSpec:
    """Dynamics of a patrol vehicle.

    Attributes:
        kind: ``"robot"`` (indoor, 1 m/s) or ``"car"`` (road networks).
        max_speed: Maximum speed (m/s).
        accel: Acceleration (m/s²).
        decel: Comfortable deceleration (m/s²).
        length: Length (m).
        min_gap: Gap kept to the vehicle ahead when stopped (m).
        width: Width (m).
        dwell: Time spent at each vertex before leaving (s).
        vclass: SUMO vehicle class: which lanes the vehicle may use (stops, routes, insertion).
        routing: ``"fixed"``: each patrol edge is driven along its free-flow route; ``"fastest"``:
            each trip is routed when it starts on SUMO's current travel times (as SUMO's rerouting
            device does for navigation-equipped cars).
    """

    kind: str
    max_speed: float
    accel: float
    decel: float
    length: float
    min_gap: float
    width: float
    dwell: float = 0.0
    vclass: str = "passenger"
    routing: Literal["fixed", "fastest"] = "fixed"

    @classmethod
    def preset(cls, kind: str, **overrides: Any) -> VehicleSpec:
        """The preset for ``kind`` with some fields overridden.

        Raises:
            KeyError: If ``kind`` is not a preset.
        """
        p = _PRESETS[kind]
        spec = cls(kind, p["max_speed"], p["accel"], p["decel"], p["length"], p["min_gap"], p["width"])
        return replace(spec, **overrides)

    @staticmethod
    def kinds() -> list[str]:
        """Names of the presets."""
        return sorted(_PRESETS)

    @staticmethod
    def preset_fields() -> tuple[str, ...]:
        """Fields a scenario may override."""
        return ("max_speed", "accel", "decel", "length", "min_gap", "width", "dwell")

    def rest_to_rest_time(self, distance: float) -> float:
        """Kinematic time to cover ``distance`` from rest to rest (trapezoidal speed profile)."""
        d, v = np.array([distance], dtype=float), np.array([self.max_speed])
        return float(rest_to_rest(d, v, self.accel, self.decel)[0])
