"""A scenario's demand files (SUMO route and trip files) checked before SUMO starts.

SUMO reads route files a little at a time as the simulation goes, so a vehicle on a road the
network lacks fails the run when it departs, hours in; a demand that departs before the run
begins loads nothing and the run has no traffic. Both are found here, from one pass over each file.
"""

from __future__ import annotations

import functools
import logging
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from patrol_sumo.clock import format_clock, parse_clock
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.road_model import open_xml

log = logging.getLogger("patrol_sumo.scenario")

#: Elements that depart (their departure attribute), and those that name roads.
_DEPARTS = {"vehicle": "depart", "trip": "depart", "person": "depart", "container": "depart",
            "flow": "begin", "personFlow": "begin", "containerFlow": "begin"}  # fmt: skip
_FLOW_ENDS = {"flow", "personFlow", "containerFlow"}
_ROAD_ATTRS = ("from", "to")


@dataclass(frozen=True)
class Demand:
    """What a demand file holds.

    Attributes:
        file: The file.
        departures: How many vehicles, trips, flows and persons it has.
        first: Its earliest departure (s), if any has a time.
        last: Its latest departure (s; a flow's end).
        roads: Every road it names (routes, trip and flow ends, via roads).
        example: For each road, the first element id naming it.
    """

    file: Path
    departures: int
    first: float | None
    last: float | None
    roads: frozenset[str]
    example: dict[str, str]


@functools.lru_cache(maxsize=64)
def _scan(path: str, mtime_ns: int, size: int) -> Demand:
    departures = 0
    first: float | None = None
    last: float | None = None
    example: dict[str, str] = {}
    owner = ""
    with open_xml(Path(path)) as fh:
        for event, el in ET.iterparse(fh, events=("start", "end")):
            tag = el.tag
            if event == "start":
                if tag in _DEPARTS:
                    owner = el.get("id", "")
                continue
            names: list[str] = []
            if tag == "route":
                names = el.get("edges", "").split()
            elif tag in ("trip", "flow"):
                names = [el.get(a, "").strip() for a in _ROAD_ATTRS] + el.get(
                    "via", ""
                ).split()  # as SUMO trims
            for road in names:
                if road:
                    example.setdefault(road, el.get("id", "") or owner)
            attr = _DEPARTS.get(tag)
            if attr is not None:
                departures += 1
                at = _time(el.get(attr))
                end = _time(el.get("end")) if tag in _FLOW_ENDS else at
                if at is not None:
                    first = at if first is None else min(first, at)
                    last = max(last if last is not None else at, end if end is not None else at)
                el.clear()
    return Demand(Path(path), departures, first, last, frozenset(example), example)


def _time(text: str | None) -> float | None:
    if text is None:
        return None
    try:
        return parse_clock(float(text))
    except ValueError:
        return parse_clock(text)  # "HH:MM:SS"; None for "triggered", "now", ...


def scan_demand(path: Path) -> Demand:
    """The departures and roads of a route or trip file (memoised on its path, size and time).

    Raises:
        InputError: If it is not XML.
    """
    st = os.stat(path)
    try:
        return _scan(str(path), st.st_mtime_ns, st.st_size)
    except (ET.ParseError, EOFError, OSError) as exc:
        if isinstance(exc, FileNotFoundError | PermissionError):
            raise
        raise InputError([Problem(str(path), "", f"not a SUMO route file (XML): {exc}")]) from None


def check_demand(
    files: list[tuple[str, Path]],
    roads: frozenset[str] | None,
    network: str,
    begin: float,
    duration: float,
    where: str,
) -> list[Problem]:
    """Problems of a run's demand files: roads the network lacks, or a demand over before the run begins.

    Args:
        files: ``(scenario key, file)`` of each route or trip file.
        roads: The network's roads (``None``: not known yet, not checked).
        network: The network's name, for messages.
        begin: The run's begin on SUMO's clock (s).
        duration: The run's length (s).
        where: The scenario file, for messages.
    """
    problems: list[Problem] = []
    for key, path in files:
        try:
            demand = scan_demand(path)
        except InputError as exc:
            problems += [Problem(where, key, str(p)) for p in exc.problems]
            continue
        missing = sorted(demand.roads - roads) if roads is not None else []
        if missing:
            road = missing[0]
            problems.append(
                Problem(
                    where,
                    key,
                    f"{path.name} names {len(missing)} road{'s' if len(missing) > 1 else ''} that "
                    f"{network} lacks (e.g. {road!r}, in "
                    f"{demand.example[road]!r}): expected a demand for this network",
                )
            )
            continue
        if demand.last is not None and demand.last < begin:
            problems.append(
                Problem(
                    where,
                    "scenario.begin",
                    f"{format_clock(begin)} is after the last departure of {path.name} "
                    f"({format_clock(demand.last)}; it departs from {format_clock(demand.first or 0.0)}): "
                    "no vehicle of it would drive",
                )
            )
        elif demand.first is not None and demand.first >= begin + duration:
            log.warning(
                "%s departs from %s on, after the run ends (%s): the run has none of its traffic "
                "(set scenario.begin)",
                path.name,
                format_clock(demand.first),
                format_clock(begin + duration),
            )
    return problems


__all__ = ["Demand", "check_demand", "scan_demand"]
