"""A patrol on a dense city's own ``.sumocfg``: CPU of the whole process against SUMO running it alone.

Builds (or takes, ``--config``) a city scenario as a user brings it: a 12 x 12 netgenerate grid of
200 m blocks (528 roads) with two lanes each way and traffic lights at every junction, an hour of
randomTrips demand routed by duarouter at ``--period`` s between departures (0.33 s: about 10,900
vehicles, busy but flowing: SUMO alone teleports none), and a ``.sumocfg`` naming both with its
time window and nothing else (teleports at SUMO's 300 s, SUMO's seed). Then, alternating,
``--repeats`` times:

- **SUMO alone**: ``sumo -c CITY.sumocfg`` as its author runs it (a whole process);
- **patrol**: ``patrol-sumo run`` of a scenario on the configuration (``[sumo] config``), for each
  case of ``--cases`` (``AGENTS:POIS``; default 4 agents on 12 POIs and 16 on 200), with each
  backend of ``--backends`` (``auto`` chooses traci here: the binary, as SUMO alone);
- **libsumo alone** (with ``--floor``): libsumo stepping the configuration in one call, no patrol:
  what libsumo itself costs against the binary.

CPU is user + system time of the process and the processes it waited for (SUMO under traci), from
the operating system; for a patrol run it is also split into the patrol-sumo process's own (the
controller: Python, imports, start-up) and its SUMO's (traci: the binary as a child process). The
patrol's start-up caches (its road network, the driven prior) are warm: one untimed run of each
case comes first, and so do Python's compiled modules. Prints medians and the median ratio of each pair.

With ``--together`` each patrol run and a SUMO alone run go at the same time, one per core (a
traci patrol's controller and SUMO take turns, so it keeps to one core): a shared host's slow
minutes then slow both sides of a pair, where in turn they shift the ratio by up to ±0.3.

    .venv/bin/python tools/bench/dense_city.py [--repeats 5] [--config CFG] [--cases 4:12,16:200]
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(Path(__file__).resolve().parent))
PATROL = REPO / ".venv" / "bin" / "patrol-sumo"


def build(folder: Path, period: float, duration: float) -> Path:
    """The city, its routed demand and its ``.sumocfg`` in ``folder``; returns the configuration."""
    from real_city import city_config

    from patrol_sumo.sumo_env import sumo_binary, sumo_home

    net = folder / "city.net.xml"
    subprocess.run(
        [str(sumo_binary("netgenerate")), "--grid", "--grid.number", "12", "--grid.length", "200",
         "--default.lanenumber", "2", "--default.speed", "13.89", "-j", "traffic_light",
         "--no-turnarounds.geometry", "false", "-o", str(net)],
        check=True, capture_output=True,
    )  # fmt: skip
    subprocess.run(
        [sys.executable, str(sumo_home() / "tools" / "randomTrips.py"), "-n", str(net), "-b", "0",
         "-e", f"{duration:g}", "-p", f"{period:g}", "--seed", "3", "--prefix", "bg",
         "--vehicle-class", "passenger", "--fringe-factor", "5", "--min-distance", "500",
         "--trip-attributes", 'departLane="best" departSpeed="max"',
         "-o", str(folder / "demand.trips.xml"), "-r", str(folder / "demand.rou.xml")],
        check=True, capture_output=True, cwd=folder,
    )  # fmt: skip
    return city_config(folder, 0.0, duration)


def scenario(folder: Path, config: Path, agents: int, pois: int) -> Path:
    """A patrol of ``agents`` sebs cars on ``pois`` POIs spread over the configuration's network."""
    out = folder / f"patrol-{agents}-{pois}"
    out.mkdir(exist_ok=True)
    (out / "scenario.toml").write_text(
        f'[graph]\nsource = "sumo_net"\npois = {pois}\n[sumo]\nconfig = "{config}"\n'
        f'[team]\nsize = {agents}\n[strategy]\nname = "sebs"\n[comms]\nlatency = 1.0\n'
    )
    return out


def started(cmd: list[str], cwd: Path, env: dict[str, str]) -> Callable[[], tuple[float, float]]:
    """Start ``cmd``; the returned call waits for it and gives its CPU seconds (see :func:`cpu`)."""
    said = tempfile.TemporaryFile()  # noqa: SIM115 (closed by the returned call)
    own = tempfile.NamedTemporaryFile(suffix=".cpu", delete=False)  # noqa: SIM115
    own.close()
    if cmd[0] == str(PATROL):  # the same command, run so that it reports its own usage
        code = (
            "import atexit, resource, sys; from patrol_sumo.cli.main import main; "
            "atexit.register(lambda: open(sys.argv[1], 'w').write(str(sum(resource.getrusage("
            "resource.RUSAGE_SELF)[:2])))); sys.exit(main(sys.argv[2:]))"
        )
        cmd = [sys.executable, "-c", code, own.name, *cmd[1:]]
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=said)  # never a pipe

    def finished() -> tuple[float, float]:
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        mine = Path(own.name).read_text()
        Path(own.name).unlink()
        said.seek(0)
        complaint = said.read().decode()[-400:]
        said.close()
        if proc.returncode != 0:
            raise SystemExit(f"{cmd[0]} failed ({proc.returncode}): {complaint}")
        total = usage.ru_utime + usage.ru_stime
        return total, float(mine) if mine else total

    return finished


