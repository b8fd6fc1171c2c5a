"""``patrol-sumo``: run, validate and inspect patrol scenarios on SUMO."""

from __future__ import annotations

import argparse
import errno
import logging
import os
import re
import sys
import tomllib
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

from patrol_sumo.errors import InputError, PatrolSumoError, Problem, SimulationError

EXIT_INPUT = 2
EXIT_FAULT = 1


def _os_error(exc: OSError) -> str:
    """``PATH: what failed`` for a file-system error."""
    what = {
        errno.EACCES: "permission denied (read-only?)",
        errno.EROFS: "read-only file system",
        errno.ENOSPC: "no space left on the device",
        errno.ENOTDIR: "a path component is a file, not a folder",
        errno.EISDIR: "is a folder, expected a file",
        errno.EEXIST: "already exists",
    }.get(exc.errno or -1, exc.strerror or str(exc))
    path = exc.filename if exc.filename is not None else "?"
    if exc.errno == errno.EEXIST and os.path.isfile(str(path)):
        what = "is a file: expected a folder"
    return f"{path}: {what}"


class _Version(argparse.Action):
    """``--version``, reading the installed version only when asked."""

    def __call__(self, parser: argparse.ArgumentParser, *args: Any) -> None:
        import patrol_sumo

        print(f"patrol-sumo {patrol_sumo.__version__}")  # on stdout, where scripts read a version
        parser.exit()


class _Parser(argparse.ArgumentParser):
    """Command-line mistakes as one line (``error: --jobs: …``) with exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_INPUT, f"error: {self.prog}: {message} (see {self.prog} --help)\n")


_ROLE = re.compile(r":(?:class|func|meth|attr|mod|data|obj|exc):`(~?)([^`]+)`")


def plain(text: str) -> str:
    """Docstring text for a terminal: reST roles and literals as plain words.

    ``:class:`~patrol_sumo.run.RunResult``` becomes ``RunResult``, a double-backquoted literal its
    contents.
    """
    text = _ROLE.sub(lambda m: m.group(2).rsplit(".", 1)[-1] if m.group(1) else m.group(2), text)
    return text.replace("``", "")


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {value}")
    return value


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}") from None
    if not 0 < value < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {value}")
    return value


def _times(text: str) -> tuple[float, ...]:
    try:
        values = tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated seconds, got {text!r}") from None
    if not values or any(v < 0 for v in values):
        raise argparse.ArgumentTypeError(f"expected comma-separated seconds >= 0, got {text!r}")
    return values


def _add_view_options(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--delay", type=float, default=100.0, metavar="MS", help="sumo-gui delay per step (default 100)"
    )
    p.add_argument("--start", action="store_true", help="run at once (default: paused until you press play)")
    p.add_argument(
        "--idleness-scale", type=float, metavar="S",
        help="idleness drawn fully red (default: twice the team's time to cover the graph once)",
    )  # fmt: skip
    p.add_argument("--screenshot-at", type=_times, default=(), metavar="T1,T2", help="save screenshots then")
    p.add_argument(
        "--screenshot-dir", type=Path, help="where screenshots go (default: the run's results folder)"
    )


def gui_options_from(args: argparse.Namespace, screenshot_dir: Path | None = None) -> Any:
    """The live view's options from ``--delay``, ``--start``, ``--idleness-scale``, ``--screenshot-*``."""
    from patrol_sumo.world.gui import GuiOptions

    return GuiOptions(
        delay_ms=args.delay,
        start=args.start or bool(args.screenshot_at),
        idleness_scale=args.idleness_scale,
        screenshot_at=tuple(args.screenshot_at),
        screenshot_dir=args.screenshot_dir or screenshot_dir,
    )


