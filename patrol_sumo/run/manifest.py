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


#: The numeric libraries whose versions can move a result's last bits (and so a chaotic run's path).
NUMERIC_LIBRARIES = ("numpy", "scipy", "pandas", "pyarrow", "torch")


@lru_cache(maxsize=1)
def _libraries() -> dict[str, str | None]:
    from importlib.metadata import PackageNotFoundError, version

    found: dict[str, str | None] = {}
    for name in NUMERIC_LIBRARIES:
        try:
            found[name] = version(name)
        except PackageNotFoundError:
            found[name] = None
    return found


@lru_cache(maxsize=1)
def _cpu() -> str:
    """The processor's model name (numpy's vector code, and so a result's last bits, can depend on it)."""
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("model name"):
                return line.partition(":")[2].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def environment_manifest() -> dict[str, Any]:
    """Versions and provenance common to every run."""
    return {
        "package": "patrol-sumo",
        "package_version": patrol_sumo.__version__,
        "sumo_version": sumo_version(),
        "python_version": sys.version.split()[0],
        "platform": platform.platform(),
        "cpu": _cpu(),
        "libraries": _libraries(),
        "git_commit": git_commit(),
    }