def cpu(cmd: list[str], cwd: Path, env: dict[str, str]) -> tuple[float, float]:
    """User + system seconds of ``cmd`` with every process it waited for, and of ``cmd`` alone.

    A patrol-sumo process writes its own figure (``resource``'s self usage at exit) to a file.
    """
    return started(cmd, cwd, env)()


def installed_like(folder: Path) -> dict[str, str]:
    """The environment with Python's compiled modules kept (in ``folder``), as a pip install has them.

    Under ``PYTHONDONTWRITEBYTECODE`` every run would compile patrol-sumo's modules afresh (0.3 s
    of CPU that no installed copy spends); the warm-up run writes them, the timed runs read them.
    """
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    return env | {"PYTHONPYCACHEPREFIX": str(folder / "pycache")}


def main() -> int:
    """Print the CPU figures and ratios."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", type=Path, help="a .sumocfg of your own (default: build the dense city)")
    ap.add_argument("--cases", default="4:12,16:200", help="AGENTS:POIS, comma-separated")
    ap.add_argument(
        "--backends", default="auto", help="patrol backends, comma-separated (auto, libsumo, traci)"
    )
    ap.add_argument("--period", type=float, default=0.33, help="seconds between departures of the built city")
    ap.add_argument("--duration", type=float, default=3600.0, help="the built city's hour")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--floor", action="store_true", help="also libsumo stepping the configuration alone")
    ap.add_argument(
        "--together",
        action="store_true",
        help="each pair at once (one per core), not in turn",
    )
    args = ap.parse_args()
    from patrol_sumo.scenario.demand import describe_demand
    from patrol_sumo.scenario.sumocfg import read_sumo_config
    from patrol_sumo.sumo_env import sumo_binary

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        if args.config is None:
            config = build(folder, args.period, args.duration)
        else:  # a copy: SUMO alone writes the configuration's outputs beside it
            shutil.copytree(args.config.resolve().parent, folder / "user")
            config = folder / "user" / args.config.name
        read = read_sumo_config(config)
        window = ["--begin", f"{read.begin or 0:g}", "--end", f"{read.end:g}"] if read.end else []
        env = installed_like(folder) | {"PATROL_SUMO_CACHE": str(folder / "cache")}
        cases = [tuple(int(x) for x in c.split(":")) for c in args.cases.split(",")]
        out = str(folder / "out")
        runs = {f"{a} agents, {p} POIs, {b}": [str(PATROL), "run", str(scenario(folder, config, a, p)),
                                              "--no-progress", "--backend", b, "--output", out]
                for a, p in cases for b in args.backends.split(",")}  # fmt: skip
        alone = [str(sumo_binary("sumo")), "-c", str(config), *window]
        floor = [sys.executable, "-c", "import libsumo, sys; libsumo.start(sys.argv[1:]); "
                 "libsumo.simulationStep(float(sys.argv[-1])); libsumo.close()", *alone]  # fmt: skip
        for cmd in runs.values():  # warm the patrol's caches: road network, driven prior
            cpu(cmd, folder, env)
        # per case: (its CPU, its own process's, SUMO alone's of the same pair)
        times: dict[str, list[tuple[float, float, float]]] = {k: [] for k in runs}
        if args.floor:
            times["libsumo alone"] = []
        alone_times: list[float] = []
        for _ in range(args.repeats):
            if args.together:  # each pair at once, one per core: the host's ups and downs hit both
                for name, cmd in [*runs.items(), *([("libsumo alone", floor)] if args.floor else [])]:
                    base, mine = started(alone, config.parent, env), started(cmd, folder, env)
                    (b, _), (t, o) = base(), mine()
                    alone_times.append(b)
                    times[name].append((t, o, b))
                continue
            b, _ = cpu(alone, config.parent, env)
            alone_times.append(b)
            for name, cmd in runs.items():
                times[name].append((*cpu(cmd, folder, env), b))
            if args.floor:
                times["libsumo alone"].append((*cpu(floor, config.parent, env), b))
        demand = describe_demand(
            [*read.route_files, *read.additional], read.begin or 0.0, read.end or 86400.0
        )
        print(f"{config.name}: {demand}")
        how = "each pair at once" if args.together else "alternating"
        print(
            f"{args.repeats} repeats, {how}: CPU s (median), ratio to SUMO alone (median of the pairs, "
            "range); patrol-sumo's own process and its SUMO's"
        )
        print(f"  {'SUMO alone':<30} {statistics.median(alone_times):7.2f} s")
        for name, values in times.items():
            totals = [total for total, _, _ in values]
            ratios = [total / b for total, _, b in values]
            own = statistics.median(mine for _, mine, _ in values)
            split = (
                f"   own {own:6.2f} s, SUMO {statistics.median(totals) - own:7.2f} s"
                if own < min(totals)
                else ""
            )
            print(
                f"  {name:<30} {statistics.median(totals):7.2f} s   ratio {statistics.median(ratios):.3f} "
                f"({min(ratios):.3f}-{max(ratios):.3f}){split}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
