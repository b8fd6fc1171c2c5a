"""Fixtures: real SUMO runs on small scenarios, and the data files shipped in the repository."""

from __future__ import annotations

import os
import subprocess
import textwrap
from pathlib import Path

import pytest

from patrol_sumo.sumo_env import sumo_binary

REPO = Path(__file__).resolve().parent.parent
# patrolling_sim maps as shipped (tools/data/build_data.py makes them; DATA.md says where from)
GRID_MAP = REPO / "tests" / "data" / "maps" / "grid.graph"
DIAG_MAP = REPO / "scenarios" / "synthetic" / "paper-constructed" / "diag" / "DIAG_floor1.graph"


@pytest.fixture(scope="session", autouse=True)
def _net_cache(tmp_path_factory: pytest.TempPathFactory) -> None:
    # Built SUMO networks go to a per-session cache, never the user's ~/.cache.
    os.environ["PATROL_SUMO_CACHE"] = str(tmp_path_factory.mktemp("net-cache"))


def write_scenario(folder: Path, body: str) -> Path:
    """Write ``scenario.toml`` into ``folder`` and return the folder."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "scenario.toml").write_text(textwrap.dedent(body), encoding="utf-8")
    return folder


def sweep_in_the_graph_world(study: Path, out: Path) -> Path:
    """Run the sweep of ``study`` in the graph world on one worker into ``out``; its results folder."""
    from patrol_sumo.cli.main import main
    from patrol_sumo.sweep import load_sweep

    args = ["sweep", str(study), "--backend", "graph", "--jobs", "1", "--no-progress", "--output", str(out)]
    assert main(args) == 0
    return out / f"{load_sweep(study).name}-graph"


# points a few metres off distinct roads of a 4x4 grid with 150 m blocks
POIS = "id,name,x,y\n0,A,75,3\n1,B,303,225\n2,C,225,153\n3,D,3,375\n4,E,375,447\n"


@pytest.fixture(scope="session")
def city(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("city")
    subprocess.run(
        [
            str(sumo_binary("netgenerate")),
            "--grid",
            "--grid.number",
            "4",
            "--grid.length",
            "150",
            "--default.lanenumber",
            "1",
            "--default.speed",
            "13.89",
            "--no-turnarounds.geometry",
            "false",
            "-o",
            str(folder / "city.net.xml"),
        ],
        check=True,
        capture_output=True,
    )
    (folder / "pois.csv").write_text(POIS)
    return write_scenario(
        folder,
        """
        [scenario]
        duration = 1800.0
        [graph]
        source = "sumo_net"
        net = "city.net.xml"
        pois = "pois.csv"
        edges = "delaunay"
        [team]
        size = 2
        starts = [0, 3]
        [strategy]
        name = "cr"
        """,
    )
