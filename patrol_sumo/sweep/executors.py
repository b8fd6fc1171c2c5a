"""Executors: run prepared runs in long-lived workers, isolating crashes and timeouts.

``LocalExecutor`` uses worker processes on this machine (spawned, one libsumo each); ``RayExecutor``
uses Ray actors, on a local Ray instance or an existing cluster. Both call ``on_done`` in the driver
for every run, with the result or the error, so the driver alone writes results.
"""

from __future__ import annotations

import contextlib
import logging
import multiprocessing as mp
import time
import traceback
from abc import ABC, abstractmethod
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

from patrol_sumo.errors import PatrolSumoError
from patrol_sumo.run.runner import RunResult
from patrol_sumo.sweep.work import PreparedRun, RunWritten, execute

log = logging.getLogger("patrol_sumo.sweep")

#: Called in the driver for every run: the run, its result (``None`` if it failed), the error: its
#: one line, then (after a newline) the traceback where there is one.
OnDone = Callable[[PreparedRun, RunResult | RunWritten | None, str | None], None]


class Executor(ABC):
    """Runs prepared runs and reports each one back.

    Args:
        jobs: Number of workers.
        timeout: Wall-time limit per run (s); ``None`` for none.
        plugins: Modules each worker imports first.
    """

    def __init__(self, jobs: int, timeout: float | None = None, plugins: tuple[str, ...] = ()) -> None:
        if jobs < 1:
            raise ValueError("jobs must be at least 1")
        self.jobs = jobs
        self.timeout = timeout
        self.plugins = plugins
        #: Where workers write finished runs themselves (set by the sweep runner); ``None``: the driver does.
        self.write_to: Path | None = None

    @abstractmethod
    def run(self, runs: list[PreparedRun], on_done: OnDone) -> None:
        """Run every run, calling ``on_done`` as each finishes or fails.

        Workers start for the call and stop after it, unless the executor is used as a context
        manager (``with executor: …``): then they are kept for every call inside it (a training
        calls it once per generation, and a worker's start costs seconds).
        """

    def __enter__(self) -> Executor:
        self._keep = True
        return self

    def __exit__(self, *exc: object) -> None:
        self._keep = False
        self.close()

    @property
    def keeps_workers(self) -> bool:
        """Whether workers outlive :meth:`run` (inside ``with executor:``)."""
        return getattr(self, "_keep", False)

    def close(self) -> None:  # noqa: B027 (executors that keep nothing have nothing to close)
        """Stop the workers kept between calls."""


def _describe(exc: BaseException) -> str:
    """The error's one line (ours as it is; another exception's type, text and line), then its traceback."""
    trace = "".join(traceback.format_exception(exc))
    if isinstance(exc, PatrolSumoError):
        return f"{exc}\n{trace}"
    frames = traceback.extract_tb(exc.__traceback__)
    where = f" (at {frames[-1].filename.rsplit('/', 1)[-1]}:{frames[-1].lineno})" if frames else ""
    return f"{type(exc).__name__}: {exc}{where}\n{trace}"


def _worker_main(conn: Connection, plugins: tuple[str, ...]) -> None:
    logging.getLogger().setLevel(logging.ERROR)  # the driver owns the terminal (progress bar)
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):
            return  # the driver is gone
        if message is None:
            return
        run, write_to = message
        try:
            result = execute(run, plugins, write_to)
            reply: tuple[str, Any] = ("ok", result)
        except Exception as exc:  # noqa: BLE001 (a failing run must not end the worker)
            reply = ("failed", _describe(exc))
        try:
            conn.send(reply)
        except (BrokenPipeError, OSError):
            return


@dataclass
class _Worker:
    process: Any
    conn: Connection
    run: PreparedRun | None = None
    started: float = 0.0


def _stop(workers: list[_Worker]) -> None:
    for w in workers:
        with contextlib.suppress(BrokenPipeError, OSError):
            w.conn.send(None)
    for w in workers:
        w.process.join(timeout=2)
        if w.process.is_alive():
            w.process.kill()


