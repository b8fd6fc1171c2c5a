"""Where a result came from: package, SUMO and Python versions and the git commit."""

from __future__ import annotations

import platform
import subprocess
import sys
from functools import lru_cache
from pathlib import Path
from typing import Any

import patrol_sumo
from patrol_sumo.sumo_env import sumo_version


@lru_cache(maxsize=1)
def git_commit() -> str | None:
    """The git commit of the patrol-sumo source tree, if it is a checkout."""
    here = Path(__file__).resolve().parent
    try:
        proc = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=5, check=False
        )
    except (OSError, subprocess.TimeoutExpired):
        return None
    return proc.stdout.strip() or None if proc.returncode == 0 else None


def environment_manifest() -> dict[str, Any]:
    """Versions and provenance common to every run."""
    return {
        "package": "patrol-sumo",
        "package_version": patrol_sumo.__version__,
        "sumo_version": sumo_version(),
        "python_version": sys.version.split()[0],
        "platform": platform.platform(),
        "git_commit": git_commit(),
    }
