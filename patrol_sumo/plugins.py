"""Plug-in modules: imported so that their strategies, beliefs and dynamics sources register.

Installed plug-ins register through entry points (``patrol_sumo.strategies``, ``patrol_sumo.beliefs``,
``patrol_sumo.dynamics``); a module of your own is named with ``--plugin`` (``run``, ``validate``)
or ``[sweep] plugins``: a module name on the import path, or the path of a ``.py`` file.
"""

from __future__ import annotations

import importlib
import importlib.util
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


def import_plugins(specs: Iterable[str], where: str = "--plugin") -> None:
    """:func:`import_plugin` for each of ``specs``."""
    for spec in specs:
        import_plugin(spec, where)
