"""Users' own SUMO scenarios, built with SUMO's tools, for the tests that a run keeps them as set.

Each builder writes a network (netgenerate), its demand (randomTrips, a route file with flows, an
additional file with a bus line) and a ``.sumocfg`` into a folder and returns the configuration:

- ``jam_config``: a 3 x 3 grid with priority junctions and too much demand; the configuration
  leaves ``time-to-teleport`` unset, so SUMO teleports the vehicles stuck for 300 s;
- ``seeded_config``: a grid whose demand is a route file of flows and random trips, with drivers
  that dawdle, and a configuration ``seed`` (the results change with it);
- ``bus_config``: a grid with traffic lights from 07:00 whose buses, a timetable and a flow, and
  a walking person come from an additional file, beside the cars of its route file.
"""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from patrol_sumo.sumo_env import sumo_binary, sumo_home

BUS_BEGIN, BUS_END = 25200, 26100  # 07:00-07:15
#: The bus timetable's departures (s of the day): two before the window, four inside it, one after.
BUS_TIMES = (25000, 25150, 25230, 25500, 25800, 26050, 26200)
BUS_FLOW = (25260, 26100, 180)  # a flow of buses: begin, end, period (s)


def grid_net(folder: Path, *, number: int = 3, length: float = 150.0, lights: bool = False) -> Path:
    """A two-way grid of one-lane roads with U-turns everywhere (netgenerate)."""
    net = folder / "grid.net.xml"
    subprocess.run(
        [str(sumo_binary("netgenerate")), "--grid", "--grid.number", str(number),
         "--grid.length", f"{length:g}", "--default.lanenumber", "1", "--default.speed", "13.89",
         "--no-turnarounds.geometry", "false", *(["-j", "traffic_light"] if lights else []),
         "--no-warnings", "true", "-o", str(net)],
        check=True, capture_output=True,
    )  # fmt: skip
    return net


def random_trips(net: Path, out: Path, *, begin: float, end: float, period: float, seed: int) -> Path:
    """randomTrips' trips on ``net`` (SUMO routes them when they depart)."""
    subprocess.run(
        [sys.executable, str(sumo_home() / "tools" / "randomTrips.py"), "-n", str(net), "-b", f"{begin:g}",
         "-e", f"{end:g}", "-p", f"{period:g}", "--seed", str(seed), "--prefix", out.stem.split(".")[0],
         "--vehicle-class", "passenger", "--fringe-factor", "5", "-o", str(out)],
        check=True, capture_output=True, cwd=out.parent,
    )  # fmt: skip
    return out


def _config(folder: Path, name: str, inputs: dict[str, str], extra: str = "") -> Path:
    lines = "\n".join(f'        <{k} value="{v}"/>' for k, v in inputs.items())
    path = folder / name
    path.write_text(
        f"""<configuration>
    <input>
{lines}
    </input>
{extra}
    <output>
        <tripinfo-output value="tripinfo.xml"/>
    </output>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
""",
        encoding="utf-8",
    )
    return path


def jam_config(folder: Path) -> Path:
    """Too much demand on a small grid of priority junctions; teleports at SUMO's default 300 s."""
    folder.mkdir(parents=True, exist_ok=True)
    net = grid_net(folder)
    random_trips(net, folder / "jam.trips.xml", begin=0, end=900, period=0.4, seed=3)
    return _config(
        folder,
        "jam.sumocfg",
        {"net-file": "grid.net.xml", "route-files": "jam.trips.xml"},
        '    <time>\n        <begin value="0"/>\n        <end value="900"/>\n    </time>',
    )


def seeded_config(folder: Path) -> Path:
    """Flows and random trips whose drivers dawdle (SUMO's default sigma), with a configuration seed.

    Its flows (sorted by their begin, as SUMO requires) depart 67, 12 and 20 vehicles by three rules.
    """
    folder.mkdir(parents=True, exist_ok=True)
    net = grid_net(folder, number=4)
    random_trips(net, folder / "cars.trips.xml", begin=0, end=600, period=2.0, seed=5)
    (folder / "flows.rou.xml").write_text(
        """<routes>
    <flow id="east" begin="0" end="600" vehsPerHour="400" from="A0B0" to="C0D0" departSpeed="max"/>
    <flow id="few" begin="0" end="600" number="12" from="A3B3" to="C3D3"/>
    <flow id="north" begin="100" end="500" period="20" from="D0D1" to="D2D3"/>
</routes>
""",
        encoding="utf-8",
    )
    return _config(
        folder,
        "seeded.sumocfg",
        {"net-file": "grid.net.xml", "route-files": "cars.trips.xml,flows.rou.xml"},
        '    <time>\n        <begin value="0"/>\n        <end value="600"/>\n    </time>\n'
        '    <random_number>\n        <seed value="121294"/>\n    </random_number>',
    )


