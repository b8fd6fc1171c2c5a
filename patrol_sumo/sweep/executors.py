"""Executors: run prepared runs in long-lived workers, isolating crashes and timeouts.

``LocalExecutor`` uses worker processes on this machine (spawned, one libsumo each); ``RayExecutor``
uses Ray actors, on a local Ray instance or an existing cluster. Both call ``on_done`` in the driver
for every run, with the result or the error, so the driver alone writes results.
"""

from __future__ import annotations

import contextlib
import logging
import multiprocessing as mp
import os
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


def available_cpus() -> int:
    """The CPUs this process may run on (its affinity, not the machine's count), at least 1."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # no affinity on this platform (macOS, Windows)
        return max(1, os.cpu_count() or 1)


class Executor(ABC):
    """Runs prepared runs and reports each one back.

    Args:
        jobs: Number of workers; ``None``: as many as the executor can use (the CPUs this
            process may use; a Ray cluster's CPUs).
        timeout: Wall-time limit per run (s); ``None`` for none.
        plugins: Modules each worker imports first.
    """

    def __init__(
        self, jobs: int | None = None, timeout: float | None = None, plugins: tuple[str, ...] = ()
    ) -> None:
        if jobs is not None and jobs < 1:
            raise ValueError("jobs must be at least 1")
        self.requested = jobs
        self.timeout = timeout
        self.plugins = plugins
        #: Where workers write finished runs themselves (set by the sweep runner); ``None``: the driver does.
        self.write_to: Path | None = None

    @property
    @abstractmethod
    def jobs(self) -> int:
        """How many workers run at most (the request, or what the executor can use)."""

    def workers_for(self, runs: int) -> int:
        """How many workers a call with ``runs`` runs starts (no more than there are runs)."""
        return max(1, min(self.jobs, runs))

    def describe(self, runs: int) -> str:
        """Where ``runs`` runs go, for the first line of a sweep: ``"8 local workers"``."""
        n = self.workers_for(runs)
        return f"{n} local worker{'s' * (n != 1)}"

    @abstractmethod
    def run(self, runs: list[PreparedRun], on_done: OnDone) -> None:
        """Run every run, calling ``on_done`` as each finishes or fails.

        Workers start for the call and stop after it, unless the executor is used as a context
        manager (``with executor: …``): then they are kept for every call inside it (a training
        calls it once per generation, and a worker's start costs seconds).
        """

    def __enter__(self) -> Executor:
        # contexts nest: a plan holds its workers over the sweeps it runs, each of which enters too
        self._depth = getattr(self, "_depth", 0) + 1
        return self

    def __exit__(self, *exc: object) -> None:
        self._depth -= 1
        if not self._depth:
            self.close()

    @property
    def keeps_workers(self) -> bool:
        """Whether workers outlive :meth:`run` (inside ``with executor:``)."""
        return getattr(self, "_depth", 0) > 0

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
        with contextlib.suppress(BrokenPipeError, OSError):
            conn.send(("started", None))  # the run's clock starts now, not while this process started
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
    sent: float = 0.0
    started: float | None = None  # when the worker said it began the run


def _stop(workers: list[_Worker]) -> None:
    for w in workers:
        with contextlib.suppress(BrokenPipeError, OSError):
            w.conn.send(None)
    for w in workers:
        w.process.join(timeout=2)
        if w.process.is_alive():
            w.process.kill()


#: How long a new worker process may take to start (import) before its run counts as failed (s).
WORKER_START_GRACE = 120.0


class LocalExecutor(Executor):
    """Worker processes on this machine; a crashed or overdue worker is replaced.

    Without ``jobs``, one worker per CPU this process may use (:func:`available_cpus`).
    """

    _kept: list[_Worker] | None = None

    @property
    def jobs(self) -> int:  # noqa: D102
        return self.requested or available_cpus()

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
        workers += [self._spawn(ctx) for _ in range(self.workers_for(len(runs)) - len(workers))]
        finished = False
        try:
            while pending or any(w.run is not None for w in workers):
                for w in workers:
                    if w.run is None and pending:
                        w.run, w.sent, w.started = pending.popleft(), time.monotonic(), None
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
                        if status == "started":
                            w.started = time.monotonic()
                            continue
                        run, w.run = w.run, None
                        if status == "ok":
                            on_done(run, payload, None)
                        else:
                            on_done(run, None, payload)
                    elif not w.process.is_alive():
                        self._fail(workers, i, ctx, on_done, f"worker died (exit code {w.process.exitcode})")
                    elif self.timeout is not None and self._overdue(w):
                        why = (
                            f"timed out after {self.timeout:g} s" if w.started else "its worker did not start"
                        )
                        self._fail(workers, i, ctx, on_done, why)
            finished = True
        finally:
            if finished and self.keeps_workers:
                self._kept = workers  # every one idle
            else:
                _stop(workers)

    def close(self) -> None:  # noqa: D102
        workers, self._kept = self._kept or [], None
        _stop(workers)

    def _overdue(self, w: _Worker) -> bool:
        """Past the timeout since the worker began the run (a starting worker gets a longer grace)."""
        assert self.timeout is not None
        now = time.monotonic()
        if w.started is None:  # still importing (a loaded machine): only a worker that never starts
            return now - w.sent > max(self.timeout, WORKER_START_GRACE)
        return now - w.started > self.timeout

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


#: How many times a run is started on a Ray actor that dies under it before it counts as failed.
RAY_ATTEMPTS = 3
#: How long a sweep whose Ray actors have all died waits for the cluster to have a free CPU (s).
RAY_WAIT_FOR_CPU = 60.0


class RayExecutor(Executor):
    """Ray actors (long-lived workers, one CPU each) on an existing cluster or a local instance.

    Without ``jobs``, one actor per CPU the cluster has when the executor connects; ``jobs``
    caps that. An actor that dies (its node lost, its process killed) has its run started again
    on another actor (up to :data:`RAY_ATTEMPTS` times); a replacement actor is started while the
    cluster has a free CPU. Every run is reported once. Workers need the scenario folders (and
    any data they name) at the same paths.

    Args:
        jobs: Most actors; ``None``: the cluster's CPUs.
        timeout: Wall-time limit per run (s).
        plugins: Modules each actor imports first.
        address: Ray cluster address (``"auto"``, ``"ray://host:10001"``); ``None`` starts a local instance.
    """

    def __init__(
        self,
        jobs: int | None = None,
        timeout: float | None = None,
        plugins: tuple[str, ...] = (),
        address: str | None = None,
    ) -> None:
        super().__init__(jobs, timeout, plugins)
        self.address = address

    _ray: Any = None
    _started_here = False
    _actors: list[Any] | None = None
    _cpus = 0
    _nodes = 0

    def _connect(self) -> Any:
        """Ray, initialised (a local instance, or the cluster at ``address``), its CPUs counted."""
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
                cpus = self.requested or available_cpus()
                ray.init(num_cpus=cpus, include_dashboard=False, log_to_driver=False)
        self._ray = ray
        self._cpus = int(ray.cluster_resources().get("CPU", 0))
        nodes: list[dict[str, Any]] = ray.nodes()  # type: ignore[no-untyped-call]
        self._nodes = len([n for n in nodes if n.get("Alive") and n.get("Resources", {}).get("CPU", 0) > 0])
        log.info("Ray: %d CPUs on %d nodes", self._cpus, self._nodes)
        return ray

    @property
    def jobs(self) -> int:  # noqa: D102
        self._connect()
        cpus = max(1, self._cpus)
        return min(self.requested, cpus) if self.requested else cpus

    def describe(self, runs: int) -> str:  # noqa: D102
        n = self.workers_for(runs)
        return f"{n} Ray actor{'s' * (n != 1)} on {self._nodes} node{'s' * (self._nodes != 1)}"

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
        actors += [actor_cls.remote(self.plugins) for _ in range(self.workers_for(len(runs)) - len(actors))]
        self._actors = actors
        running: dict[Any, tuple[Any, PreparedRun, float]] = {}
        idle = list(actors)
        attempts: dict[str, int] = {}
        no_actor_since: float | None = None

        def lost(actor: Any, run: PreparedRun, why: str) -> None:
            """``actor`` died running ``run``: drop it, run it again elsewhere, replace it if we can."""
            actors.remove(actor)
            attempts[run.key] = attempts.get(run.key, 0) + 1
            if attempts[run.key] < RAY_ATTEMPTS:
                log.warning("a Ray actor died running %s (%s); starting it again on another", run.key, why)
                pending.appendleft(run)
            else:
                on_done(run, None, f"worker died {attempts[run.key]} times running it: {why}")
            if ray.available_resources().get("CPU", 0) >= 1:
                fresh = actor_cls.remote(self.plugins)
                actors.append(fresh)
                idle.append(fresh)

        while pending or running:
            while idle and pending:
                actor = idle.pop()
                run = pending.popleft()
                running[actor.run.remote(run)] = (actor, run, time.monotonic())
            if pending and not actors and not running:  # every actor died and none could be replaced
                no_actor_since = no_actor_since or time.monotonic()
                if ray.available_resources().get("CPU", 0) >= 1:
                    fresh = actor_cls.remote(self.plugins)
                    actors.append(fresh)
                    idle.append(fresh)
                    no_actor_since = None
                elif time.monotonic() - no_actor_since > RAY_WAIT_FOR_CPU:
                    while pending:
                        on_done(pending.popleft(), None, "no Ray actor left: the cluster has no free CPU")
                else:
                    time.sleep(0.5)
                continue
            done, _ = ray.wait(list(running), num_returns=1, timeout=0.5)
            for ref in done:
                actor, run, _ = running.pop(ref)
                try:
                    status, payload = ray.get(ref)
                except ray.exceptions.RayActorError as exc:
                    lost(actor, run, str(exc).splitlines()[0] if str(exc) else type(exc).__name__)
                    continue
                on_done(run, payload if status == "ok" else None, None if status == "ok" else payload)
                idle.append(actor)
            if self.timeout is not None:
                now = time.monotonic()
                for ref, (actor, run, t0) in list(running.items()):
                    if now - t0 > self.timeout:
                        running.pop(ref)
                        ray.kill(actor)
                        fresh = actor_cls.remote(self.plugins)
                        actors[actors.index(actor)] = fresh
                        on_done(run, None, f"timed out after {self.timeout:g} s")
                        idle.append(fresh)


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
