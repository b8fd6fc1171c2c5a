"""A random sample of a study's runs, this checkout against a baseline commit, side by side.

The baseline is checked out into a temporary git worktree; each round runs the same sample of the
sweep's runs (drawn by index with the round's seed) in two processes at once, one with each
checkout's ``patrol_sumo`` on its path, each pinned to its own core (swapped every round). Both see
the same machine at the same moment, which on a shared machine matters more than anything else: the
same sample can take a third longer at one hour than at another, and single rounds still differ by
±10 %, so take the median of several. The ratio is this checkout's CPU time over the baseline's,
per round and as the median; below 1 is faster. Run folders are written as a sweep's worker
writes them.

    .venv/bin/python tools/bench/study_sample.py --baseline HEAD~3
        [--sweep scenarios/synthetic/paper-constructed] [--runs 80] [--rounds 3] [--seed 1]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def child(sweep: Path, runs: int, seed: int) -> None:
    """Run the sample in this process and print ``{"cpu": s, "wall": s, "runs": k}`` as JSON."""
    import random

    import patrol_sumo
    from patrol_sumo.sweep.spec import load_sweep
    from patrol_sumo.sweep.work import execute, prepare

    prepared = prepare(load_sweep(sweep))
    picked = sorted(random.Random(seed).sample(range(len(prepared)), min(runs, len(prepared))))
    with tempfile.TemporaryDirectory() as out:
        execute(prepared[picked[0]], write_to=Path(out))  # imports and caches: not timed
        cpu, wall = time.process_time(), time.perf_counter()
        for i in picked:
            execute(prepared[i], write_to=Path(out))
        cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    package = str(Path(patrol_sumo.__file__).resolve().parents[1])
    print(json.dumps({"cpu": cpu, "wall": wall, "runs": len(picked), "package": package}))


def _start(code_root: Path, sweep: Path, runs: int, seed: int, core: int | None) -> subprocess.Popen[str]:
    env = os.environ | {"PYTHONPATH": str(code_root)}
    cmd = [sys.executable, str(Path(__file__).resolve()), "--child", "--sweep", str(sweep)]
    cmd += ["--runs", str(runs), "--seed", str(seed)]
    pin = None
    if core is not None and hasattr(os, "sched_setaffinity"):

        def pin() -> None:
            os.sched_setaffinity(0, {core})

    return subprocess.Popen(
        cmd, env=env, cwd=tempfile.gettempdir(), stdout=subprocess.PIPE, text=True, preexec_fn=pin
    )


def _result(proc: subprocess.Popen[str], what: str, root: Path) -> dict[str, float]:
    out, _ = proc.communicate()
    if proc.returncode != 0:
        raise SystemExit(f"error: the {what} sample failed (exit status {proc.returncode})")
    parsed = json.loads(out.strip().splitlines()[-1])
    if Path(parsed.pop("package")) != root.resolve():  # the other checkout was imported
        raise SystemExit(f"error: the {what} sample did not import patrol_sumo from {root}")
    return {k: float(v) for k, v in parsed.items()}


def main() -> int:
    """Print the CPU ratio of this checkout against the baseline, per round and the median."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", help="a git revision of this repository (the comparison)")
    ap.add_argument("--sweep", type=Path, default=REPO / "scenarios" / "synthetic" / "paper-constructed")
    ap.add_argument("--runs", type=int, default=80, help="runs per sample")
    ap.add_argument("--rounds", type=int, default=3, help="samples, each drawn with its own seed")
    ap.add_argument("--seed", type=int, default=1, help="seed of the first round's draw")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    sweep = args.sweep.resolve()
    if args.child:
        child(sweep, args.runs, args.seed)
        return 0
    if not args.baseline:
        ap.error("--baseline is required")
    if not (sweep / "sweep.toml").is_file():
        print(
            f"error: {sweep / 'sweep.toml'}: no such file (--sweep must name a sweep folder)", file=sys.stderr
        )
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp) / "baseline"
        made = subprocess.run(
            ["git", "-C", str(REPO), "worktree", "add", "--detach", str(base), args.baseline],
            capture_output=True,
            text=True,
        )
        if made.returncode != 0:
            print(f"error: --baseline {args.baseline}: {made.stderr.strip()}", file=sys.stderr)
            return 2
        try:
            print(f"{sweep.name}: {args.runs} runs per round, this checkout vs {args.baseline}, in parallel")
            print(f"{'round':>5} {'baseline cpu s':>14} {'this cpu s':>10} {'ratio':>6}")
            ratios = []
            for r in range(args.rounds):
                seed = args.seed + r
                # each side on its own core, swapped every round (the cores of a shared machine differ)
                cores = sorted(os.sched_getaffinity(0))[:2] if hasattr(os, "sched_getaffinity") else []
                if len(cores) == 2 and r % 2:
                    cores.reverse()
                old = _start(base, sweep, args.runs, seed, cores[0] if len(cores) == 2 else None)
                new = _start(REPO, sweep, args.runs, seed, cores[1] if len(cores) == 2 else None)
                a, b = _result(old, "baseline", base), _result(new, "this checkout's", REPO)
                ratios.append(b["cpu"] / a["cpu"])
                print(f"{r + 1:>5} {a['cpu']:>14.2f} {b['cpu']:>10.2f} {ratios[-1]:>6.3f}")
            print(f"median ratio (this / baseline): {statistics.median(ratios):.3f}")
        finally:
            subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(base)], check=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
