"""Where SUMO lives: binaries from the ``eclipse-sumo`` wheel, no ``SUMO_HOME`` needed."""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from patrol_sumo.errors import PatrolSumoError


@lru_cache(maxsize=1)
def sumo_home() -> Path:
    """The SUMO installation directory.

    The ``eclipse-sumo`` wheel is preferred; ``SUMO_HOME`` is the fallback for a system install.

    Raises:
        PatrolSumoError: If neither is available.
    """
    try:
        import sumo  # the eclipse-sumo wheel

        return Path(sumo.SUMO_HOME)
    except ImportError:
        env = os.environ.get("SUMO_HOME")
        if env:
            return Path(env)
    raise PatrolSumoError("SUMO not found: install the eclipse-sumo wheel (pip install eclipse-sumo)")


def sumo_binary(name: str) -> Path:
    """Path of a SUMO executable (``sumo``, ``sumo-gui``, ``netconvert``, …).

    Raises:
        PatrolSumoError: If the binary is missing.
    """
    path = sumo_home() / "bin" / name
    if path.exists():
        return path
    found = shutil.which(name)
    if found:
        return Path(found)
    raise PatrolSumoError(f"SUMO binary {name!r} not found under {sumo_home() / 'bin'}")


@lru_cache(maxsize=1)
def sumo_version() -> str:
    """The SUMO version string, e.g. ``"1.28.0"``."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("eclipse-sumo")
    except PackageNotFoundError:  # a system SUMO: ask its binary
        import subprocess

        try:
            out = subprocess.run(
                [str(sumo_binary("sumo")), "--version"], capture_output=True, text=True, check=False
            )
        except (OSError, PatrolSumoError):
            return "unknown"
        first = out.stdout.splitlines()[0] if out.stdout else ""
        return first.rsplit(" ", 1)[-1] if first else "unknown"


def default_cache_dir() -> Path:
    """``$PATROL_SUMO_CACHE`` or ``$XDG_CACHE_HOME/patrol-sumo`` (``~/.cache/patrol-sumo``)."""
    env = os.environ.get("PATROL_SUMO_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "patrol-sumo"


@dataclass(frozen=True)
class SumoOption:
    """One option of the ``sumo`` binary, as its configuration template declares it.

    Attributes:
        name: The option's name (``time-to-teleport``).
        section: The configuration section it belongs to (``processing``, ``output``, …).
        kind: Its type as SUMO names it (``FILE``, ``BOOL``, ``TIME``, ``INT``, ``STR``, …).
        default: SUMO's default value, as text (``""`` where there is none).
    """

    name: str
    section: str
    kind: str
    default: str


@lru_cache(maxsize=1)
def sumo_options() -> dict[str, SumoOption]:
    """Every option of the ``sumo`` binary by name and by each of its synonyms (``n`` for ``net-file``).

    Read from ``sumo --save-template`` once per SUMO binary (the template is cached beside the
    built networks, keyed by the binary's path, size and time) and once per process.

    Raises:
        PatrolSumoError: If SUMO cannot write its template.
    """
    import hashlib
    import subprocess
    import xml.etree.ElementTree as ET

    from patrol_sumo.atomic import atomic_path

    binary = sumo_binary("sumo")
    st = binary.stat()
    key = hashlib.sha256(f"{binary.resolve()}|{st.st_size}|{st.st_mtime_ns}".encode()).hexdigest()[:16]
    template = default_cache_dir() / "sumo" / f"template-{key}.xml"
    try:
        root = ET.parse(template).getroot()
    except (OSError, ET.ParseError):  # not cached yet (or unreadable): SUMO writes it
        template.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(template) as partial:
            try:
                command = [str(binary), "--save-template", str(partial)]
                proc = subprocess.run(command, capture_output=True, text=True, check=False)
            except OSError as exc:
                raise PatrolSumoError(f"sumo --save-template failed: {exc}") from None
            try:
                root = ET.parse(partial).getroot()
            except (OSError, ET.ParseError):
                said = proc.stderr.strip() or f"exit status {proc.returncode}"
                raise PatrolSumoError(f"sumo --save-template failed: {said}") from None
    options: dict[str, SumoOption] = {}
    for section in root:
        for el in section:
            option = SumoOption(el.tag, section.tag, el.get("type", "STR"), el.get("value", ""))
            options[el.tag] = option
            for synonym in el.get("synonymes", "").split():
                options.setdefault(synonym, option)
    return options
