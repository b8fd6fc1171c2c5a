"""Plug-in modules: imported so that their strategies, beliefs and dynamics sources register.

Installed plug-ins register through entry points (``patrol_sumo.strategies``, ``patrol_sumo.beliefs``,
``patrol_sumo.dynamics``); a module of your own is named with ``--plugin`` (``run``, ``validate``)
or ``[sweep] plugins``: a module name on the import path, or the path of a ``.py`` file.
"""

from __future__ import annotations

import importlib
import importlib.machinery
import importlib.util
import os
import sys
from collections.abc import Iterable
from pathlib import Path
from types import ModuleType

from patrol_sumo.errors import InputError, Problem


def import_plugin(spec: str, where: str = "--plugin") -> ModuleType:
    """Import a plug-in module by name (``my_pkg.strategies``) or file path (``examples/x.py``).

    Raises:
        InputError: Naming ``where`` and the plug-in, if it cannot be found or fails to import.
    """
    try:
        if spec.endswith(".py"):
            path = Path(spec).resolve()
            if not path.is_file():
                raise InputError([Problem(where, spec, f"file not found (looked for {path})")])
            name = path.stem
            if name in sys.modules and getattr(sys.modules[name], "__file__", None) == str(path):
                return sys.modules[name]
            loader_spec = importlib.util.spec_from_file_location(name, path)
            if loader_spec is None or loader_spec.loader is None:
                raise InputError([Problem(where, spec, "not an importable Python file")])
            module = importlib.util.module_from_spec(loader_spec)
            sys.modules[name] = module  # registered classes (dataclasses) look their module up
            loader_spec.loader.exec_module(module)
            return module
        return importlib.import_module(spec)
    except InputError:
        raise
    except Exception as exc:  # the plug-in's own error, named in one line
        raise InputError([Problem(where, spec, f"cannot import: {type(exc).__name__}: {exc}")]) from None


def plugin_of(cls: type) -> str | None:
    """How to import the plug-in that defines ``cls`` again.

    Its module name where that imports it, else its file; ``None`` for patrol-sumo's own classes.
    """
    module = sys.modules.get(cls.__module__)
    if module is None or cls.__module__.split(".")[0] == "patrol_sumo":
        return None
    file = getattr(module, "__file__", None)
    top = cls.__module__.split(".")[0]
    try:  # on the import path as a fresh process has it (not this one's loaded modules)
        by_name = importlib.machinery.PathFinder.find_spec(top)
    except (ImportError, ValueError):
        by_name = None
    if by_name is not None and "." in cls.__module__:
        return cls.__module__  # a package's module (an installed plug-in)
    if (by_name is not None and by_name.origin == file) or file is None:
        return cls.__module__
    return str(Path(file).resolve())


def recorded_from(specs: Iterable[str], folder: Path) -> list[str]:
    """Plug-ins as a manifest in ``folder`` records them: a file relative to the folder, a module as is.

    The inverse of :func:`import_recorded`, so a study and its plug-ins can move together.
    """
    return [os.path.relpath(p, folder.resolve()) if p.endswith(".py") else p for p in specs]


def import_recorded(specs: Iterable[str], folder: Path, where: str) -> None:
    """Import the plug-ins a run or a sweep recorded (a file relative to ``folder``, or a module).

    Every one that can be is imported before a missing one is reported.

    Raises:
        InputError: Naming ``where`` (the manifest) and each plug-in that cannot be loaded.
    """
    problems: list[Problem] = []
    for spec in specs:
        if spec.endswith(".py"):
            path = (folder / spec).resolve()
            if not path.is_file():
                problems.append(
                    Problem(where, "plugins", f"the plug-in {spec} it was made with is not at {path}: "
                            "give it with --plugin FILE.py")
                )  # fmt: skip
                continue
            spec = str(path)
        try:
            import_plugin(spec, where)
        except InputError as exc:
            problems += exc.problems
    if problems:
        raise InputError(problems)


def import_plugins(specs: Iterable[str], where: str = "--plugin") -> None:
    """:func:`import_plugin` for each of ``specs``."""
    for spec in specs:
        import_plugin(spec, where)
