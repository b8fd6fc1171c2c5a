"""A scenario's demand (SUMO route, trip and additional files) checked and counted before SUMO starts.

SUMO reads route files a little at a time as the simulation goes, so a vehicle on a road the
network lacks fails the run when it departs, hours in; a demand that departs before the run
begins loads nothing and the run has no traffic. Both are found here, from one pass over each file.
Demand is wherever SUMO finds it: vehicles, trips, flows and persons in route files and in
additional files (a public-transport timetable usually is one); :meth:`Demand.due` counts what
departs inside a time window, flows by their own rule.
"""

from __future__ import annotations

import functools
import logging
import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from patrol_sumo.clock import format_clock, parse_clock
from patrol_sumo.errors import InputError, Problem
from patrol_sumo.graph.road_model import open_xml

log = logging.getLogger("patrol_sumo.scenario")

#: Elements that depart (their departure attribute), and those that name roads.
_DEPARTS = {"vehicle": "depart", "trip": "depart", "person": "depart", "container": "depart",
            "flow": "begin", "personFlow": "begin", "containerFlow": "begin"}  # fmt: skip
_FLOW_ENDS = {"flow", "personFlow", "containerFlow"}
_PERSONS = {"person", "personFlow"}
_ROAD_ATTRS = ("from", "to")
#: A flow's end where it gives none (SUMO's: 24 hours).
FLOW_END = 86400.0


