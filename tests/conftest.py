"""Shared fixtures: real SUMO runs on small scenarios, and the ../shared data when it is there."""

from __future__ import annotations

import os
import textwrap
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
SHARED = Path(os.environ.get("PATROL_SUMO_SHARED", REPO.parent / "shared"))


@pytest.fixture(scope="session", autouse=True)
def _net_cache(tmp_path_factory: pytest.TempPathFactory) -> None:
    # Built SUMO networks go to a per-session cache, never the user's ~/.cache.
    os.environ["PATROL_SUMO_CACHE"] = str(tmp_path_factory.mktemp("net-cache"))


@pytest.fixture(scope="session")
def shared_maps() -> Path:
    maps = SHARED / "maps"
    if not (maps / "grid.graph").exists():
        pytest.skip(
            f"patrolling_sim maps not found at {maps} (the shared data folder sits beside the repo in CI)"
        )
    return maps


def write_scenario(folder: Path, body: str) -> Path:
    """Write ``scenario.toml`` into ``folder`` and return the folder."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "scenario.toml").write_text(textwrap.dedent(body), encoding="utf-8")
    return folder
