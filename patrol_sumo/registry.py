"""Name → class registries for strategies and beliefs, extended by entry-point plug-ins.

A plug-in package declares, in its ``pyproject.toml``::

    [project.entry-points."patrol_sumo.strategies"]
    my-strategy = "my_package.module:MyStrategy"

and ``patrol-sumo`` finds it by name like a built-in one. Built-ins register themselves with the
:meth:`Registry.register` decorator when their module is imported.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterator
from importlib.metadata import entry_points
from typing import Generic, TypeVar

T = TypeVar("T")

log = logging.getLogger("patrol_sumo.registry")


def _qualified(cls: type) -> str:
    """``module.Class``: what makes a class the same one when it is defined again."""
    return f"{cls.__module__}.{cls.__qualname__}"


class Registry(Generic[T]):
    """A registry of classes by name, loading entry-point plug-ins on first lookup.

    Args:
        kind: What is registered, for messages (``"strategy"``).
        group: The entry-point group plug-ins use (``"patrol_sumo.strategies"``).
        builtins: Module to import so that the built-in entries register themselves.
    """

    def __init__(self, kind: str, group: str, builtins: str) -> None:
        self.kind = kind
        self.group = group
        self._builtins = builtins
        self._entries: dict[str, type[T]] = {}
        self._loaded = False

    def register(self, name: str) -> Callable[[type[T]], type[T]]:
        """Class decorator registering ``cls`` under ``name``.

        The same class defined again (the same module and qualified name: a notebook cell run
        twice, a plug-in file imported again) takes the name over; another class may not.

        Raises:
            ValueError: If another class holds ``name``.
        """

        def decorate(cls: type[T]) -> type[T]:
            held = self._entries.get(name)
            if held is not None and held is not cls:
                if _qualified(held) != _qualified(cls):
                    raise ValueError(
                        f"{self.kind} {name!r} is registered already, by {_qualified(held)}: "
                        f"{_qualified(cls)} needs another name"
                    )
                log.debug("%s %r defined again: the new definition replaces the old", self.kind, name)
            self._entries[name] = cls
            return cls

        return decorate

    def _load(self) -> None:
        if self._loaded:
            return
        self._loaded = True
        __import__(self._builtins)
        for ep in entry_points(group=self.group):
            if ep.name in self._entries:
                log.warning("plug-in %s %r ignored: the name is taken by a built-in", self.kind, ep.name)
                continue
            try:
                self._entries[ep.name] = ep.load()
            except Exception as exc:  # a broken plug-in must not break the tool
                log.warning("plug-in %s %r failed to load: %s", self.kind, ep.name, exc)

    def get(self, name: str) -> type[T]:
        """Return the class registered as ``name``.

        Raises:
            KeyError: With the known names, if ``name`` is not registered.
        """
        self._load()
        try:
            return self._entries[name]
        except KeyError:
            raise KeyError(f"unknown {self.kind} {name!r}; known: {', '.join(self.names())}") from None

    def names(self) -> list[str]:
        """Registered names, sorted."""
        self._load()
        return sorted(self._entries)

    def __contains__(self, name: object) -> bool:
        self._load()
        return name in self._entries

    def __iter__(self) -> Iterator[tuple[str, type[T]]]:
        self._load()
        return iter(sorted(self._entries.items()))
