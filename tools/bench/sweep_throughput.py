"""Sweep throughput: long-lived workers against one fresh process per run, on the same short runs.

Both sides run the same runs of the grid scenario (--duration s each) with --jobs workers; the
baseline starts a new `patrol-sumo run` process for every run (interpreter, imports, SUMO start),
which is what long-lived workers avoid. The ratio is baseline wall time / sweep wall time.

    .venv/bin/python tools/bench/sweep_throughput.py [--runs 24] [--jobs 2] [--duration 300]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import textwrap
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from patrol_sumo.sweep import LocalExecutor, load_sweep, run_sweep

GRID = Path(__file__).resolve().parents[2] / "scenarios" / "synthetic" / "grid"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=24)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--duration", type=float, default=300.0)
    args = ap.parse_args()
    seeds = list(range(1, args.runs + 1))
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "study"
        shutil.copytree(GRID, folder / "grid")
        (folder / "sweep.toml").write_text(
            textwrap.dedent(f"""
            [sweep]
            name = "bench"
            scenarios = ["grid"]
            [factors]
            "scenario.seed" = {seeds}
            [fixed]
            "scenario.duration" = {args.duration}
            "strategy.name" = "sebs"
            """)
        )
        t0 = time.perf_counter()
        out = run_sweep(load_sweep(folder), LocalExecutor(args.jobs), output=Path(tmp) / "sweep")
        sweep_wall = time.perf_counter() - t0
        assert out.finished == args.runs

        def one(seed: int) -> None:
            cmd = [
                sys.executable,
                "-m",
                "patrol_sumo.cli.main",
                "run",
                str(folder / "grid"),
                "--seed",
                str(seed),
            ]
            cmd += ["--duration", str(args.duration), "--strategy", "sebs", "--no-progress"]
            subprocess.run([*cmd, "--output", str(Path(tmp) / "single")], check=True, capture_output=True)

        t0 = time.perf_counter()
        with ThreadPoolExecutor(args.jobs) as pool:
            list(pool.map(one, seeds))
        single_wall = time.perf_counter() - t0
    print(f"{args.runs} grid runs of {args.duration:g} s, sebs, {args.jobs} jobs")
    print(f"long-lived workers:   {sweep_wall:6.2f} s ({sweep_wall / args.runs:.3f} s per run)")
    print(f"a process per run:    {single_wall:6.2f} s ({single_wall / args.runs:.3f} s per run)")
    print(f"ratio (process per run / workers): {single_wall / sweep_wall:.2f}")


if __name__ == "__main__":
    main()
