"""The live view in sumo-gui, under Xvfb: screenshots, idleness colours, and unchanged results."""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from conftest import REPO
from patrol_sumo.cli.main import main
from patrol_sumo.run import Simulation, run_scenario, write_run
from patrol_sumo.scenario import load_scenario
from patrol_sumo.world.gui import GuiOptions, idleness_colour
from patrol_sumo.world.sumo_world import SumoWorld

GRID = REPO / "scenarios" / "synthetic" / "grid"
pytestmark = pytest.mark.gui


@pytest.fixture(scope="module")
def display() -> Iterator[str]:
    """An Xvfb display for sumo-gui (skipped where Xvfb is not installed; .ci/run installs it)."""
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb): no display for sumo-gui")
    number = 90 + os.getpid() % 50
    proc = subprocess.Popen([xvfb, f":{number}", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    time.sleep(0.5)
    old = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = f":{number}"
    try:
        yield f":{number}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)
        if old is None:
            os.environ.pop("DISPLAY", None)
        else:
            os.environ["DISPLAY"] = old


def test_colour_scale_goes_green_yellow_red() -> None:
    assert idleness_colour(0.0, 100.0) == (0, 170, 0, 255)
    assert idleness_colour(50.0, 100.0) == (255, 210, 0, 255)
    assert idleness_colour(100.0, 100.0) == idleness_colour(500.0, 100.0) == (220, 0, 0, 255)


def test_live_view_colours_vertices_by_idleness_and_keeps_results(display: str, tmp_path: Path) -> None:
    sc = load_scenario(GRID, {"scenario.duration": 300.0, "strategy.name": "sebs"})
    view = GuiOptions(start=True, delay_ms=0, screenshot_at=(120.0,), screenshot_dir=tmp_path)
    with Simulation(sc, gui=view) as sim:
        sim.run_until(150.0)
        world = sim.world
        assert isinstance(world, SumoWorld)
        idle = sim.true_idleness
        fresh, stale = int(idle.argmin()), int(idle.argmax())
        assert idle[stale] - idle[fresh] > 40  # a just-visited vertex and a long-idle one
        colours = world.vertex_colours()
        (r0, g0, *_), (r1, g1, *_) = colours[fresh], colours[stale]
        assert g0 > r0 and r1 > g1  # green where just visited, red(dish) where long idle
        gui_summary = sim.run().summary
    shot = tmp_path / "screenshot_120.png"
    assert shot.stat().st_size > 5000 and shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the view changes nothing: the same seed gives the same summary as libsumo
    assert gui_summary == run_scenario(sc).summary


def test_watch_reproduces_a_stored_run(
    display: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    sc = load_scenario(GRID, {"scenario.duration": 200.0})
    folder = write_run(run_scenario(sc), tmp_path)
    assert main(["watch", str(folder), "--start", "--delay", "0"]) == 0
    assert "reproduced" in capsys.readouterr().out
    # a tampered summary is caught
    summary = folder / "summary.json"
    summary.write_text(summary.read_text().replace('"trips": ', '"trips": 1'))
    assert main(["watch", str(folder), "--start", "--delay", "0"]) == 1
    assert "DIFFERS" in capsys.readouterr().out


def test_run_gui_screenshot_from_the_command_line(display: str, tmp_path: Path) -> None:
    import json

    shots, out = tmp_path / "shots", tmp_path / "results"
    args = ["run", str(GRID), "--gui", "--delay", "0", "--duration", "150", "--no-progress"]
    assert (
        main([*args, "--screenshot-at", "60,120", "--screenshot-dir", str(shots), "--output", str(out)]) == 0
    )
    assert sorted(p.name for p in shots.iterdir()) == ["screenshot_120.png", "screenshot_60.png"]
    assert (shots / "screenshot_120.png").read_bytes() != (shots / "screenshot_60.png").read_bytes()
    (folder,) = (out / "grid").iterdir()
    stored = json.loads((folder / "summary.json").read_text())
    sc = load_scenario(GRID, {"scenario.duration": 150.0})
    assert stored == json.loads(json.dumps(run_scenario(sc).summary))  # as libsumo gives
