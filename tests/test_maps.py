"""plot-map: idleness at a time and over a run, agent positions, and the PNG, headless."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import REPO
from patrol_sumo.cli.main import main
from patrol_sumo.report.maps import agent_positions, idleness_at, idleness_over_run, load_run_map
from patrol_sumo.run import run_scenario, write_run
from patrol_sumo.scenario import load_scenario

VISITS = pd.DataFrame(
    {
        "time": [0.0, 0.0, 10.0, 30.0, 40.0],
        "agent": [0, 1, 0, 0, 1],
        "vertex": [0, 2, 1, 2, 1],
        "from_vertex": [0, 2, 0, 1, 2],
    }  # fmt: skip
)
POSITIONS = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])


def test_idleness_at_a_time_and_over_the_run() -> None:
    assert idleness_at(VISITS, 3, 35.0) == pytest.approx([35.0, 25.0, 5.0])
    mean, worst = idleness_over_run(VISITS, 3, 50.0)
    # vertex 1 visited at 10 and 40: gaps 10, 30, 10 -> mean (100 + 900 + 100) / (2 * 50) = 11
    assert mean[1] == pytest.approx(11.0) and worst[1] == 30.0
    assert mean[0] == pytest.approx(25.0) and worst[0] == 50.0  # never again after t = 0


def test_agents_are_placed_along_their_trip() -> None:
    at = agent_positions(VISITS, POSITIONS, 20.0)
    assert at[0] == pytest.approx([10.0, 5.0])  # half way from vertex 1 (t = 10) to 2 (t = 30)
    assert at[1] == pytest.approx([10.0, 5.0])  # half way from 2 (t = 0) to 1 (t = 40)
    assert agent_positions(VISITS, POSITIONS, 45.0)[0] == pytest.approx([10.0, 10.0])  # no next visit


def test_plot_map_of_a_run_headless(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sc = load_scenario(REPO / "scenarios" / "synthetic" / "grid", {"scenario.duration": 300.0})
    folder = write_run(run_scenario(sc), tmp_path)
    m = load_run_map(folder)
    assert len(m.roads) > 0 and len(m.positions) == 25
    png = tmp_path / "map.png"
    assert main(["plot-map", str(folder), "--time", "100", "--time", "250", "-o", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000
    assert main(["plot-map", str(folder)]) == 0  # mean and max idleness, beside the run
    assert (folder / "map.png").exists()
    gif = tmp_path / "map.gif"
    assert main(["plot-map", str(folder), "--animate", "--frames", "4", "-o", str(gif)]) == 0
    assert gif.read_bytes()[:6] in (b"GIF89a", b"GIF87a")
    assert main(["plot-map", str(tmp_path)]) == 2  # not a run folder: one clear line
    assert "expected a run folder holding config.json" in capsys.readouterr().err
