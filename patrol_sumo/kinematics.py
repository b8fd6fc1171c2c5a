"""Stop-to-stop kinematics of a patrol vehicle: the one place the ramp formula lives.

A vehicle that starts from rest, cruises at ``speed`` and brakes to rest spends ``speed / (2 a)``
more than the cruise time accelerating and ``speed / (2 b)`` more braking (a trapezoidal speed
profile); an edge too short to reach ``speed`` gives a triangular profile instead.
"""

from __future__ import annotations

from typing import TypeVar

import numpy as np
from numpy.typing import NDArray

F = TypeVar("F", float, NDArray[np.float64])


def ramp_time(speed: F, accel: float, decel: float) -> F:
    """Time a stop-to-stop trip at cruise ``speed`` takes beyond its cruise time (s)."""
    return speed * (1 / (2 * accel) + 1 / (2 * decel))


def rest_to_rest(
    distance: NDArray[np.float64], speed: NDArray[np.float64], accel: float, decel: float
) -> NDArray[np.float64]:
    """Kinematic time to cover ``distance`` from rest to rest at cruise ``speed`` (trapezoid or triangle)."""
    ramp = speed * speed / (2 * accel) + speed * speed / (2 * decel)  # distance spent on the ramps
    trapezoid = distance / speed + ramp_time(speed, accel, decel)
    peak = np.sqrt(2 * distance * accel * decel / (accel + decel))
    return np.asarray(np.where(distance >= ramp, trapezoid, peak / accel + peak / decel))
