"""How long ``patrol-sumo`` commands spend importing, against importing numpy + pandas alone.

Sums the top-level entries of ``python -X importtime`` (every import of the whole command) and
prints the median over ``--repeats`` runs, with the ratio to a baseline process that imports only
numpy and pandas (the data stack a run needs anyway), measured in the same loop.

    .venv/bin/python tools/bench/import_time.py [--repeats 7]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
GRID = REPO / "scenarios" / "synthetic" / "grid"


def import_seconds(args: list[str]) -> tuple[float, set[str]]:
    """Total import time of one process (s) and the top-level packages it imported."""
    proc = subprocess.run(
        [sys.executable, "-X", "importtime", *args], capture_output=True, text=True, check=False, cwd=REPO
    )
    total, names = 0.0, set()
    for line in proc.stderr.splitlines():
        if not line.startswith("import time:") or "|" not in line:
            continue
        _, cumulative, name = line.split("|")
        if cumulative.strip().isdigit():
            names.add(name.strip().split(".")[0])
            if not name.startswith("  "):
                total += int(cumulative) / 1e6
    return total, names


def main() -> int:
    """Print the import-time medians and ratios."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    out = tempfile.mkdtemp()
    commands = {
        "--help": ["-m", "patrol_sumo.cli.main", "--help"],
        "strategies": ["-m", "patrol_sumo.cli.main", "strategies"],
        "validate grid": ["-m", "patrol_sumo.cli.main", "validate", str(GRID)],
        "run grid 10 s": [
            "-m",
            "patrol_sumo.cli.main",
            "run",
            str(GRID),
            "--duration",
            "10",
            "--no-progress",
            "--output",
            out,
        ],  # fmt: skip
    }
    baseline = ["-c", "import numpy, pandas"]
    times: dict[str, list[float]] = {k: [] for k in commands}
    base: list[float] = []
    heavy: dict[str, set[str]] = {}
    for _ in range(args.repeats):
        base.append(import_seconds(baseline)[0])
        for label, cmd in commands.items():
            seconds, names = import_seconds(cmd)
            times[label].append(seconds)
            heavy[label] = names & {"torch", "scipy", "matplotlib", "ray"}
    b = statistics.median(base)
    print(f"baseline (numpy + pandas): {b:.3f} s")
    for label, values in times.items():
        m = statistics.median(values)
        extra = ", ".join(sorted(heavy[label])) or "none"
        print(f"{label:<14} {m:.3f} s  ratio {m / b:.2f}  heavy imports: {extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
