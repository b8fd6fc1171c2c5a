"""Where SUMO lives: binaries from the ``eclipse-sumo`` wheel, no ``SUMO_HOME`` needed."""

from __future__ import annotations

import os
import shutil
from functools import lru_cache
from pathlib import Path

from patrol_sumo.errors import PatrolSumoError


@lru_cache(maxsize=1)
def sumo_home() -> Path:
    """The SUMO installation directory.

    The ``eclipse-sumo`` wheel is preferred; ``SUMO_HOME`` is the fallback for a system install.

    Raises:
        PatrolSumoError: If neither is available.
    """
    try:
        import sumo  # the eclipse-sumo wheel

        return Path(sumo.SUMO_HOME)
    except ImportError:
        env = os.environ.get("SUMO_HOME")
        if env:
            return Path(env)
    raise PatrolSumoError("SUMO not found: install the eclipse-sumo wheel (pip install eclipse-sumo)")


def sumo_binary(name: str) -> Path:
    """Path of a SUMO executable (``sumo``, ``sumo-gui``, ``netconvert``, …).

    Raises:
        PatrolSumoError: If the binary is missing.
    """
    path = sumo_home() / "bin" / name
    if path.exists():
        return path
    found = shutil.which(name)
    if found:
        return Path(found)
    raise PatrolSumoError(f"SUMO binary {name!r} not found under {sumo_home() / 'bin'}")


@lru_cache(maxsize=1)
def sumo_version() -> str:
    """The SUMO version string, e.g. ``"1.28.0"``."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("eclipse-sumo")
    except PackageNotFoundError:  # a system SUMO: ask its binary
        import subprocess

        try:
            out = subprocess.run(
                [str(sumo_binary("sumo")), "--version"], capture_output=True, text=True, check=False
            )
        except (OSError, PatrolSumoError):
            return "unknown"
        first = out.stdout.splitlines()[0] if out.stdout else ""
        return first.rsplit(" ", 1)[-1] if first else "unknown"
