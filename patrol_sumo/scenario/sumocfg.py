"""A user's SUMO configuration (``.sumocfg``) read for a scenario: its files, time window and options.

A scenario with ``[sumo] config = "x.sumocfg"`` takes the configuration's network, route files,
additional files, begin, end and step length (its own keys, where given, win), and passes the
configuration's other simulation options to SUMO as they are. Options the run sets itself (the seed,
its own outputs and logging, the GUI's) and the configuration's outputs are left out, and said so.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from patrol_sumo.clock import parse_clock
from patrol_sumo.errors import InputError, Problem, read_text

log = logging.getLogger("patrol_sumo.scenario")

#: Option names (and SUMO's synonyms) of what the scenario takes from a configuration.
_NET = ("net-file", "n", "net")
_ROUTES = ("route-files", "r", "routes")
_ADDITIONAL = ("additional-files", "a", "additional")
_BEGIN = ("begin", "b")
_END = ("end", "e")
_STEP = ("step-length",)
_TELEPORT = ("time-to-teleport",)
#: Sections whose options the run replaces with its own (results, logs, the GUI's view, the seed).
_OWN_SECTIONS = ("output", "report", "gui_only", "random_number")
#: Options the run always sets itself (SUMO refuses an option given twice).
_OWN_OPTIONS = frozenset(
    {
        "seed", "srand", "collision.action", "no-step-log", "duration-log.disable", "log", "l",
        "no-warnings", "W", "delay", "quit-on-end", "window-size", "gui-settings-file", "start",
        "remote-port", "tripinfo-output", "device.tripinfo.probability", "device.emissions.probability",
    }
)  # fmt: skip


@dataclass(frozen=True)
class SumoConfig:
    """What a ``.sumocfg`` says, with its paths made absolute.

    Attributes:
        file: The configuration file.
        net: Its network, if it names one.
        route_files: Its route files (the demand).
        additional: Its additional files.
        begin: Its begin (s), if set.
        end: Its end (s), if set.
        step_length: Its step (s), if set.
        time_to_teleport: Its jam teleport time (s), if set.
        options: Its other options, as SUMO command-line arguments.
        dropped: The options the run sets itself or writes its own of (outputs), left out.
    """

    file: Path
    net: Path | None = None
    route_files: tuple[Path, ...] = ()
    additional: tuple[Path, ...] = ()
    begin: float | None = None
    end: float | None = None
    step_length: float | None = None
    time_to_teleport: float | None = None
    options: tuple[str, ...] = ()
    dropped: tuple[str, ...] = ()


def read_sumo_config(path: Path) -> SumoConfig:
    """Read a ``.sumocfg`` and check that every file it names exists (every problem at once).

    Raises:
        InputError: One problem per missing file or bad value, each naming the configuration and its key.
    """
    name = str(path)
    try:
        root = ET.fromstring(read_text(path))
    except ET.ParseError as exc:
        raise InputError([Problem(name, "", f"not a SUMO configuration (XML): {exc}")]) from None
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise InputError([Problem(name, "", f"not a SUMO configuration: the root is <{root.tag}>")])
    problems: list[Problem] = []
    values: dict[str, str] = {}
    options: list[str] = []
    dropped: list[str] = []
    for section in root:
        for option in section:
            key = option.tag
            value = option.get("value", option.get("v"))
            if value is None:
                continue
            if key in (*_NET, *_ROUTES, *_ADDITIONAL, *_BEGIN, *_END, *_STEP, *_TELEPORT):
                values[key] = value
            elif section.tag in _OWN_SECTIONS or key in _OWN_OPTIONS:
                dropped.append(key)
            else:
                options += [f"--{key}", value]
    folder = path.parent

    def files(keys: tuple[str, ...]) -> tuple[Path, ...]:
        raw = next((values[k] for k in keys if k in values), "")
        out = []
        for item in raw.replace(",", " ").split():
            file = (folder / Path(item).expanduser()).resolve()
            if file.is_file():
                out.append(file)
            else:
                problems.append(Problem(name, keys[0], f"file not found: {item} (looked for {file})"))
        return tuple(out)

    def seconds(keys: tuple[str, ...]) -> float | None:
        raw = next((values[k] for k in keys if k in values), None)
        if raw is None:
            return None
        try:
            number: object = float(raw)
        except ValueError:
            number = raw
        at = parse_clock(number) if number != -1 else None
        if at is None and number != -1:
            problems.append(Problem(name, keys[0], f"expected seconds >= 0 or HH:MM:SS, got {raw!r}"))
        return at

    nets = files(_NET)
    config = SumoConfig(
        path,
        nets[0] if nets else None,
        files(_ROUTES),
        files(_ADDITIONAL),
        seconds(_BEGIN),
        seconds(_END),
        seconds(_STEP),
        _number(values, _TELEPORT, name, problems),
        tuple(options),
        tuple(dropped),
    )
    if len(nets) > 1:
        problems.append(Problem(name, "net-file", "names more than one network: expected one"))
    if config.begin is not None and config.end is not None and config.end <= config.begin:
        problems.append(Problem(name, "end", f"{config.end:g} s is not after the begin ({config.begin:g} s)"))
    if problems:
        raise InputError(problems)
    if dropped:
        log.info("%s: the run sets its own %s", path.name, ", ".join(sorted(set(dropped))))
    return config


def _number(
    values: dict[str, str], keys: tuple[str, ...], file: str, problems: list[Problem]
) -> float | None:
    raw = next((values[k] for k in keys if k in values), None)
    if raw is None:
        return None
    try:
        return float(raw)
    except ValueError:
        problems.append(Problem(file, keys[0], f"expected a number of seconds, got {raw!r}"))
        return None


__all__ = ["SumoConfig", "read_sumo_config"]