def bus_config(folder: Path) -> Path:
    """A grid with lights from 07:00: cars in a route file, buses and a walker in an additional file."""
    folder.mkdir(parents=True, exist_ok=True)
    net = grid_net(folder, number=4, lights=True)
    random_trips(net, folder / "cars.trips.xml", begin=BUS_BEGIN, end=BUS_END, period=4.0, seed=7)
    route = "A0B0 B0C0 C0D0 D0D1 D1D2"
    timetable = "\n".join(
        f'    <vehicle id="bus1.{i}" type="bus" depart="{t}" line="1" route="line1">\n'
        f'        <stop busStop="stopB0" duration="20"/>\n    </vehicle>'
        for i, t in enumerate(BUS_TIMES)
    )
    begin, end, period = BUS_FLOW
    (folder / "buses.add.xml").write_text(
        f"""<additional>
    <vType id="bus" vClass="bus"/>
    <busStop id="stopB0" lane="B0C0_0" startPos="40" endPos="70"/>
    <route id="line1" edges="{route}"/>
{timetable}
    <flow id="line2" type="bus" begin="{begin}" end="{end}" period="{period}" line="2" route="line1">
        <stop busStop="stopB0" duration="15"/>
    </flow>
    <person id="walker" depart="{BUS_BEGIN + 30}">
        <walk edges="A1B1 B1C1"/>
    </person>
</additional>
""",
        encoding="utf-8",
    )
    return _config(
        folder,
        "bus.sumocfg",
        {"net-file": "grid.net.xml", "route-files": "cars.trips.xml", "additional-files": "buses.add.xml"},
        f'    <time>\n        <begin value="{BUS_BEGIN}"/>\n        <end value="{BUS_END}"/>\n    </time>',
    )


def sumo_alone(config: Path, begin: float, end: float, out: Path) -> dict[str, float]:
    """SUMO alone on ``config`` over ``[begin, end]``: the four traffic figures a baseline run reports.

    ``departed``: vehicles inserted; ``arrived`` and ``mean_travel_time``: the vehicles whose trips
    ended (SUMO's trip records); ``teleports``: SUMO's count.
    """
    stats, trips = out / "statistics.xml", out / "alone.tripinfo.xml"
    subprocess.run(
        [str(sumo_binary("sumo")), "-c", str(config), "--begin", f"{begin:g}", "--end", f"{end:g}",
         "--output-prefix", "", "--statistic-output", str(stats), "--tripinfo-output", str(trips),
         "--no-warnings", "true"],
        check=True, capture_output=True, cwd=out,
    )  # fmt: skip
    root = ET.parse(stats).getroot()
    durations = [float(t.get("duration", "nan")) for t in ET.parse(trips).getroot().iter("tripinfo")]
    return {
        "traffic_departed": int(root.find("vehicles").get("inserted")),  # type: ignore[union-attr]
        "traffic_arrived": len(durations),
        "traffic_teleports": int(root.find("teleports").get("total")),  # type: ignore[union-attr]
        "traffic_mean_travel_time": sum(durations) / len(durations) if durations else None,  # type: ignore[dict-item]
    }


def patrol_folder(folder: Path, config: Path, name: str, *, team: int = 2, seed: int = 3) -> Path:
    """A scenario folder that patrols ``config`` as it is: 6 POIs spread on its roads, SEBS."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "scenario.toml").write_text(
        f'[scenario]\nname = "{name}"\nseed = {seed}\n[graph]\nsource = "sumo_net"\npois = 6\n'
        f'[sumo]\nconfig = "{config}"\n[team]\nsize = {team}\n[strategy]\nname = "sebs"\n',
        encoding="utf-8",
    )
    return folder
