"""A corpus of malformed inputs and faults, each with the exit status and the words its one line must hold.

A case writes its files into a fresh folder (``scenario.toml`` from the grid unless it says otherwise),
then runs one ``patrol-sumo`` command there. ``expect`` must appear in the single ``error:`` line.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

GRID_TOML = """[scenario]
name = "case"
duration = 50.0
seed = 1
[graph]
source = "grid"
rows = 3
cols = 3
[team]
size = 2
[strategy]
name = "cr"
"""


@dataclass(frozen=True)
class Case:
    """One malformed input.

    Attributes:
        name: Test id.
        args: The command after ``patrol-sumo`` (``{dir}`` is the case folder).
        expect: Text the error line must contain (the key, the file name, what is wrong).
        files: Extra files, name -> text or bytes (``scenario.toml`` replaces the default).
        sets: ``--set`` values added to ``run``/``validate`` commands.
        status: Expected exit status (2: the user's input, 1: a fault of the system or SUMO).
        prepare: Called with the case folder before the command (for file-system faults).
    """

    name: str
    args: tuple[str, ...]
    expect: str
    files: dict[str, str | bytes] = field(default_factory=dict)
    sets: tuple[str, ...] = ()
    status: int = 2
    prepare: Callable[[Path], None] | None = None


def v(name: str, expect: str, *sets: str, files: dict[str, str | bytes] | None = None) -> Case:
    """A ``validate`` case with ``--set`` overrides."""
    return Case(name, ("validate", "{dir}"), expect, files or {}, sets)


def r(
    name: str, expect: str, *sets: str, files: dict[str, str | bytes] | None = None, status: int = 2
) -> Case:
    """A ``run`` case (20 s) with ``--set`` overrides."""
    return Case(name, ("run", "{dir}", "--duration", "20", "--no-progress", "--output", "{dir}/out"), expect,
                files or {}, sets, status)  # fmt: skip


def grid_edges(rows: int = 3, cols: int = 3) -> list[tuple[int, int]]:
    from patrol_sumo.graph import grid_graph

    return list(grid_graph(rows, cols).edges)


def replay_rows(skip: tuple[int, int] | None = None, value: str | None = None) -> str:
    edges = [e for e in grid_edges() if e != skip]
    rows = [f"{u},{w},{t},{value if value and (u, w) == (0, 1) else 7}" for u, w in edges for t in (0, 100)]
    return "from,to,time,travel_time\n" + "\n".join(rows) + "\n"


def replay(name: str, expect: str, table: str) -> Case:
    return v(name, expect, "dynamics.source=replay", "dynamics.file=times.csv", files={"times.csv": table})


def tt_rows(edit: Callable[[list[list[str]]], None] | None = None) -> str:
    """A complete travel-time table for the 3x3 grid (2 slots), changed by ``edit``."""
    rows = [[str(u), str(w), str(k), str(600 * k), f"2027-03-02T0{k}:00:00Z", "9", "8", "6"]
            for k in (0, 1) for u, w in grid_edges()]  # fmt: skip
    if edit is not None:
        edit(rows)
    head = "origin,destination,slot,time_s,departure_time,duration_s,static_duration_s,distance_m\n"
    return head + "\n".join(",".join(r) for r in rows) + "\n"


def _set(row: int, col: int, value: str) -> Callable[[list[list[str]]], None]:
    def edit(rows: list[list[str]]) -> None:
        rows[row][col] = value

    return edit


def tt(name: str, expect: str, table: str) -> Case:
    return v(name, expect, "dynamics.source=travel-times", "dynamics.file=tt.csv", files={"tt.csv": table})


def pois(name: str, expect: str, text: str | bytes) -> Case:
    body = '[graph]\nsource = "pois"\npois = "pois.csv"\n[vehicle]\ntype = "car"\n'
    return Case(name, ("validate", "{dir}"), expect, {"scenario.toml": body, "pois.csv": text})


def plan(name: str, expect: str, target: str, *extra: str) -> Case:
    """A ``plan`` case on the grid with ``--target`` and more options."""
    return Case(name, ("plan", "{dir}", "--target", target, "--no-progress", *extra), expect)


def _write(file: Path, text: str) -> None:
    file.parent.mkdir(parents=True, exist_ok=True)
    file.write_text(text, encoding="utf-8")


def sweep(name: str, expect: str, body: str, *extra: str) -> Case:
    return Case(name, ("sweep", "{dir}", "--dry-run", *extra), expect, {"sweep.toml": body})


SWEEP_HEAD = '[sweep]\nname = "s"\n'
PATROLLING_SIM_TOML = '[graph]\nsource = "patrolling_sim"\nfile = "map.graph"\n'
_VERTEX = "{v}\n{x}\n{y}\n1\n{to}\n{d}\n10\n"
#: A patrolling_sim map of two pairs of vertices that never meet.
DISCONNECTED_MAP = "4\n100\n100\n1.0\n0\n0\n\n" + "\n".join(
    _VERTEX.format(v=v, x=x, y=y, to=to, d=d)
    for v, x, y, to, d in ((0, 10, 10, 1, "E"), (1, 20, 10, 0, "W"), (2, 10, 50, 3, "E"), (3, 20, 50, 2, "W"))
)
#: A two-vertex map whose vertices reach each other.
CONNECTED_MAP = "2\n100\n100\n1.0\n0\n0\n\n" + "\n".join(
    _VERTEX.format(v=v, x=x, y=y, to=to, d=d) for v, x, y, to, d in ((0, 10, 10, 1, "E"), (1, 20, 10, 0, "W"))
)


def _a_scenario_here(d: Path) -> None:
    (d / "scenario.toml").write_text(GRID_TOML)


def _file_where_results_go(d: Path) -> None:
    (d / "out").mkdir()
    (d / "out" / "case").write_text("a file where the results folder should go")


def _output_is_a_file(d: Path) -> None:
    (d / "out").write_text("not a folder")


def _road_net(allow: str) -> Callable[[Path], None]:
    """A prepare step: ``net.net.xml``, two 200 m roads each way whose lane admits ``allow`` (netconvert)."""

    def build(d: Path) -> None:
        import subprocess

        from patrol_sumo.sumo_env import sumo_binary

        (d / "n.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="200" y="0"/>'
                                     '<node id="c" x="200" y="200"/></nodes>')  # fmt: skip
        roads = [("a", "b"), ("b", "a"), ("b", "c"), ("c", "b")]
        edges = "".join(f'<edge id="{u}{v}" from="{u}" to="{v}" allow="{allow}"/>' for u, v in roads)
        (d / "n.edg.xml").write_text(f"<edges>{edges}</edges>")
        subprocess.run([str(sumo_binary("netconvert")), "-n", str(d / "n.nod.xml"),
                        "-e", str(d / "n.edg.xml"), "--no-turnarounds.geometry", "false",
                        "--offset.disable-normalization", "true",
                        "-o", str(d / "net.net.xml")], check=True, capture_output=True)  # fmt: skip
        (d / "n.nod.xml").unlink()
        (d / "n.edg.xml").unlink()

    return build


def _red_light_net(d: Path) -> None:
    """A prepare step: ``net.net.xml``, a street a-b-c whose light at b is red for ever (netconvert)."""
    import re
    import subprocess

    from patrol_sumo.sumo_env import sumo_binary

    (d / "n.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="200" y="0" '
                                 'type="traffic_light"/><node id="c" x="400" y="0"/></nodes>')  # fmt: skip
    edges = "".join(f'<edge id="{u}{v}" from="{u}" to="{v}"/>' for u, v in ("ab", "ba", "bc", "cb"))
    (d / "n.edg.xml").write_text(f"<edges>{edges}</edges>")
    args = [str(sumo_binary("netconvert")), "-n", str(d / "n.nod.xml"), "-e", str(d / "n.edg.xml"),
            "--no-turnarounds.geometry", "false", "--offset.disable-normalization", "true"]  # fmt: skip
    subprocess.run([*args, "-o", str(d / "net.net.xml")], check=True, capture_output=True)
    links = re.search(r'<phase duration="[^"]*" state="([^"]*)"', (d / "net.net.xml").read_text()).group(1)  # type: ignore[union-attr]
    (d / "red.tll.xml").write_text(
        f'<tlLogics><tlLogic id="b" type="static" programID="0" offset="0">'
        f'<phase duration="99999" state="{"r" * len(links)}"/></tlLogic></tlLogics>'
    )
    subprocess.run([*args, "--tllogic-files", str(d / "red.tll.xml"), "-o", str(d / "net.net.xml")],
                   check=True, capture_output=True)  # fmt: skip
    for name in ("n.nod.xml", "n.edg.xml", "red.tll.xml"):
        (d / name).unlink()


ROAD_TOML = '[graph]\nsource = "sumo_net"\nnet = "net.net.xml"\npois = "pois.csv"\n[team]\nsize = 1\n'
ROAD_POIS = "name,x,y\nA,100,3\nB,197,100\n"


def road(name: str, expect: str, pois: str = ROAD_POIS, allow: str = "passenger", *sets: str) -> Case:
    """A ``validate`` case on a tiny real road network (built by netconvert before the command)."""
    files: dict[str, str | bytes] = {"scenario.toml": ROAD_TOML, "pois.csv": pois}
    return Case(name, ("validate", "{dir}"), expect, files, sets, prepare=_road_net(allow))


def sumocfg(
    name: str, expect: str, config: str, *sets: str, files: dict[str, str | bytes] | None = None
) -> Case:
    """A ``validate`` case whose scenario is built on a ``.sumocfg`` (``x.sumocfg``) on the tiny network."""
    toml = '[graph]\nsource = "sumo_net"\npois = "pois.csv"\n[sumo]\nconfig = "x.sumocfg"\n[team]\nsize = 1\n'
    body: dict[str, str | bytes] = {"scenario.toml": toml, "pois.csv": ROAD_POIS, "x.sumocfg": config}
    return Case(
        name, ("validate", "{dir}"), expect, body | (files or {}), sets, prepare=_road_net("passenger")
    )


def _cfg(inputs: str, time: str = "") -> str:
    return f"<configuration><input>{inputs}</input><time>{time}</time></configuration>\n"


#: a demand on the grid's built network (its roads are v{u}_v{v}), departing in the first minute
GRID_DEMAND = (
    '<routes><route id="r" edges="v0_v1 v1_v2"/>'
    + "".join(f'<vehicle id="c{k}" route="r" depart="{10 * k}"/>' for k in range(6))
    + "</routes>\n"
)


def bad_strategy(name: str, decide: str) -> str:
    """A plug-in strategy module whose ``decide`` returns ``decide`` (an expression of ``view``)."""
    return (
        "from patrol_sumo.strategies import STRATEGIES, Decision, Strategy\n\n\n"
        f'@STRATEGIES.register("{name}")\n'
        "class BrokenStrategy(Strategy):\n"
        '    summary = "broken on purpose"\n\n'
        "    def decide(self, view):\n"
        f"        return {decide}\n"
    )


def bad_belief(name: str, value: str) -> str:
    """A plug-in belief module that sets every edge's weight to ``value`` once it has observed a trip."""
    return (
        "from patrol_sumo.beliefs import BELIEFS, MatrixBelief\n\n\n"
        f'@BELIEFS.register("{name}")\n'
        "class BrokenBelief(MatrixBelief):\n"
        '    summary = "broken on purpose"\n\n'
        "    def observe(self, edge, weight, t, own):\n"
        "        w = self.weights(t).copy()\n"
        f"        w[w > 0] = {value}\n"
        "        self.set_weights(w)\n"
    )


def plugin(name: str, expect: str, kind: str, module: str, *more: str) -> Case:
    """A ``run`` of the grid with a plug-in (``plugin.py``) named as the strategy or belief."""
    args = ("run", "{dir}", "--duration", "60", "--no-progress", "--output", "{dir}/out",
            "--plugin", "{dir}/plugin.py", f"--{kind}", name, *more)  # fmt: skip
    return Case(name, args, expect, {"plugin.py": module})


#: A plug-in strategy that kills the SUMO process (traci's, a child of this one) at its fifth decision.
KILLS_SUMO = """import os, signal
from patrol_sumo.strategies import STRATEGIES, Decision, Strategy


@STRATEGIES.register("kills-sumo")
class KillsSumo(Strategy):
    summary = "kills SUMO mid-run"
    calls = 0

    def decide(self, view):
        KillsSumo.calls += 1
        if KillsSumo.calls == 5:
            me = os.getpid()
            with open(f"/proc/{me}/task/{me}/children") as fh:
                for pid in fh.read().split():
                    os.kill(int(pid), signal.SIGKILL)
        return Decision(view.neighbours[0])
"""


#: A plug-in strategy whose parameter class declares a default outside its own domain.
BAD_DEFAULT = """from dataclasses import dataclass
from typing import Annotated

from patrol_sumo.params import Range
from patrol_sumo.strategies import STRATEGIES, Strategy


@dataclass(frozen=True)
class BadParams:
    g: Annotated[float, Range(gt=0, lt=1)] = 5.0


@STRATEGIES.register("bad-default")
class BadDefault(Strategy):
    Params = BadParams
    summary = "a default outside its domain"

    def decide(self, view):
        raise AssertionError
"""


CASES: list[Case] = [
    # --- values that pass the type check but not the domain -----------------------------------
    v("duration-inf", "scenario.duration: expected a positive number, got inf", "scenario.duration=inf"),
    v("duration-negative", "scenario.duration: expected a positive number, got -5", "scenario.duration=-5"),
    v(
        "duration-text",
        "scenario.duration: expected a positive number, got 'long'",
        'scenario.duration="long"',
    ),
    v("seed-negative", "scenario.seed: expected an integer >= 0", "scenario.seed=-1"),
    v("seed-fraction", "scenario.seed: expected an integer >= 0, got 1.5", "scenario.seed=1.5"),
    v("grid-rows-zero", "graph.rows: expected an integer >= 1", "graph.rows=0"),
    v(
        "grid-one-vertex",
        "--set: graph.rows (graph): a 1x1 grid has one vertex",
        "graph.rows=1",
        "graph.cols=1",
    ),
    v("grid-spacing-zero", "graph.spacing: expected a positive number", "graph.spacing=0"),
    v("grid-origin-shape", "graph.origin: expected [x, y] in metres", "graph.origin=[1]"),
    v("team-size-negative", "team.size: expected an integer >= 0, got -1", "team.size=-1"),
    v(
        "baseline-graph-world",
        "team.size: a baseline (team.size = 0) is the scenario's traffic alone: the graph world has none",
        "team.size=0",
        "scenario.world=graph",
    ),
    v(
        "baseline-record-edges",
        "output.record_edges: a baseline (team.size = 0) has no agents whose beliefs to record",
        "team.size=0",
        "output.record_edges=[[0, 1]]",
    ),
    v("sumo-seed-text", "sumo.seed: expected an integer >= 0, got 'abc'", "sumo.seed=abc"),
    v("sumo-seed-negative", "sumo.seed: expected an integer >= 0, got -3", "sumo.seed=-3"),
    v("starts-count", "team.starts: has 1 entries but team.size is 2", "team.starts=[3]"),
    v("starts-duplicate", "team.starts: has vertex 3 more than once", "team.starts=[3, 3]"),
    v("starts-outside", "team.starts[1]: vertex 99 is not in the graph", "team.starts=[0, 99]"),
    v("strategy-unknown", "strategy.name: unknown strategy 'nope'", "strategy.name=nope"),
    v(
        "sebs-g1-negative",
        "strategy.params.g1: expected a number in (0, 1), got -1",
        "strategy.name=sebs",
        "strategy.params.g1=-1",
    ),  # fmt: skip
    v(
        "sebs-g2-zero",
        "strategy.params.g2: expected a positive number, got 0",
        "strategy.name=sebs",
        "strategy.params.g2=0",
    ),  # fmt: skip
    v(
        "cr-offset-nan",
        "strategy.params.start_offset: expected a number >= 0, got nan",
        "strategy.params.start_offset=nan",
    ),
    v("param-unknown", "strategy.params.speed: unknown parameter", "strategy.params.speed=3"),
    v(
        "decay-factor-2",
        "belief.params.factor: expected a number in (0, 1], got 2.0",
        "belief.name=decay",
        "belief.params.factor=2.0",
    ),  # fmt: skip
    v("belief-prior-kind", "belief.prior: expected one of 'free-flow', 'nominal'", 'belief.prior="guess"'),
    v("noise-negative", "belief.noise: expected a number >= 0", "belief.noise=-0.1"),
    v("loss-two", "comms.loss: expected a probability in [0, 1], got 2", "comms.loss=2"),
    v("latency-negative", "comms.latency: expected a number >= 0", "comms.latency=-1"),
    v("range-negative", "comms.range: expected a number >= 0", "comms.range=-1"),
    v("max-speed-inf", "vehicle.max_speed: expected a positive number, got inf", "vehicle.max_speed=inf"),
    v("vehicle-type", "vehicle.type: expected one of car, robot, got 'boat'", "vehicle.type=boat"),
    v("step-zero", "sumo.step_length: expected a step between 0.001 and 10 s", "sumo.step_length=0"),
    v(
        "teleport-nan",
        "sumo.time_to_teleport: expected a finite number, got nan",
        "sumo.time_to_teleport=nan",
    ),
    v("interval-zero", "output.idleness_interval: expected a positive number", "output.idleness_interval=0"),
    v(
        "record-not-edge",
        "output.record_edges[0]: [0, 8] is not a patrol edge",
        "output.record_edges=[[0, 8]]",
    ),
    v("unknown-section", "--set: weather.rain (weather): unknown section", "weather.rain=1"),
    v("unknown-key", "team.colour: unknown key 'colour' (allowed: size, starts)", "team.colour=red"),
    v("dynamics-unknown", "dynamics.source: expected one of", "dynamics.source=rain"),
    v(
        "blockages-resolution-zero",
        "dynamics.resolution: expected a positive number, got 0",
        "dynamics.source=blockages",
        "dynamics.resolution=0",
    ),  # fmt: skip
    v(
        "blocked-factor-zero",
        "dynamics.blocked_factor: expected a number in (0, 1], got 0",
        "dynamics.source=blockages",
        "dynamics.blocked_factor=0",
    ),  # fmt: skip
    v(
        "blocked-max-below-min",
        "dynamics.blocked_max: 100 is below blocked_min (200)",
        "dynamics.source=blockages",
        "dynamics.blocked_max=100",
    ),  # fmt: skip
    v(
        "closure-factor-zero",
        "dynamics.factor: expected a positive number, got 0",
        "dynamics.source=closures",
        "dynamics.edges=[[0, 1]]",
        "dynamics.factor=0",
    ),  # fmt: skip
    v(
        "fast-walk-floor",
        "dynamics.floor: expected a number in (0, 1], got 0",
        "dynamics.source=fast-walk",
        "dynamics.floor=0",
    ),  # fmt: skip
    v(
        "smooth-momentum",
        "dynamics.momentum: expected a number in [0, 1), got 1",
        "dynamics.source=smooth-walk",
        "dynamics.momentum=1",
    ),  # fmt: skip
    v(
        "traffic-period",
        "dynamics.period: expected a positive number, got 0",
        "dynamics.source=traffic",
        "dynamics.period=0",
    ),  # fmt: skip
    # --- files that are not what they claim ------------------------------------------------
    Case(
        "scenario-not-utf8",
        ("validate", "{dir}"),
        "scenario.toml: not UTF-8 text",
        {"scenario.toml": b"\xff\xfe[x]"},
    ),
    Case(
        "scenario-binary",
        ("validate", "{dir}"),
        "scenario.toml: a binary file",
        {"scenario.toml": b"\x00\x01\x02"},
    ),
    Case(
        "scenario-bad-toml",
        ("validate", "{dir}"),
        "scenario.toml: not valid TOML",
        {"scenario.toml": "[graph\n"},
    ),
    Case(
        "scenario-missing", ("validate", "{dir}/nowhere"), "expected a scenario folder holding scenario.toml"
    ),
    Case(
        "graph-file-missing",
        ("validate", "{dir}"),
        "graph.file: file not found: map.graph",
        {"scenario.toml": PATROLLING_SIM_TOML},
    ),  # fmt: skip
    Case(
        "graph-not-utf8",
        ("validate", "{dir}"),
        "map.graph: not UTF-8 text",
        {"scenario.toml": PATROLLING_SIM_TOML, "map.graph": b"2\n\xff\xff"},
    ),  # fmt: skip
    Case(
        "graph-short",
        ("validate", "{dir}"),
        "map.graph: file ends early",
        {"scenario.toml": PATROLLING_SIM_TOML, "map.graph": "3\n10 10 0.1 0 0\n0 1 1 1\n"},
    ),  # fmt: skip
    pois("pois-not-utf8", "pois.csv: not UTF-8 text", b"id,lat,lon\n0,\xff,1\n"),
    pois("pois-one", "pois.csv: 1 POI: a patrol needs at least 2", "id,name,lat,lon\n0,A,51.45,-2.6\n"),
    pois(
        "pois-duplicate",
        "pois.csv: line 3: the same place as line 2",
        "id,name,lat,lon\n0,A,51.45,-2.6\n1,B,51.45,-2.6\n2,C,51.46,-2.5\n",
    ),  # fmt: skip
    pois(
        "pois-nan",
        "pois.csv: line 3: coordinates must be finite",
        "id,name,lat,lon\n0,A,51.45,-2.6\n1,B,nan,-2.5\n",
    ),
    pois(
        "pois-out-of-range",
        "pois.csv: line 3: lat 95.0 / lon -2.5 out of range",
        "id,name,lat,lon\n0,A,51.45,-2.6\n1,B,95,-2.5\n",
    ),  # fmt: skip
    pois("pois-columns", "pois.csv: expected columns x,y", "id,name,north,east\n0,A,1,2\n1,B,3,4\n"),
    # --- data tables, opened by validate ------------------------------------------------------
    replay("replay-missing-column", "times.csv: time: missing column", "from,to,travel_time\n0,1,7\n"),
    replay(
        "replay-nan",
        "times.csv: travel_time: row 2: expected a positive travel time in seconds, got 'nan'",
        replay_rows(value="nan"),
    ),
    replay(
        "replay-names",
        "times.csv: from: row 2: expected a vertex id, got 'A'",
        "from,to,time,travel_time\nA,B,0,7\n",
    ),  # fmt: skip
    replay(
        "replay-duplicate", "times.csv: time: 0->1 at time 0 appears twice", replay_rows() + "0,1,0,9\n"
    ),  # fmt: skip
    replay(
        "replay-not-edge",
        "times.csv: from,to: not patrol edges of the graph: [(0, 8)]",
        replay_rows() + "0,8,0,7\n",
    ),
    replay(
        "replay-missing-edge",
        "times.csv: from,to: 1 patrol edges have no rows, e.g. 0->1",
        replay_rows(skip=(0, 1)),
    ),
    replay(
        "replay-first-time",
        "times.csv: time: expected the first time to be 0, got 5",
        replay_rows().replace(",0,7\n", ",5,7\n"),
    ),  # fmt: skip
    replay(
        "replay-negative-time",
        "times.csv: travel_time: row 2: expected a positive travel time",
        "from,to,time,travel_time\n0,1,0,-7\n",
    ),  # fmt: skip
    v(
        "profile-not-parquet",
        "profile.parquet: cannot read a profile",
        "dynamics.source=file",
        "dynamics.file=profile.parquet",
        files={"profile.parquet": "junk"},
    ),  # fmt: skip
    v(
        "travel-times-not-a-table",
        "tt.csv",
        "dynamics.source=travel-times",
        "dynamics.file=tt.csv",
        files={"tt.csv": "a,b\n1,2\n"},
    ),  # fmt: skip
    tt(
        "tt-names",
        "tt.csv: origin: row 2: expected an id (an integer >= 0), got 'A'",
        tt_rows(_set(0, 0, "A")),
    ),
    tt("tt-nan", "tt.csv: duration_s: row 3: expected a positive finite number", tt_rows(_set(1, 5, "nan"))),
    tt(
        "tt-start",
        "tt.csv: time_s: slot times must start at 0",
        tt_rows(lambda rows: [r.__setitem__(3, str(int(r[3]) + 5)) for r in rows]),
    ),
    tt(
        "tt-duplicate",
        "tt.csv: slot: an edge has two rows for the same slot",
        tt_rows(lambda rows: rows.append(list(rows[0]))),
    ),
    tt(
        "tt-not-edge",
        "tt.csv: origin,destination: not patrol edges of the graph: [(0, 8)]",
        tt_rows(lambda rows: rows.append(["0", "8", "0", "0", "x", "9", "8", "6"])),
    ),  # fmt: skip
    tt("tt-missing-slot", "tt.csv: slot: 1 edge-slots missing", tt_rows(lambda rows: rows.pop())),
    # --- sweeps -------------------------------------------------------------------------------
    sweep(
        "sweep-fixed-3",
        "sweep.toml: fixed: expected a table of scenario keys, got 3",
        "fixed = 3\n" + SWEEP_HEAD + '[factors]\n"team.size" = [1, 2]\n',
    ),  # fmt: skip
    sweep(
        "sweep-scenario-5",
        "sweep.toml: factors.scenario: expected a non-empty list, got 5",
        SWEEP_HEAD + "[factors]\nscenario = 5\n",
    ),  # fmt: skip
    sweep(
        "sweep-start-set-0",
        "sweep.toml: factors.start_set: expected start sets 1, 2, …, got 0",
        SWEEP_HEAD + "[factors]\nstart_set = [0]\n",
    ),  # fmt: skip
    sweep(
        "sweep-exclude-unknown",
        "sweep.toml: exclude[0].team.sise: not a factor",
        SWEEP_HEAD + '[factors]\n"team.size" = [1, 2]\n[[exclude]]\n"team.sise" = 1\n',
    ),  # fmt: skip
    sweep(
        "sweep-jobs-0",
        "--jobs/-j: expected an integer >= 1, got 0",
        SWEEP_HEAD + '[factors]\n"team.size" = [1]\n',
        "--jobs",
        "0",
    ),  # fmt: skip
    sweep(
        "sweep-bad-run",
        "team.size: expected an integer >= 0, got -1 (in the run team.size=-1)",
        SWEEP_HEAD + '[factors]\n"team.size" = [2, -1]\n',
    ),  # fmt: skip
    Case(
        "sweep-not-utf8",
        ("sweep", "{dir}", "--dry-run"),
        "sweep.toml: not UTF-8 text",
        {"sweep.toml": b"\xff"},
    ),
    # --- command-line values ------------------------------------------------------------------
    r("cli-duration-inf", "scenario.duration: expected a positive number, got inf", "scenario.duration=inf"),
    Case(
        "cli-agents-negative",
        ("run", "{dir}", "--agents", "-1", "--no-progress"),
        "team.size: expected an integer >= 0",
    ),
    Case(
        "cli-agents-0-strategy",
        ("run", "{dir}", "--agents", "0", "--strategy", "sebs", "--no-progress"),
        "--agents: 0: runs the scenario's traffic alone (a baseline): --strategy sebs has no team to patrol",
    ),
    Case(
        "cli-starts-text",
        ("run", "{dir}", "--starts", "a,b", "--no-progress"),
        "--starts: expected comma-separated",
    ),
    Case("cli-set-junk", ("validate", "{dir}", "--set", "junk"), "--set: junk: expected KEY=VALUE"),
    Case(
        "cli-plugin-missing",
        ("validate", "{dir}", "--plugin", "no_such_plugin_module"),
        "--plugin: no_such_plugin_module: cannot import",
    ),  # fmt: skip
    # --- a file where a folder must be: the user's input (exit 2) ---------------------------------
    Case(
        "output-is-a-file",
        ("run", "{dir}", "--duration", "20", "--no-progress", "--output", "{dir}/out"),
        "out/case: a path component is a file",
        prepare=_output_is_a_file,
    ),  # fmt: skip
    Case(
        "results-name-is-a-file",
        ("run", "{dir}", "--duration", "20", "--no-progress", "--output", "{dir}/out"),
        "out/case: is a file: expected a folder",
        prepare=_file_where_results_go,
    ),  # fmt: skip
    r(  # the user's options: their input, exit status 2
        "sumo-extra-args",
        "sumo.extra_args: SUMO rejected its options",
        'sumo.extra_args=["--bogus"]',
    ),
    Case(  # traci shows SUMO's own words too (its stderr), named where the options were given
        "sumo-extra-args-traci",
        ("run", "{dir}", "--duration", "20", "--no-progress", "--output", "{dir}/out", "--backend", "traci"),
        "--set: sumo.extra_args: SUMO rejected its options ['--bogus']: Error: On processing option",
        sets=('sumo.extra_args=["--bogus"]',),
    ),  # fmt: skip
    r(
        "sumo-route-file",
        "sumo.route_files[0]: SUMO rejected bad.rou.xml",
        'sumo.route_files=["bad.rou.xml"]',
        files={"bad.rou.xml": "<routes><vehicle id='x' route='nope' depart='0'/></routes>\n"},
    ),  # fmt: skip
    v(
        "closure-not-an-edge",
        "--set: dynamics.edges: [0, 7]: not patrol edges (an edge joins two neighbours, e.g. [0, 1])",
        "dynamics.source=closures",
        "dynamics.edges=[[0, 7]]",
    ),
    # --- a user's own SUMO scenario ------------------------------------------------------------
    sumocfg(
        "sumocfg-missing-file",
        "x.sumocfg: route-files: file not found: rush.rou.xml",
        _cfg('<net-file value="net.net.xml"/><route-files value="rush.rou.xml"/>'),
    ),
    sumocfg(
        "sumocfg-not-found", "sumo.config: file not found: nope.sumocfg", "", 'sumo.config="nope.sumocfg"'
    ),
    sumocfg("sumocfg-not-xml", "x.sumocfg: not a SUMO configuration (XML)", "<configuration><input>"),
    sumocfg(
        "sumocfg-end-before-begin",
        "x.sumocfg: end: 600 s is not after the begin (3600 s)",
        _cfg('<net-file value="net.net.xml"/>', '<begin value="3600"/><end value="600"/>'),
    ),
    sumocfg(
        "sumocfg-begin-text",
        "x.sumocfg: begin: expected seconds >= 0 or HH:MM:SS, got 'dawn'",
        _cfg('<net-file value="net.net.xml"/>', '<begin value="dawn"/>'),
    ),
    v(
        "sumocfg-network-for-a-grid",
        'graph.source: sumo.config x.sumocfg names a network: expected source = "sumo_net"',
        'sumo.config="x.sumocfg"',
        files={"x.sumocfg": _cfg('<net-file value="net.net.xml"/>'), "net.net.xml": "<net/>"},
    ),
    road(
        "net-no-road-for-class", "no road allows the patrol's vehicle class 'passenger'", allow="pedestrian"
    ),
    road(
        "pois-outside-network", "B: (5000, 5000) is outside the network", "name,x,y\nA,100,3\nB,5000,5000\n"
    ),
    road(
        "pois-too-many",
        "graph.pois: 40 POIs need as many roads; the network has 4",
        ROAD_POIS,
        "passenger",
        "graph.pois=40",
    ),  # fmt: skip
    road(
        "vclass-unknown",
        "vehicle.vclass: 'boat' is not a SUMO vehicle class",
        ROAD_POIS,
        "passenger",
        "vehicle.vclass=boat",
    ),  # fmt: skip
    v(
        "begin-after-demand",
        "scenario.begin: 00:10:00 is after the last departure of demand.rou.xml (00:00:50",
        "scenario.begin=600",
        'sumo.route_files=["demand.rou.xml"]',
        files={"demand.rou.xml": GRID_DEMAND},
    ),
    v(
        "demand-for-another-network",
        "sumo.route_files[0]: demand.rou.xml names 2 roads that the patrol graph's network lacks (e.g. 'e1'",
        'sumo.route_files=["demand.rou.xml"]',
        files={"demand.rou.xml": GRID_DEMAND.replace("v0_v1 v1_v2", "e1 e2")},
    ),
    v(
        "demand-not-xml",
        "sumo.route_files[0]: ",
        'sumo.route_files=["demand.rou.xml"]',
        files={"demand.rou.xml": "<routes><vehicle"},
    ),
    v(
        "extra-args-begin",
        "sumo.extra_args: sets --begin: the run's time window is scenario.begin",
        'sumo.extra_args=["--begin", "25200"]',
    ),  # fmt: skip
    v("extra-args-end", "sumo.extra_args: sets -e:", 'sumo.extra_args=["-e", "900"]'),
    v(
        "begin-not-a-time",
        "scenario.begin: expected seconds >= 0 or 'HH:MM' / 'HH:MM:SS', got '7am'",
        'scenario.begin="7am"',
    ),  # fmt: skip
    v("begin-negative", "scenario.begin: expected seconds >= 0", "scenario.begin=-5"),
    v(
        "traffic-volume-column",
        "volume.csv: multiplier: missing column",
        "dynamics.source=traffic",
        'dynamics.volume="volume.csv"',
        files={"volume.csv": "hhmm,level\n07:00,1.2\n"},
    ),
    v(
        "traffic-volume-value",
        "volume.csv: line 3: expected a time of day and a positive multiplier",
        "dynamics.source=traffic",
        'dynamics.volume="volume.csv"',
        files={"volume.csv": "hhmm,multiplier\n07:00,1.2\n08:00,-1\n"},
    ),
    sumocfg(
        "sumocfg-seed-text",
        "x.sumocfg: seed: expected an integer >= 0, got 'lucky'",
        '<configuration><input><net-file value="net.net.xml"/></input>'
        '<random_number><seed value="lucky"/></random_number></configuration>\n',
    ),
    Case(
        "driven-prior-undrivable",
        ("run", "{dir}", "--duration", "20", "--no-progress", "--output", "{dir}/out"),
        'belief.prior: "driven": 2 of 2 patrol edges could not be driven in SUMO with no other traffic',
        {"scenario.toml": ROAD_TOML, "pois.csv": "name,x,y\nA,60,-3\nB,340,-3\n"},
        prepare=_red_light_net,
    ),
    Case(
        "import-sumo-no-network",
        ("import-sumo", "{dir}/x.sumocfg", "{dir}/out"),
        "x.sumocfg: net-file: missing: the configuration names no network",
        {"x.sumocfg": _cfg("")},
    ),
    # --- plug-ins that break their contract as the run goes -------------------------------------
    plugin(
        "plugin-strategy-far",
        "strategy BrokenStrategy (plugin.py) at t = 0 s, agent 0 at vertex 6: chose vertex 8, not a "
        "neighbour of vertex 6 (its neighbours: [3, 7])",
        "strategy",
        bad_strategy("plugin-strategy-far", "Decision(8 if view.vertex != 8 else 0)"),
        "--starts",
        "6,2",
    ),  # fmt: skip
    plugin(
        "plugin-strategy-stays",
        "chose to stay at vertex 6: expected one of its neighbours [3, 7]",
        "strategy",
        bad_strategy("plugin-strategy-stays", "Decision(view.vertex)"),
        "--starts",
        "6,2",
    ),  # fmt: skip
    plugin(
        "plugin-strategy-none",
        "strategy BrokenStrategy (plugin.py) at t = 0 s, agent 0 at vertex 6: decide returned NoneType: "
        "expected a Decision(target, messages)",
        "strategy",
        bad_strategy("plugin-strategy-none", "None"),
        "--starts",
        "6,2",
    ),  # fmt: skip
    plugin(
        "plugin-strategy-raises",
        "raised ZeroDivisionError: division by zero (at plugin.py:9)",
        "strategy",
        bad_strategy("plugin-strategy-raises", "1 / 0"),
    ),
    *(
        plugin(
            f"plugin-belief-{label}",
            "belief BrokenBelief (plugin.py) at t = 8 s, agent 0 at vertex 7: handed the strategy weight "
            f"{shown} for edge (0, 1) (and 23 more edges): expected finite, positive trip times",
            "belief",
            bad_belief(f"plugin-belief-{label}", value),
            "--starts",
            "6,2",
        )  # fmt: skip
        for label, value, shown in (
            ("nan", "float('nan')", "nan"),
            ("negative", "-1.0", "-1.0"),
            ("zero", "0.0", "0.0"),
            ("inf", "float('inf')", "inf"),
        )
    ),
    Case(
        "sweep-not-a-table",
        ("sweep", "{dir}", "--dry-run"),
        "sweep.toml: sweep: expected a [sweep] table (name, scenarios, …), got 3",
        {"sweep.toml": 'sweep = 3\n[factors]\n"team.size" = [1]\n'},
        prepare=_a_scenario_here,
    ),
    Case(
        "sweep-parts-not-tables",
        ("sweep", "{dir}", "--dry-run"),
        "sweep.toml: part: expected [[part]] tables",
        {"sweep.toml": "part = 3\n"},
        prepare=_a_scenario_here,
    ),
    sweep(
        "sweep-exclude-matches-nothing",
        "sweep.toml: exclude[0].strategy.name: 'sebz' matches no run: not a value of the factor",
        SWEEP_HEAD + '[factors]\n"strategy.name" = ["cr", "sebs"]\n[[exclude]]\n"strategy.name" = "sebz"\n',
    ),
    sweep(
        "sweep-factor-typo-once",
        "sweep.toml: factors.strategy.name: unknown strategy 'sebz' (known: ",
        SWEEP_HEAD
        + '[factors]\n"strategy.name" = ["sebz"]\n"team.size" = [1, 2]\n"scenario.seed" = [1, 2]\n',
    ),
    Case(
        "plugin-default-outside-its-domain",
        ("validate", "{dir}", "--plugin", "{dir}/plugin.py", "--set", "strategy.name=bad-default"),
        "strategy.params.g: the default of BadParams.g, 5.0, is not a number in (0, 1): its parameter class",
        {"plugin.py": BAD_DEFAULT},
    ),
    Case(
        "sumo-killed-mid-run-traci",
        (
            "run",
            "{dir}",
            "--duration",
            "200",
            "--no-progress",
            "--output",
            "{dir}/out",
            "--backend",
            "traci",
            "--plugin",
            "{dir}/plugin.py",
            "--strategy",
            "kills-sumo",
        ),
        "SUMO stopped at t = ",
        {"plugin.py": KILLS_SUMO},
        status=1,
    ),  # fmt: skip
    Case(
        "report-corrupt",
        ("report", "{dir}"),
        "runs.parquet: not a readable runs table",
        {"runs.parquet": "junk"},
    ),
    plan(
        "plan-unknown-metric",
        "--target: idleness<=300: unknown metric 'idleness': expected one of",
        "idleness<=300",
    ),
    plan("plan-share-as-a-ceiling", "a share of vertices is better higher", "share_within:60<=0.9"),
    plan("plan-teams-malformed", "--teams: 1-8: expected LO..HI", "mean_idleness<=30", "--teams", "1-8"),
    plan(
        "plan-teams-empty",
        "--teams: 5..2: an empty range: HI 2 is below LO 5",
        "mean_idleness<=30",
        "--teams",
        "5..2",
    ),
    plan("plan-teams-zero", "--teams: 0..4: expected LO >= 1", "mean_idleness<=30", "--teams", "0..4"),
    plan(
        "plan-confidence-one",
        "--confidence: 1.0: expected a confidence in (0, 1)",
        "mean_idleness<=30",
        "--confidence",
        "1",
    ),
    plan(
        "plan-one-replication",
        "--replications: 1: expected 2 or more",
        "mean_idleness<=30",
        "--replications",
        "1",
    ),
    plan(
        "plan-unknown-strategy",
        "--strategies: strategy.name: unknown strategy 'sebz'",
        "mean_idleness<=30",
        "--strategies",
        "sebs,sebz",
    ),
    # a target out of reach: the plan runs, then says the best bound reached (its outputs go beside the case)
    plan(
        "plan-out-of-reach",
        "no team of 1..2 cars (cr) keeps mean_idleness <= 0.5 s with 95 % confidence: the "
        "best upper bound reached is ",
        "mean_idleness<=0.5",
        "--teams",
        "1..2",
        "--replications",
        "2",
        "--jobs",
        "1",
        "--output",
        "{dir}-plan",
    ),
    Case("example-unknown", ("example", "nowhere"), "example: nowhere: is not an example: expected one of "),
    Case(
        "example-into-an-existing-folder", ("example", "grid", "{dir}"), ": already exists: give a new folder"
    ),
    # a map's own problem is named at the map file, not at scenario.toml's graph table
    Case(
        "graph-disconnected-map",
        ("validate", "{dir}"),
        "map.graph: the patrol graph is not connected (2 parts; the smallest holds vertices 0, 1)",
        {"scenario.toml": PATROLLING_SIM_TOML + "[team]\nsize = 2\n", "map.graph": DISCONNECTED_MAP},
    ),
    Case(
        "import-map-outdir-is-a-file",
        ("import-map", "{dir}/map.graph", "{dir}/afile"),
        "afile: a path component is a file, not a folder",
        {"map.graph": CONNECTED_MAP, "afile": "a file"},
    ),
    Case(
        "strategy-unknown-plugin-hint",
        ("run", "{dir}", "--strategy", "announce", "--no-progress"),
        "a plug-in's is known once it is imported: --plugin FILE.py or MODULE, or [sweep] plugins)",
    ),
    sweep(
        "sweep-plugin-file-from-its-folder",
        "sweep.plugins[0]: ../announce.py: file not found (looked for ",
        '[sweep]\nname = "s"\nplugins = ["../announce.py"]\n[factors]\n"team.size" = [1, 2]\n',
    ),
    sweep(
        "sweep-unknown-parameter-named",
        "unknown parameter 'facter' (known: ",
        SWEEP_HEAD + '[factors]\ndynamics = [{ source = "blockages", facter = 2 }]\n',
    ),
    sweep(
        "sweep-fixed-param-of-one-strategy",
        "give one strategy's or belief's parameter a [[part]] of its own",
        SWEEP_HEAD + '[factors]\n"strategy.name" = ["cr", "sebs"]\n[fixed]\n"strategy.params.g1" = 0.2\n',
    ),
    Case(
        "dynamics-unknown-plugin-hint",
        ("validate", "{dir}", "--set", "dynamics.source=rush-edges"),
        "got 'rush-edges'; a plug-in's is known once it is imported: --plugin FILE.py or MODULE",
    ),
    Case(
        "validate-sweep-with-set",
        ("validate", "{dir}/study", "--set", "team.size=3"),
        "--set: team.size: applies to a scenario folder; ",
        prepare=lambda d: _write(
            d / "study" / "sweep.toml", SWEEP_HEAD + 'scenarios = [".."]\n[factors]\n"team.size" = [1, 2]\n'
        ),
    ),
    Case(
        "diagnose-pilot-too-short",
        (
            "diagnose",
            "{dir}",
            "--duration",
            "30",
            "--set",
            "dynamics.source=blockages",
            "--set",
            "scenario.duration=2500",
            "--no-progress",
        ),  # fmt: skip
        "--duration: 30: a pilot of 30 s let the team drive 1 of the 3 patrol edges it drove twice (at least "
        "half must be, for their revisit interval); at its 4 trips it needs about 100 s: give --duration 100",
    ),
    Case(
        "diagnose-no-team",
        ("diagnose", "{dir}", "--set", "team.size=0", "--set", "dynamics.source=blockages"),
        "--set: team.size: 0: a diagnosis needs a team to drive the pilot",
    ),
    Case(
        "diagnose-duration-zero",
        ("diagnose", "{dir}", "--duration", "0"),
        "--duration: expected a positive number, got 0.0",
    ),
    Case(
        "train-plugin-missing",
        ("train", "{dir}", "--out", "{dir}/w.json", "--plugin", "no_such_plugin_module"),
        "--plugin: no_such_plugin_module: cannot import",
    ),
]
