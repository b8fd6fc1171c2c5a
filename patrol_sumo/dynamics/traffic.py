"""Background traffic: randomTrips-style demand generated with SUMO's own tool, cached by content."""

from __future__ import annotations

import hashlib
import logging
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from patrol_sumo.errors import SimulationError
from patrol_sumo.graph.sumo_net import default_cache_dir
from patrol_sumo.sumo_env import sumo_home, sumo_version

log = logging.getLogger("patrol_sumo.dynamics.traffic")


def random_trips(
    net: Path,
    *,
    begin: float,
    end: float,
    period: float,
    seed: int,
    fringe_factor: float = 1.0,
    min_distance: float = 0.0,
    vclass: str = "passenger",
    cache_dir: Path | None = None,
) -> Path:
    """A trips file of random background vehicles on ``net`` (SUMO routes them at departure).

    Args:
        net: The SUMO network.
        begin: First departure (s).
        end: Last departure (s).
        period: Mean time between departures (s); smaller is heavier traffic.
        seed: randomTrips' seed.
        fringe_factor: Weight of edges at the network's fringe as trip ends.
        min_distance: Shortest straight-line trip (m).
        vclass: Vehicle class of the background vehicles.
        cache_dir: Cache root (``default_cache_dir()`` if omitted).

    Returns:
        The cached trips file.

    Raises:
        SimulationError: If randomTrips fails.
    """
    args = [
        "-b",
        f"{begin:g}",
        "-e",
        f"{end:g}",
        "-p",
        f"{period:g}",
        "--seed",
        str(seed),
        "--fringe-factor",
        f"{fringe_factor:g}",
        "--min-distance",
        f"{min_distance:g}",
        "--vehicle-class",
        vclass,
        "--prefix",
        "bg",
        "--trip-attributes",
        'departLane="best" departSpeed="max"',
    ]
    key = hashlib.sha256("\0".join([net.read_text(encoding="utf-8"), *args, sumo_version()]).encode())
    root = (cache_dir or default_cache_dir()) / "traffic"
    final = root / key.hexdigest()[:20] / "background.trips.xml"
    if final.exists():
        return final
    root.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".trips.", dir=root))
    try:
        tool = sumo_home() / "tools" / "randomTrips.py"
        cmd = [sys.executable, str(tool), "-n", str(net), "-o", str(tmp / "background.trips.xml"), *args]
        log.info("generating background traffic (period %.3g s) on %s", period, net.name)
        env = os.environ | {"SUMO_HOME": str(sumo_home())}
        # randomTrips also writes routes.rou.xml into its working directory: keep it in the temp folder
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False, env=env, cwd=tmp)
        if proc.returncode != 0:
            detail = (proc.stderr or proc.stdout).strip().splitlines()
            raise SimulationError(f"randomTrips failed: {detail[-1] if detail else proc.returncode}")
        final.parent.mkdir(parents=True, exist_ok=True)
        os.replace(tmp / "background.trips.xml", final)
        return final
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
