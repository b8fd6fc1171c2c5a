"""A user's SUMO configuration (``.sumocfg``) read for a scenario: its files, time window and options.

A scenario with ``[sumo] config = "x.sumocfg"`` runs the configuration as its author set it: its
network, route files, additional files, begin, end, step length, teleport time and seed fill the
scenario keys it leaves out (SUMO's own defaults where the configuration is silent too), and every
other simulation option goes to SUMO as it is, file paths resolved from the configuration's
folder as SUMO resolves them. What the run must change is said, one :class:`ConfigChange` each:
the configuration's outputs and SUMO's console report (the run writes its own), the GUI's and
TraCI's settings (the run is SUMO's client), a random seed (a run is repeatable), and any value a
scenario key overrides.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from patrol_sumo.clock import format_clock, parse_clock
from patrol_sumo.errors import InputError, Problem, read_text
from patrol_sumo.sumo_env import SumoOption, sumo_options

#: Options a configuration gives that are the scenario's own keys (SUMO's option -> the key).
TAKEN = {
    "net-file": "graph.net",
    "route-files": "sumo.route_files",
    "additional-files": "sumo.additional",
    "begin": "scenario.begin",
    "end": "scenario.duration",
    "step-length": "sumo.step_length",
    "time-to-teleport": "sumo.time_to_teleport",
    "seed": "sumo.seed",
}
#: Why a section's options are left out: the run sets its own.
_LEFT_OUT = {
    "output": "an output; the run writes its own results (sumo.extra_args can ask SUMO for it)",
    "report": "SUMO's messages; the run keeps its own log",
    "gui_only": "sumo-gui's view; patrol-sumo run --gui sets its own",
    "traci_server": "the run is SUMO's TraCI client",
    "configuration": "not a simulation option",
}
_RANDOM = "a random seed would make every run differ; SUMO draws from sumo.seed"


@dataclass(frozen=True)
class ConfigChange:
    """An option of the configuration that the run does not keep as its author set it.

    Attributes:
        option: SUMO's option name.
        value: The configuration's value (``""`` where it sets none and SUMO's default applies).
        now: What the run does instead (``"left out"``, or the value it uses).
        why: The reason, in a few words.
    """

    option: str
    value: str
    now: str
    why: str

    def __str__(self) -> str:
        given = repr(self.value) if self.value else "unset"
        return f"{self.option} {given} -> {self.now}: {self.why}"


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
        seed: Its random seed, if set.
        options: Its other simulation options, as SUMO command-line arguments (file paths absolute).
        left_out: The options the run does not pass on, each with its reason.
    """

    file: Path
    net: Path | None = None
    route_files: tuple[Path, ...] = ()
    additional: tuple[Path, ...] = ()
    begin: float | None = None
    end: float | None = None
    step_length: float | None = None
    time_to_teleport: float | None = None
    seed: int | None = None
    options: tuple[str, ...] = ()
    left_out: tuple[ConfigChange, ...] = ()


def sumo_default(option: str) -> str:
    """SUMO's default value of ``option``, as text (``""`` where it has none)."""
    known = sumo_options().get(option)
    return known.default if known is not None else ""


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
    catalogue = sumo_options()
    problems: list[Problem] = []
    values: dict[str, str] = {}
    options: list[str] = []
    left_out: list[ConfigChange] = []
    folder = path.parent
    for section, option in _options(root):
        value = option.get("value", option.get("v"))
        if value is None:
            continue
        known = catalogue.get(option.tag)
        key = known.name if known is not None else option.tag
        where = known.section if known is not None else section
        why = _left_out_because(key, where, known)
        if key in TAKEN:
            values[key] = value
        elif why is not None:
            left_out.append(ConfigChange(key, value, "left out", why))
        elif key == "random" and value.strip().lower() in ("true", "1", "yes", "on", "x"):
            left_out.append(ConfigChange(key, value, "false", _RANDOM))
        elif known is None or value != known.default:  # SUMO's default needs no argument
            options += [f"--{key}", _absolute(value, folder) if known and known.kind == "FILE" else value]

    def files(key: str) -> tuple[Path, ...]:
        out = []
        for item in values.get(key, "").replace(",", " ").split():
            file = (folder / Path(item).expanduser()).resolve()
            if file.is_file():
                out.append(file)
            else:
                problems.append(Problem(name, key, f"file not found: {item} (looked for {file})"))
        return tuple(out)

    def seconds(key: str) -> float | None:
        raw = values.get(key)
        if raw is None:
            return None
        try:
            number: object = float(raw)
        except ValueError:
            number = raw
        at = parse_clock(number) if number != -1 else None
        if at is None and number != -1:
            problems.append(Problem(name, key, f"expected seconds >= 0 or HH:MM:SS, got {raw!r}"))
        return at

    nets = files("net-file")
    config = SumoConfig(
        path,
        nets[0] if nets else None,
        files("route-files"),
        files("additional-files"),
        seconds("begin"),
        seconds("end"),
        seconds("step-length"),
        _number(values, "time-to-teleport", name, problems),
        _seed(values, name, problems),
        tuple(options),
        tuple(left_out),
    )
    if len(nets) > 1:
        problems.append(Problem(name, "net-file", "names more than one network: expected one"))
    if config.begin is not None and config.end is not None and config.end <= config.begin:
        problems.append(Problem(name, "end", f"{config.end:g} s is not after the begin ({config.begin:g} s)"))
    if problems:
        raise InputError(problems)
    return config


