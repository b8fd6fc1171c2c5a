"""Real-world features in small SUMO networks built with SUMO's own tools, for the tests of user scenarios.

``feature_city`` is a 4 x 4 grid of 150 m blocks from plain XML through netconvert: two lanes each
way and a sidewalk (lane 0) on every street, a bus lane beside the sidewalk on the bottom street,
bike lanes on the left column, traffic lights at the four inner junctions, one left turn forbidden,
and two one-way roads at the fringe (one only into the grid, one only out of it). Its demand is
randomTrips' for 07:00-07:15, and ``city.sumocfg`` names both with that time window.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from patrol_sumo.sumo_env import sumo_binary, sumo_home

BLOCK = 150.0
FORBIDDEN_TURN = ("n11_n21", "n21_n22")
FRINGE = ("in0_n01", "n32_out0")
BEGIN, END = 25200, 26100  # 07:00-07:15


def feature_city(folder: Path) -> Path:
    """Build the network, its demand and its ``city.sumocfg`` in ``folder``; return the configuration."""
    folder.mkdir(parents=True, exist_ok=True)
    nodes = ["<nodes>"]
    for i in range(4):
        for j in range(4):
            kind = "traffic_light" if 1 <= i <= 2 and 1 <= j <= 2 else "priority"
            nodes.append(f'  <node id="n{i}{j}" x="{i * BLOCK}" y="{j * BLOCK}" type="{kind}"/>')
    nodes += [
        f'  <node id="in0" x="{-BLOCK}" y="{BLOCK}"/>',
        f'  <node id="out0" x="{4 * BLOCK}" y="{2 * BLOCK}"/>',
    ]
    edges = ["<edges>"]
    for i in range(4):
        for j in range(4):
            for di, dj in ((1, 0), (0, 1)):
                if i + di > 3 or j + dj > 3:
                    continue
                a, b = f"n{i}{j}", f"n{i + di}{j + dj}"
                bus = '<lane index="0" allow="bus"/>' if j == 0 and dj == 0 else ""
                bike = 'bikeLaneWidth="1.5"' if i == 0 and di == 0 else ""
                for x, y in ((a, b), (b, a)):
                    edges.append(
                        f'  <edge id="{x}_{y}" from="{x}" to="{y}" numLanes="2" speed="13.89" '
                        f'sidewalkWidth="2.0" {bike}>{bus}</edge>'
                    )
    for a, b in (("in0", "n01"), ("n32", "out0")):  # one-way roads at the fringe
        edges.append(
            f'  <edge id="{a}_{b}" from="{a}" to="{b}" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>'
        )
    (folder / "city.nod.xml").write_text("\n".join([*nodes, "</nodes>"]))
    (folder / "city.edg.xml").write_text("\n".join([*edges, "</edges>"]))
    frm, to = FORBIDDEN_TURN
    (folder / "city.con.xml").write_text(
        f'<connections>\n  <delete from="{frm}" to="{to}"/>\n</connections>\n'
    )
    net = folder / "city.net.xml"
    subprocess.run(
        [str(sumo_binary("netconvert")), "-n", str(folder / "city.nod.xml"),
         "-e", str(folder / "city.edg.xml"), "-x", str(folder / "city.con.xml"),
         "--no-turnarounds.geometry", "false",
         "--offset.disable-normalization", "true", "--no-warnings", "true", "-o", str(net)],
        check=True, capture_output=True,
    )  # fmt: skip
    subprocess.run(
        [sys.executable, str(sumo_home() / "tools" / "randomTrips.py"), "-n", str(net), "-b", str(BEGIN),
         "-e", str(END), "-p", "3", "--seed", "4", "--prefix", "bg", "--vehicle-class", "passenger",
         "--trip-attributes", 'departLane="best" departSpeed="max"', "-o", str(folder / "demand.trips.xml")],
        check=True, capture_output=True, cwd=folder,
    )  # fmt: skip
    config = folder / "city.sumocfg"
    config.write_text(
        f"""<configuration>
    <input>
        <net-file value="city.net.xml"/>
        <route-files value="demand.trips.xml"/>
    </input>
    <time>
        <begin value="{BEGIN}"/>
        <end value="{END}"/>
    </time>
    <processing>
        <ignore-route-errors value="true"/>
    </processing>
    <output>
        <tripinfo-output value="tripinfo.xml"/>
    </output>
</configuration>
"""
    )
    return config


def departures(trips: Path, begin: float, end: float) -> int:
    """How many trips of a randomTrips file depart in ``[begin, end)``."""
    import xml.etree.ElementTree as ET

    times = [float(t.get("depart", "-1")) for t in ET.parse(trips).getroot().iter("trip")]
    return sum(begin <= t < end for t in times)