@dataclass(frozen=True)
class Flow:
    """A repeated departure (``<flow>``, ``<personFlow>``), counted by its own rule.

    Attributes:
        begin: Its first departure (s).
        end: The end of its departures (s).
        period: Seconds between departures (``period``, ``vehsPerHour``, ``number`` over the span).
        number: At most this many departures, if given.
        rate: Expected departures per second, for a random flow (``probability``, ``period="exp(r)"``).
        persons: Whether it departs persons, not vehicles.
    """

    begin: float
    end: float
    period: float | None = None
    number: int | None = None
    rate: float | None = None
    persons: bool = False

    def due(self, begin: float, end: float) -> float:
        """How many of its departures fall in ``[begin, end)`` (the expected number for a random flow)."""
        lo, hi = max(self.begin, begin), min(self.end, end)
        if self.rate is not None:
            return max(hi - lo, 0.0) * self.rate
        if self.period is None or self.period <= 0:
            return 0.0
        # departures at begin + k * period, k = 0, 1, ... while before the flow's end (and number)
        count = math.ceil((self.end - self.begin) / self.period - 1e-9)
        if self.number is not None:
            count = min(count, self.number)
        first = max(math.ceil((lo - self.begin) / self.period - 1e-9), 0)
        past = min(max(math.ceil((hi - self.begin) / self.period - 1e-9), 0), count)
        return float(max(past - first, 0))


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
        vehicle_times: Each vehicle's and trip's departure (s), where it has a time.
        person_times: Each person's departure (s), where it has a time.
        flows: Its flows.
    """

    file: Path
    departures: int
    first: float | None
    last: float | None
    roads: frozenset[str]
    example: dict[str, str]
    vehicle_times: NDArray[np.float64] = field(default_factory=lambda: np.zeros(0))
    person_times: NDArray[np.float64] = field(default_factory=lambda: np.zeros(0))
    flows: tuple[Flow, ...] = ()

    def due(self, begin: float, end: float) -> tuple[float, float]:
        """Vehicles and persons departing in ``[begin, end)`` (SUMO's clock; random flows by expectation)."""

        def singles(times: NDArray[np.float64]) -> int:
            return int(np.count_nonzero((times >= begin) & (times < end)))

        vehicles = singles(self.vehicle_times) + sum(f.due(begin, end) for f in self.flows if not f.persons)
        persons = singles(self.person_times) + sum(f.due(begin, end) for f in self.flows if f.persons)
        return vehicles, persons


@functools.lru_cache(maxsize=64)
def _scan(path: str, mtime_ns: int, size: int) -> Demand:
    departures = 0
    first: float | None = None
    last: float | None = None
    example: dict[str, str] = {}
    vehicles: list[float] = []
    persons: list[float] = []
    flows: list[Flow] = []
    owner = ""
    depth = 0  # elements inside a departing one (a person's plan) do not depart themselves
    with open_xml(Path(path)) as fh:
        for event, el in ET.iterparse(fh, events=("start", "end")):
            tag = el.tag
            if event == "start":
                if tag in _DEPARTS:
                    owner = el.get("id", "") if depth == 0 else owner
                    depth += 1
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
            if attr is None:
                continue
            depth -= 1
            if depth:
                continue
            departures += 1
            at = _time(el.get(attr))
            if tag in _FLOW_ENDS:
                flow = _flow(el, tag)
                flows.append(flow)
                at = flow.begin
                end: float | None = flow.end
            else:
                end = at
                if at is not None and tag != "container":
                    (persons if tag in _PERSONS else vehicles).append(at)
            if at is not None:
                first = at if first is None else min(first, at)
                last = max(last if last is not None else at, end if end is not None else at)
            el.clear()
    return Demand(
        Path(path),
        departures,
        first,
        last,
        frozenset(example),
        example,
        np.asarray(vehicles, dtype=float),
        np.asarray(persons, dtype=float),
        tuple(flows),
    )


def _flow(el: ET.Element, tag: str) -> Flow:
    """A flow's departures as SUMO makes them (``begin`` 0 and ``end`` 24 h where left out)."""
    begin = _time(el.get("begin")) or 0.0
    end = _time(el.get("end"))
    number = _float(el.get("number"))
    per_hour = next((el.get(a) for a in ("vehsPerHour", "personsPerHour", "containersPerHour", "perHour")
                     if el.get(a) is not None), None)  # fmt: skip
    period_text = (el.get("period") or "").strip()
    period: float | None = None
    rate: float | None = None
    if period_text.startswith("exp(") and period_text.endswith(")"):  # random: exponential gaps
        rate = _float(period_text[4:-1])
    elif period_text:
        period = _float(period_text)
    elif per_hour is not None:
        hourly = _float(per_hour)
        period = 3600.0 / hourly if hourly else None
    elif el.get("probability") is not None:
        rate = _float(el.get("probability"))  # a draw each second
    if end is None:
        end = begin + number * period if number is not None and period is not None else FLOW_END
    if period is None and rate is None and number:
        period = (end - begin) / number  # spread evenly over the span
    return Flow(begin, end, period, int(number) if number is not None else None, rate, tag == "personFlow")


def _float(text: str | None) -> float | None:
    try:
        return float(text) if text is not None else None
    except ValueError:
        return None


def _time(text: str | None) -> float | None:
    if text is None:
        return None
    try:
        return parse_clock(float(text))
    except ValueError:
        return parse_clock(text)  # "HH:MM:SS"; None for "triggered", "now", ...


def scan_demand(path: Path) -> Demand:
    """The departures and roads of a route, trip or additional file (memoised on its path, size and time).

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
    additional: list[tuple[str, Path]] | None = None,
) -> list[Problem]:
    """Problems of a run's demand files: roads the network lacks, or a demand over before the run begins.

    A route file whose every departure is before the run begins is a problem (it would load
    nothing); an additional file is not (it holds more than demand), nor is a file departing
    after the run ends, of which a warning says that the run has none of its traffic.

    Args:
        files: ``(scenario key, file)`` of each route or trip file.
        roads: The network's roads (``None``: not known yet, not checked).
        network: The network's name, for messages.
        begin: The run's begin on SUMO's clock (s).
        duration: The run's length (s).
        where: The scenario file, for messages.
        additional: ``(scenario key, file)`` of each additional file (its demand is counted too).
    """
    problems: list[Problem] = []
    window = f"the run's window ({format_clock(begin)}-{format_clock(begin + duration)})"
    idle: list[str] = []
    due = 0.0
    for kind, group in (("route", files), ("additional", additional or [])):
        for key, path in group:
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
            if demand.first is None:
                continue  # no departures with a time (an additional file of stops, say)
            vehicles, persons = demand.due(begin, begin + duration)
            due += vehicles + persons
            if vehicles + persons:
                continue
            span = f"{format_clock(demand.first)}-{format_clock(demand.last or demand.first)}"
            if kind == "route" and demand.last is not None and demand.last < begin:
                problems.append(
                    Problem(
                        where,
                        "scenario.begin",
                        f"{format_clock(begin)} is after the last departure of {path.name} "
                        f"({format_clock(demand.last)}; it departs from {format_clock(demand.first)}): "
                        "no vehicle of it would drive",
                    )
                )
            else:
                idle.append(f"{path.name} ({span})")
    if idle:
        log.warning(
            "none of the demand of %s departs in %s%s (set scenario.begin)",
            ", ".join(idle),
            window,
            ": the run has none of its traffic" if not due else "",
        )
    return problems


def describe_demand(files: Sequence[Path], begin: float, end: float) -> str | None:
    """What of the demand in ``files`` departs in ``[begin, end)``, in one line (``None``: no demand).

    E.g. ``"234 vehicles and 1 person depart in 07:00:00-07:15:00 (cars.trips.xml 225; buses.add.xml
    9 and 1 person), of demand from 06:56:40 to 07:23:20"``; random flows count by expectation.
    """
    parts: list[str] = []
    vehicles = persons = 0.0
    first: float | None = None
    last: float | None = None
    for path in files:
        demand = scan_demand(path)
        if demand.first is None:
            continue
        v, p = demand.due(begin, end)
        vehicles, persons = vehicles + v, persons + p
        parts.append(f"{path.name} {_counted(v, p)}")
        first = demand.first if first is None else min(first, demand.first)
        last = max(last if last is not None else demand.first, demand.last or demand.first)
    if first is None or last is None:
        return None
    return (
        f"{_counted(vehicles, persons, 'vehicles')} depart in {format_clock(begin)}-{format_clock(end)} "
        f"({'; '.join(parts)}), of demand from {format_clock(first)} to {format_clock(last)}"
    )


def _counted(vehicles: float, persons: float, unit: str = "") -> str:
    v, p = round(vehicles), round(persons)
    text = f"{v} {'vehicle' if v == 1 else 'vehicles'}" if unit else str(v)
    return text + (f" and {p} {'person' if p == 1 else 'persons'}" if p else "")


__all__ = ["FLOW_END", "Demand", "Flow", "check_demand", "describe_demand", "scan_demand"]