def _options(root: ET.Element) -> list[tuple[str, ET.Element]]:
    """Each option element with its section's tag (an option may also stand outside any section)."""
    out: list[tuple[str, ET.Element]] = []
    for child in root:
        if len(child) or ("value" not in child.attrib and "v" not in child.attrib):
            out += [(child.tag, option) for option in child]
        else:
            out.append(("", child))
    return out


def _left_out_because(key: str, section: str, known: SumoOption | None) -> str | None:
    """Why the run does not pass ``key`` on to SUMO (``None``: it does)."""
    if section in _LEFT_OUT:
        return _LEFT_OUT[section]
    if known is not None and known.kind == "FILE" and key.endswith("output"):  # a device's output
        return _LEFT_OUT["output"]
    return None


def _absolute(value: str, folder: Path) -> str:
    """A file option's value (one path, or several separated by commas) with each path made absolute.

    SUMO reads a configuration's paths from the configuration's folder; on the command line they
    would be read from the working directory.
    """
    parts = [p.strip() for p in value.split(",")]
    return ",".join(str((folder / Path(p).expanduser()).resolve()) if p else p for p in parts)


def _number(values: dict[str, str], key: str, file: str, problems: list[Problem]) -> float | None:
    raw = values.get(key)
    if raw is None:
        return None
    try:
        return float(raw)
    except ValueError:
        problems.append(Problem(file, key, f"expected a number of seconds, got {raw!r}"))
        return None


def _seed(values: dict[str, str], file: str, problems: list[Problem]) -> int | None:
    raw = values.get("seed")
    if raw is None:
        return None
    try:
        seed = int(raw)
    except ValueError:
        seed = -1
    if seed < 0:
        problems.append(Problem(file, "seed", f"expected an integer >= 0, got {raw!r}"))
        return None
    return seed


def config_changes(
    config: SumoConfig,
    used: Mapping[str, object],
    origins: Mapping[str, str],
) -> list[ConfigChange]:
    """Every way the run differs from the configuration as its author set it, one change each.

    Args:
        config: The configuration.
        used: The values the run uses for the options in :data:`TAKEN` (``end``: where it ends, on
            SUMO's clock; file options: their paths), by SUMO option name.
        origins: Where each scenario key's value came from (the scenario's ``origins``).
    """
    changes = list(config.left_out)
    given: dict[str, object] = {
        "net-file": config.net,
        "route-files": config.route_files,
        "additional-files": config.additional,
        "begin": config.begin,
        "end": config.end,
        "step-length": config.step_length,
        "time-to-teleport": config.time_to_teleport,
        "seed": config.seed,
    }
    for option, key in TAKEN.items():
        if option not in used:
            continue
        mine, theirs = used[option], given[option]
        if theirs is None and option in ("begin", "step-length", "time-to-teleport", "seed"):
            theirs = _parsed(option, sumo_default(option))
        if _same(mine, theirs):
            continue
        why = f"{key} in {origins.get(key, 'the scenario')}"
        if option == "end" and isinstance(theirs, float) and isinstance(mine, int | float) and mine > theirs:
            why += ", past the configuration's end"
        changes.append(ConfigChange(option, _shown(option, theirs), _shown(option, mine), why))
    return changes


def _parsed(option: str, text: str) -> object:
    if option == "seed":
        return int(text) if text else None
    return float(text) if text else None


def _same(a: object, b: object) -> bool:
    if isinstance(a, int | float) and isinstance(b, int | float):
        return math.isclose(float(a), float(b), rel_tol=0, abs_tol=1e-9)
    if isinstance(a, list | tuple) and isinstance(b, list | tuple):
        return [Path(str(x)).resolve() for x in a] == [Path(str(x)).resolve() for x in b]
    if isinstance(a, str | Path) and isinstance(b, str | Path):
        return Path(str(a)).resolve() == Path(str(b)).resolve()
    return a == b


def _shown(option: str, value: object) -> str:
    if value is None:
        return ""
    if option in ("begin", "end") and isinstance(value, int | float):
        return f"{value:g} ({format_clock(float(value))})"
    if isinstance(value, list | tuple):
        return ",".join(Path(str(v)).name for v in value) or "none"
    if isinstance(value, Path):
        return value.name
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


__all__ = ["TAKEN", "ConfigChange", "SumoConfig", "config_changes", "read_sumo_config", "sumo_default"]