def _add_plugin_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--plugin",
        action="append",
        default=[],
        metavar="MODULE",
        help="import a plug-in first (a module name or a .py file) so its strategies, beliefs or"
        " dynamics sources can be named; repeatable",
    )


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="patrol-sumo", description=plain(__doc__ or ""))
    p.add_argument("--version", action=_Version, nargs=0, help="show the version and exit")
    p.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    r = sub.add_parser("run", help="run one scenario folder on SUMO")
    r.add_argument(
        "scenario", type=Path, nargs="?",
        help="scenario folder (holding scenario.toml; default: the shipped grid, patrol-sumo examples)",
    )  # fmt: skip
    r.add_argument("--strategy", help="strategy name (overrides strategy.name; drops the file's params)")
    r.add_argument("--belief", help="belief name (overrides belief.name; drops the file's params)")
    r.add_argument(
        "--dynamics", help="dynamics source (overrides dynamics.source; drops the file's dynamics keys)"
    )
    r.add_argument("--agents", type=int, help="team size (overrides team.size)")
    r.add_argument("--starts", help="comma-separated start vertices (overrides team.starts)")
    r.add_argument("--seed", type=int, help="run seed (overrides scenario.seed)")
    r.add_argument("--duration", type=float, help="simulated seconds (overrides scenario.duration)")
    r.add_argument("--output", type=Path, help="results root (overrides output.dir)")
    r.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="any scenario key, VALUE in TOML (comms.range=10, strategy.params.g2=50; a bare word is a"
        " string); repeatable, applied after the other options",
    )
    r.add_argument(
        "--backend",
        choices=("auto", "libsumo", "traci", "graph"),
        default="auto",
        help="SUMO's API: auto (default: traci, the sumo binary, where other traffic drives and the run "
        "makes few calls; libsumo otherwise), libsumo or traci, the same simulation each; or graph: the "
        "graph world, no SUMO (scenario.world = graph)",
    )
    r.add_argument("--gui", action="store_true", help="watch it in sumo-gui (uses traci; same results)")
    _add_view_options(r)
    r.add_argument("--plot", action="store_true", help="also write idleness.png")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_plugin_option(r)

    wt = sub.add_parser("watch", help="replay a finished run in sumo-gui and check it reproduces its summary")
    wt.add_argument("run", type=Path, help="a run's results folder (holding config.json and summary.json)")
    _add_view_options(wt)

    pm = sub.add_parser("plot-map", help="the road network, POIs coloured by idleness and the agents (PNG)")
    pm.add_argument("run", type=Path, help="a run's results folder")
    pm.add_argument(
        "--time", type=float, action="append", default=[], metavar="T",
        help="idleness and agents at simulation time T (repeatable: one panel each); default: mean and max "
        "idleness over the run",
    )  # fmt: skip
    pm.add_argument("-o", "--output", type=Path, help="PNG (or GIF/MP4 with --animate) to write")
    pm.add_argument(
        "--animate", action="store_true", help="an animation over the run (GIF, or MP4 if named so)"
    )
    pm.add_argument("--frames", type=int, default=40, help="frames of the animation (default 40)")

    sub.add_parser("examples", help="list the scenarios and studies shipped with patrol-sumo")
    ex = sub.add_parser("example", help="copy a shipped example into a folder to edit and run")
    ex.add_argument("name", help="its name in patrol-sumo examples (e.g. synthetic/grid, or grid)")
    ex.add_argument(
        "dir", type=Path, nargs="?", help="the folder to make (default: the example's name, here)"
    )

    v = sub.add_parser("validate", help="check a scenario or sweep folder and list every problem")
    v.add_argument(
        "scenario", type=Path, metavar="DIR",
        help="a scenario folder, or a sweep folder (every run of its sweep.toml checked)",
    )  # fmt: skip
    v.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="as for run")
    _add_plugin_option(v)

    sub.add_parser("doctor", help="show SUMO's version and binaries and check that libsumo loads")

    m = sub.add_parser("import-map", help="make a scenario folder from a patrolling_sim .graph map")
    m.add_argument("graph_file", type=Path, metavar="FILE.graph")
    m.add_argument("outdir", type=Path, metavar="OUTDIR")
    m.add_argument(
        "--weights",
        choices=("euclidean", "cost"),
        default="euclidean",
        help="edge lengths: Euclidean (MAGESim, default) or COST x resolution (patrolling_sim)",
    )
    m.add_argument("--force", action="store_true", help="replace OUTDIR if it exists")
    m.add_argument("--agents", type=int, default=4, help="team size written to the scenario (default 4)")

    pp = sub.add_parser(
        "plot-profile", help="plot a scenario's speed-factor profile (or a saved profile.parquet) over time"
    )
    pp.add_argument("source", type=Path, help="scenario folder, or a profile.parquet from a run's results")
    pp.add_argument("-o", "--output", type=Path, help="PNG to write (default: profile.png here)")
    pp.add_argument(
        "--edges", help="edges to draw, e.g. 0-1,5-6 (default: --count edges spread over the graph)"
    )
    pp.add_argument("--count", type=int, default=4, help="how many edges to draw by default (default 4)")
    pp.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="as for run")

    sw = sub.add_parser("sweep", help="run a sweep.toml's matched runs in parallel workers (resumable)")
    sw.add_argument("folder", type=Path, help="folder holding sweep.toml")
    _add_executor_options(sw)
    sw.add_argument("--output", type=Path, help="results root (default: the sweep's output, results)")
    sw.add_argument(
        "--backend",
        choices=("libsumo", "graph"),
        default="libsumo",
        help="graph: every run in the graph world, no SUMO (results in <name>-graph)",
    )
    sw.add_argument(
        "--timeout", type=_positive_float, help="wall-time limit per run in seconds (overrides the sweep's)"
    )
    sw.add_argument(
        "--dry-run", action="store_true", help="list the runs and how many are finished, run nothing"
    )
    sw.add_argument("--no-progress", action="store_true", help="no progress bar")

    pl = sub.add_parser(
        "plan", help="the smallest team meeting a target (e.g. p95_vertex_interval<=900), per strategy"
    )
    pl.add_argument("folder", type=Path, help="a scenario folder, or a sweep folder (its other factors held)")
    pl.add_argument(
        "--target", required=True, metavar="METRIC<=VALUE",
        help="e.g. p95_vertex_interval<=900, mean_idleness<=300, share_within:900>=0.95 (see docs)",
    )  # fmt: skip
    pl.add_argument("--teams", metavar="LO..HI", help="team sizes to search (default 1..the POI count)")
    pl.add_argument("--strategies", metavar="A,B", help="strategies side by side (default: the scenario's)")
    pl.add_argument(
        "--replications", type=_positive_int, default=5, metavar="R",
        help="replications of a decided size: seeds (a sweep's start sets), paired across sizes (default 5)",
    )  # fmt: skip
    pl.add_argument(
        "--confidence", type=float, default=0.95, metavar="C", help="one-sided confidence (default 0.95)"
    )
    pl.add_argument(
        "--output", type=Path, metavar="OUT", help="the plan's folder (default results/<name>-plan)"
    )
    pl.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="as for run, every run")
    _add_executor_options(pl)
    _add_plugin_option(pl)
    pl.add_argument("--no-progress", action="store_true", help="no progress bar")

    tr = sub.add_parser("train", help="train MNS's or SUNS's weights (CMA-ES) on a folder's runs (resumable)")
    tr.add_argument(
        "folder", type=Path, metavar="TRAINING_DIR", help="a sweep folder, a scenario, or scenario folders"
    )
    tr.add_argument("--strategy", choices=("mns", "suns"), default="mns", help="the network (default mns)")
    tr.add_argument(
        "--out", type=Path, required=True, metavar="WEIGHTS.json", help="the weight file to write"
    )
    tr.add_argument(
        "--budget", type=_positive_int, default=200,
        help="candidate evaluations, rounded up to whole generations (default 200)",
    )  # fmt: skip
    tr.add_argument("--seed", type=int, default=1, help="seeds CMA-ES's draws (default 1)")
    tr.add_argument(
        "--population", type=_positive_int, help="candidates per generation (default 4 + 3 ln weights)"
    )
    tr.add_argument("--sigma", type=_positive_float, default=0.3, help="CMA-ES's initial step (default 0.3)")
    tr.add_argument("--start", type=Path, help="weight file to start from (default: the published weights)")
    tr.add_argument(
        "--backend", choices=("graph", "libsumo", "scenario"), default="graph",
        help="graph: no SUMO (default); libsumo: every run on SUMO; scenario: as each scenario says",
    )  # fmt: skip
    tr.add_argument(
        "--folder",
        type=Path,
        dest="work",
        metavar="DIR",
        help="checkpoint, candidates and curve (default: WEIGHTS.training beside --out)",
    )
    tr.add_argument("--resume", action="store_true", help="go on from the checkpoint a killed training left")
    _add_executor_options(tr)
    tr.add_argument("--no-progress", action="store_true", help="no progress bar")

    dg = sub.add_parser(
        "diagnose",
        help="does handling dynamics pay here? a short lazy pilot, its statistics, each layer's gain",
    )
    dg.add_argument("scenario", type=Path, metavar="DIR", help="a scenario folder")
    dg.add_argument(
        "--duration",
        type=_positive_float,
        metavar="S",
        help="the pilot's simulated seconds (default: the scenario's)",
    )
    dg.add_argument("--json", action="store_true", help="one JSON object on stdout, nothing else")
    dg.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="as for run")
    dg.add_argument(
        "--backend", choices=("auto", "libsumo", "traci", "graph"), default="auto", help="as for run"
    )
    dg.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_plugin_option(dg)

    rp = sub.add_parser("report", help="tables, tests and figures from a sweep's results folder")
    rp.add_argument("results", type=Path, help="a sweep's results folder (holding runs.parquet)")
    rp.add_argument("--output", type=Path, help="where the report goes (default: RESULTS/report)")

    fr = sub.add_parser("fetch-routes", help="fetch a travel-time profile from the Google Routes API")
    fr.add_argument("pois", type=Path, help="POI CSV with lat,lon columns")
    fr.add_argument(
        "--edges", default="delaunay", help="patrol edges: delaunay (default), complete, or a CSV"
    )
    fr.add_argument(
        "--date", required=True, help="the future day to ask for, YYYY-MM-DD (local to --timezone)"
    )
    fr.add_argument("--timezone", default="Europe/London")
    fr.add_argument("--slot-minutes", type=int, default=10)
    fr.add_argument(
        "--routing", default="TRAFFIC_AWARE_OPTIMAL", choices=("TRAFFIC_AWARE_OPTIMAL", "TRAFFIC_AWARE")
    )
    fr.add_argument(
        "--traffic-model", default="BEST_GUESS", choices=("BEST_GUESS", "PESSIMISTIC", "OPTIMISTIC")
    )
    fr.add_argument(
        "--epm", type=float, default=2500.0, help="elements per minute to stay under (default 2500)"
    )
    fr.add_argument(
        "--key-env", default="GOOGLE_MAPS_API_KEY", help="environment variable holding the API key"
    )
    fr.add_argument("--out", type=Path, help="profile file (.parquet or .csv; default: in the cache folder)")
    fr.add_argument("--cache", type=Path, help="response cache (default: the patrol-sumo cache, routes/)")
    fr.add_argument("--url", default=None, help=argparse.SUPPRESS)  # a local server in tests
    fr.add_argument("--dry-run", action="store_true", help="print the requests and billable elements only")

    pg = sub.add_parser("plot-graph", help="draw a scenario's patrol graph over its vertices")
    pg.add_argument("scenario", type=Path)
    pg.add_argument("-o", "--output", type=Path, help="PNG (default: graph.png here)")

    pt = sub.add_parser(
        "plot-travel-times", help="draw edges' travel times over the day from a profile table"
    )
    pt.add_argument(
        "source", type=Path, help="a travel-time table, or a scenario using synthetic-city/travel-times"
    )
    pt.add_argument("--edges", help="edges to draw, e.g. 0-1,5-6 (default: 4 spread out)")
    pt.add_argument("-o", "--output", type=Path, help="PNG (default: travel-times.png here)")

    isc = sub.add_parser(
        "import-sumo", help="make a scenario folder that patrols an existing SUMO scenario (.sumocfg)"
    )
    isc.add_argument("config", type=Path, metavar="CONFIG.sumocfg")
    isc.add_argument("outdir", type=Path, metavar="OUTDIR")
    where = isc.add_mutually_exclusive_group()
    where.add_argument(
        "--pois", type=_positive_int, default=12, metavar="N",
        help="spread N POIs evenly over the roads the patrol can drive (default 12)",
    )  # fmt: skip
    where.add_argument("--pois-file", type=Path, metavar="CSV", help="your own POIs (x,y or lat,lon)")
    isc.add_argument(
        "--seed", type=int, default=1, help="where spread POIs start, and the run seed (default 1)"
    )
    isc.add_argument("--agents", type=_positive_int, default=4, help="team size (default 4)")
    isc.add_argument("--strategy", default="sebs", help="strategy written to the scenario (default sebs)")
    isc.add_argument("--force", action="store_true", help="replace OUTDIR if it exists")

    io = sub.add_parser(
        "import-osm", help="build a SUMO road network from an OSM extract (.osm, .osm.xml, .osm.pbf)"
    )
    io.add_argument("osm", type=Path, help="the OSM extract")
    io.add_argument("out", type=Path, metavar="OUT.net.xml")
    io.add_argument("--force", action="store_true", help="replace OUT if it exists")

    for reader in READERS:  # a run's recorded plug-ins load by themselves; --plugin adds others
        _add_plugin_option(sub.choices[reader])
    for name, what in (
        ("strategies", "strategies"),
        ("beliefs", "beliefs"),
        ("dynamics", "dynamics sources"),
    ):
        _add_plugin_option(sub.add_parser(name, help=f"list the registered {what} and their parameters"))
    return p


