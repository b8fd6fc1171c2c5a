"""The README's pictures, made by the commands it documents, into ``docs/images/``.

- ``gui-grid-closure.png``: sumo-gui at t = 100 s on the grid with edge 6-7 closed and agent 1
  broken down at 50 s (``run --gui --screenshot-at``; under ``xvfb-run`` on a machine without a display).
- ``map-grid.png``, ``map-diag.png``, ``map-bristol-roads.png``: ``plot-map`` of SEBS with 4 agents
  (2,500 s on the grid and DIAG, 1 h on the Bristol road network).

    .venv/bin/python tools/figures/readme_images.py [--only gui|maps]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
OUT = REPO / "docs" / "images"
CLI = [sys.executable, "-m", "patrol_sumo.cli.main"]
MAPS = {
    "map-grid.png": (REPO / "scenarios/synthetic/paper-constructed/grid", "2500"),
    "map-diag.png": (REPO / "scenarios/synthetic/paper-constructed/diag", "2500"),
    "map-bristol-roads.png": (REPO / "scenarios/bristol/roads", "3600"),
}


def _run(args: list[str]) -> None:
    print("+", " ".join(args), flush=True)
    subprocess.run(args, check=True, cwd=REPO)


def gui(work: Path) -> None:
    """The closure and breakdown screenshot."""
    xvfb = [] if shutil.which("xvfb-run") is None else ["xvfb-run", "-a", "-s", "-screen 0 1280x900x24"]
    _run([*xvfb, *CLI, "run", "scenarios/synthetic/grid", "--gui", "--delay", "0", "--duration", "120",
          "--set", "dynamics.source=closures", "--set", "dynamics.edges=[[6, 7]]",
          "--set", 'faults=[{kind = "breakdown", agent = 1, at = 50.0}]',
          "--screenshot-at", "100", "--screenshot-dir", str(work / "shots"), "--output", str(work / "gui"),
          "--no-progress"])  # fmt: skip
    shot = next((work / "shots").glob("*.png"))
    shutil.copyfile(shot, OUT / "gui-grid-closure.png")


def maps(work: Path) -> None:
    """One map per scenario, SEBS with 4 agents."""
    for name, (folder, duration) in MAPS.items():
        out = work / name.removesuffix(".png")
        _run([*CLI, "run", str(folder), "--strategy", "sebs", "--agents", "4", "--duration", duration,
              "--output", str(out), "--no-progress"])  # fmt: skip
        run_dir = next(p.parent for p in out.rglob("summary.json"))
        _run([*CLI, "plot-map", str(run_dir), "-o", str(OUT / name)])


def main() -> int:
    """Make the pictures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", choices=["gui", "maps"])
    args = parser.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        if args.only in (None, "gui"):
            gui(Path(tmp))
        if args.only in (None, "maps"):
            maps(Path(tmp))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