class LocalExecutor(Executor):
    """Worker processes on this machine; a crashed or overdue worker is replaced."""

    _kept: list[_Worker] | None = None

    def _spawn(self, ctx: Any) -> _Worker:
        parent, child = ctx.Pipe()
        proc = ctx.Process(target=_worker_main, args=(child, self.plugins), daemon=True)
        proc.start()
        child.close()
        return _Worker(proc, parent)

    def run(self, runs: list[PreparedRun], on_done: OnDone) -> None:  # noqa: D102
        ctx = mp.get_context("spawn")  # fork after libsumo or torch is unsafe
        pending = deque(runs)
        workers, self._kept = self._kept or [], None
        workers += [self._spawn(ctx) for _ in range(min(self.jobs, max(len(runs), 1)) - len(workers))]
        finished = False
        try:
            while pending or any(w.run is not None for w in workers):
                for w in workers:
                    if w.run is None and pending:
                        w.run, w.started = pending.popleft(), time.monotonic()
                        w.conn.send((w.run, self.write_to))
                busy = [w for w in workers if w.run is not None]
                ready = wait([w.conn for w in busy], timeout=0.5)
                for i, w in enumerate(workers):
                    if w.run is None:
                        continue
                    if w.conn in ready:
                        try:
                            status, payload = w.conn.recv()
                        except (EOFError, OSError):
                            w.process.join(timeout=5)  # its pipe closed: it is exiting
                            code = w.process.exitcode if w.process.exitcode is not None else "?"
                            self._fail(workers, i, ctx, on_done, f"worker died (exit code {code})")
                            continue
                        run, w.run = w.run, None
                        if status == "ok":
                            on_done(run, payload, None)
                        else:
                            on_done(run, None, payload)
                    elif not w.process.is_alive():
                        self._fail(workers, i, ctx, on_done, f"worker died (exit code {w.process.exitcode})")
                    elif self.timeout is not None and time.monotonic() - w.started > self.timeout:
                        self._fail(workers, i, ctx, on_done, f"timed out after {self.timeout:g} s")
            finished = True
        finally:
            if finished and self.keeps_workers:
                self._kept = workers  # every one idle
            else:
                _stop(workers)

    def close(self) -> None:  # noqa: D102
        workers, self._kept = self._kept or [], None
        _stop(workers)

    def _fail(self, workers: list[_Worker], i: int, ctx: Any, on_done: OnDone, why: str) -> None:
        w = workers[i]
        run = w.run
        if w.process.is_alive():
            w.process.kill()
        w.process.join(timeout=5)
        log.warning("run %s failed: %s; replacing its worker", run.key if run else "?", why)
        workers[i] = self._spawn(ctx)
        if run is not None:
            on_done(run, None, why)


class RayExecutor(Executor):
    """Ray actors (long-lived workers, one per job) on an existing cluster or a local instance.

    Workers need the scenario folders (and any data they name) at the same paths.

    Args:
        jobs: Number of actors.
        timeout: Wall-time limit per run (s).
        plugins: Modules each actor imports first.
        address: Ray cluster address (``"auto"``, ``"ray://host:10001"``); ``None`` starts a local instance.
    """

    def __init__(
        self,
        jobs: int,
        timeout: float | None = None,
        plugins: tuple[str, ...] = (),
        address: str | None = None,
    ) -> None:
        super().__init__(jobs, timeout, plugins)
        self.address = address

    _ray: Any = None
    _started_here = False
    _actors: list[Any] | None = None

    def _connect(self) -> Any:
        """Ray, initialised (a local instance, or the cluster at ``address``)."""
        if self._ray is not None:
            return self._ray
        try:
            import ray
        except ImportError:
            raise PatrolSumoError(
                "the ray executor needs Ray: pip install 'patrol-sumo[ray]' (or pip install ray)"
            ) from None
        self._started_here = not ray.is_initialized()
        if self._started_here:
            if self.address:
                ray.init(address=self.address, log_to_driver=False)
            else:
                ray.init(num_cpus=self.jobs, include_dashboard=False, log_to_driver=False)
        self._ray = ray
        return ray

    def run(self, runs: list[PreparedRun], on_done: OnDone) -> None:  # noqa: D102
        ray = self._connect()
        finished = False
        try:
            self._run(ray, runs, on_done)
            finished = True
        finally:
            if not (finished and self.keeps_workers):
                self.close()

    def close(self) -> None:  # noqa: D102
        ray, self._ray, self._actors = self._ray, None, None
        if ray is not None and self._started_here:
            ray.shutdown()

    def _run(self, ray: Any, runs: list[PreparedRun], on_done: OnDone) -> None:
        actor_cls = ray.remote(num_cpus=1)(_RayWorker)
        pending = deque(runs)
        actors = self._actors or []
        actors += [
            actor_cls.remote(self.plugins) for _ in range(min(self.jobs, max(len(runs), 1)) - len(actors))
        ]
        self._actors = actors
        running: dict[Any, tuple[int, PreparedRun, float]] = {}
        idle = list(range(len(actors)))
        while pending or running:
            while idle and pending:
                i = idle.pop()
                run = pending.popleft()
                running[actors[i].run.remote(run)] = (i, run, time.monotonic())
            done, _ = ray.wait(list(running), num_returns=1, timeout=0.5)
            for ref in done:
                i, run, _ = running.pop(ref)
                try:
                    status, payload = ray.get(ref)
                except ray.exceptions.RayActorError as exc:
                    actors[i] = actor_cls.remote(self.plugins)
                    on_done(run, None, f"worker died: {str(exc).splitlines()[0]}")
                else:
                    on_done(run, payload if status == "ok" else None, None if status == "ok" else payload)
                idle.append(i)
            if self.timeout is not None:
                now = time.monotonic()
                for ref, (i, run, t0) in list(running.items()):
                    if now - t0 > self.timeout:
                        running.pop(ref)
                        ray.kill(actors[i])
                        actors[i] = actor_cls.remote(self.plugins)
                        on_done(run, None, f"timed out after {self.timeout:g} s")
                        idle.append(i)


class _RayWorker:
    """A Ray actor: runs many runs, one at a time, in its own process (one libsumo)."""

    def __init__(self, plugins: tuple[str, ...]) -> None:
        logging.getLogger().setLevel(logging.ERROR)
        self.plugins = plugins

    def run(self, run: PreparedRun) -> tuple[str, Any]:
        try:
            return "ok", execute(run, self.plugins)
        except Exception as exc:  # noqa: BLE001
            return "failed", _describe(exc)


#: Executors by ``--executor`` name.
EXECUTORS: dict[str, type[Executor]] = {"local": LocalExecutor, "ray": RayExecutor}