def _add_executor_options(p: argparse.ArgumentParser) -> None:
    """``--jobs``, ``--executor`` and ``--address``: where a sweep's or a training's runs execute."""
    p.add_argument(
        "--jobs",
        "-j",
        type=_positive_int,
        help="workers (default: one per CPU this process may use; with --executor ray, the cluster's CPUs)",
    )
    p.add_argument("--executor", choices=("local", "ray"), default="local", help="where runs execute")
    p.add_argument("--address", help="Ray cluster address (default: start a local Ray instance)")


def _setup_logging(verbosity: int) -> None:
    level = logging.WARNING if verbosity == 0 else logging.INFO if verbosity == 1 else logging.DEBUG
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s", stream=sys.stderr)


#: Commands that read finished runs or studies: they take ``--plugin`` too (beside the recorded ones).
READERS = ("watch", "plot-map", "plot-profile", "report", "train")


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``patrol-sumo`` command."""
    args = _parser().parse_args(argv)
    _setup_logging(args.verbose)
    import importlib

    name = "cmd_" + args.command.replace("-", "_")
    modules = ("commands", "plot_commands", "data_commands", "study_commands")
    found = (getattr(importlib.import_module(f"patrol_sumo.cli.{m}"), name, None) for m in modules)
    handler = next(h for h in found if h is not None)
    try:
        if args.command in READERS:  # before the run's names are read; the recorded ones load themselves
            from patrol_sumo.plugins import import_plugins

            import_plugins(args.plugin)
        return int(handler(args))
    except InputError as exc:
        for problem in exc.problems:
            print(f"error: {problem}", file=sys.stderr)
        return EXIT_INPUT
    except SimulationError as exc:  # SUMO failed: not the user's input
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_FAULT
    except PatrolSumoError as exc:
        if args.verbose and exc.__cause__ is not None:  # a plug-in's own traceback, asked for
            import traceback

            traceback.print_exception(exc, file=sys.stderr)
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except BrokenPipeError:  # output piped into head & co.: stop quietly
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 (keeps the interpreter's final flush quiet)
        return 0
    except OSError as exc:  # the file system: read-only, full, not a folder, … (a broken pipe is one too)
        print(f"error: {_os_error(exc)}", file=sys.stderr)
        # a path the user gave that is a file where a folder must be (or the reverse) is their input
        return EXIT_INPUT if exc.errno in (errno.EEXIST, errno.ENOTDIR, errno.EISDIR) else EXIT_FAULT
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


#: ``run``'s options that set one scenario key each.
OPTION_KEYS = {
    "strategy": "strategy.name",
    "belief": "belief.name",
    "dynamics": "dynamics.source",
    "agents": "team.size",
    "seed": "scenario.seed",
    "duration": "scenario.duration",
}


def overrides_from(args: Any) -> tuple[dict[str, Any], dict[str, tuple[str, str]]]:
    """Dotted scenario overrides from ``run`` options, and the option each came from (for messages)."""
    out: dict[str, Any] = {}
    origins: dict[str, tuple[str, str]] = {}

    def given(key: str, value: Any, option: str) -> None:
        out[key] = value
        origins[key] = (option, key)

    for option, key in OPTION_KEYS.items():
        if getattr(args, option) is not None:
            given(key, getattr(args, option), f"--{option}")
    if args.agents == 0:  # a baseline runs no patrol: a strategy or belief asked for would do nothing
        asked = [f"--{o} {getattr(args, o)}" for o in ("strategy", "belief") if getattr(args, o, None)]
        if asked:
            raise InputError(
                [
                    Problem(
                        "--agents",
                        "0",
                        f"runs the scenario's traffic alone (a baseline): {' and '.join(asked)} has no team "
                        "to patrol (leave it out, or give --agents 1 or more)",
                    )
                ]
            )
    if args.agents is not None and args.starts is None:
        out["team.starts"] = None  # a new team size needs new starts (drawn from the seed)
    if args.starts is not None:
        try:
            given("team.starts", [int(x) for x in args.starts.split(",") if x.strip()], "--starts")
        except ValueError:
            raise InputError(
                [Problem("--starts", "", f"expected comma-separated vertex ids, got {args.starts!r}")]
            ) from None
    if args.output is not None:
        given("output.dir", str(args.output), "--output")
    if getattr(args, "backend", None) == "graph":
        given("scenario.world", "graph", "--backend")
    for item in getattr(args, "set", []):
        key, value = parse_setting(item)
        given(key, value, "--set")
    return out, origins


def parse_setting(item: str) -> tuple[str, Any]:
    """``KEY=VALUE`` with VALUE read as TOML (``10``, ``inf``, ``true``, ``"text"``, ``[1, 2]``).

    A value that is not TOML is taken as a plain string, so ``strategy.name=sebs`` works unquoted.
    """
    key, sep, raw = item.partition("=")
    key = key.strip()
    if not sep or not key or any(not part for part in key.split(".")):
        raise InputError([Problem("--set", item, "expected KEY=VALUE with a dotted scenario key")])
    try:
        return key, tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        return key, raw.strip()


if __name__ == "__main__":
    sys.exit(main())
