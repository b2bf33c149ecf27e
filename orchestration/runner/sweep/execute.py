"""Running a sweep's cases on Ray: in-process local Ray by default, or an existing cluster.

One actor per worker (one CPU each, spread over the cluster's nodes) holds a
:class:`~fathom.orchestration.runner.sweep.case.CaseRunner`: the imports, the base scenario and the model are
paid once per worker, not per case. Each actor keeps two cases queued, so it never waits on the
driver between cases. The driver writes each result as it arrives (:class:`Store`), prints
progress (done, failed, errors, rate, ETA) and compacts the parts at the end. A worker process
that dies takes only its case with it: that case is recorded as an error and a new actor
replaces the old one.
"""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from fathom.environment import library_default
from fathom.orchestration.runner.sweep.case import CaseRunner, error_row
from fathom.orchestration.runner.sweep.spec import SweepSpec
from fathom.orchestration.runner.sweep.store import Store

# Ray's smallest object store; the cases return a few hundred bytes each
OBJECT_STORE_BYTES = 80 * 1024 * 1024
QUEUED_PER_WORKER = 2
START_ATTEMPTS = 3


def ray_init(address: str | None = None, num_cpus: int | None = None):
    """Connect to ``address``, or start the embedded local Ray (nothing to start by hand).
    Returns whether this call started it (and so should shut it down)."""
    import ray

    if ray.is_initialized():
        return False
    library_default("RAY_DEDUP_LOGS", "0")
    common = dict(include_dashboard=False, log_to_driver=False, logging_level=logging.WARNING,
                  configure_logging=True)
    if address:
        ray.init(address=address, **{k: v for k, v in common.items() if k != "include_dashboard"})
        return True
    # "local": a new in-process cluster even where RAY_ADDRESS names a running one. Ray gives
    # its raylet 30 s to register; on a heavily loaded machine that can pass: try again.
    for attempt in range(START_ATTEMPTS):
        try:
            ray.init(address="local", num_cpus=num_cpus or os.cpu_count() or 1, object_store_memory=OBJECT_STORE_BYTES,
                     **common)
            return True
        except Exception as exc:
            if "timed out during startup" not in str(exc) or attempt == START_ATTEMPTS - 1:
                raise
            ray.shutdown()
    return True


def _actor_class():
    import ray

    @ray.remote(num_cpus=1, max_restarts=0)
    class SweepWorker:
        def __init__(self, spec_json: str):
            self.runner = CaseRunner(SweepSpec.model_validate_json(spec_json), ray.get_runtime_context().get_node_id())
            try:
                self.runner.warm()
            except Exception:  # a base that cannot load: each case records the error itself
                pass

        def node(self) -> str:
            return self.runner.node_id

        def run(self, index: int, record_dir: str | None = None) -> dict:
            return self.runner.run(index, record_dir)

    return SweepWorker


@dataclass
class SweepOutcome:
    run_dir: Path
    cases: int
    ran: int  # cases run by this call (a resumed run skips the stored ones)
    skipped: int
    failed: int  # ran, did not succeed
    errors: int  # crashed
    wall_s: float
    startup_s: float  # Ray start and the workers' first import
    workers: int
    loop_s: float = 0.0  # from the workers being ready to the last case stored
    nodes: list[str] = field(default_factory=list)
    results: Path | None = None


class Progress:
    """Lines like ``[sweep] 40/150 (12 failed, 1 error) 2.1 cases/s, ETA 52 s`` every few seconds."""

    def __init__(self, total: int, already: int, say: Callable[[str], None] | None, every_s: float = 5.0):
        self.total, self.done, self.failed, self.errors = total, already, 0, 0
        self.ran = 0
        self.say, self.every_s = say, every_s
        self.t0 = time.perf_counter()
        self._next = self.t0 + every_s

    def add(self, row: dict) -> None:
        self.done += 1
        self.ran += 1
        if row.get("status") != "ok":
            self.errors += 1
        elif not row.get("success"):
            self.failed += 1
        now = time.perf_counter()
        if self.say and (now >= self._next or self.done == self.total):
            self._next = now + self.every_s
            self.say(self.line(now))

    def line(self, now: float | None = None) -> str:
        elapsed = (now or time.perf_counter()) - self.t0
        rate = self.ran / elapsed if elapsed > 0 else 0.0
        left = self.total - self.done
        eta = f"{left / rate:.0f} s" if rate > 0 else "-"
        return (f"{self.done}/{self.total} done ({self.failed} failed, {self.errors} error{'s' if self.errors != 1 else ''}), "
                f"{rate:.2f} cases/s, ETA {eta}")


def run_sweep(spec: SweepSpec, run_dir: str | Path, *, address: str | None = None, workers: int | None = None,
              progress: Callable[[str], None] | None = None, stop_after: int | None = None,
              record_failures: int = 0) -> SweepOutcome:
    """Run (or resume) ``spec`` into ``run_dir``. ``stop_after``: return after this many cases
    (an interruption, for tests and benchmarks; nothing is compacted then). ``record_failures``:
    replay this many failed cases afterwards with a Rerun recording (``RUN/recordings/case-N``)."""
    import ray

    t_start = time.perf_counter()
    store = Store(run_dir, spec)
    done = store.done()
    todo = [i for i in range(spec.cases) if i not in done]
    if stop_after is not None:
        todo_run = todo[:stop_after]
    else:
        todo_run = todo
    outcome = SweepOutcome(Path(run_dir), spec.cases, 0, len(done), 0, 0, 0.0, 0.0, 0)
    if done and progress:
        progress(f"resuming {run_dir}: {len(done)} of {spec.cases} cases stored, {len(todo)} to run")
    started = False
    try:
        if todo_run:
            started = ray_init(address, workers)
            n_workers = workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
            n_workers = min(n_workers, len(todo_run))
            Worker = _actor_class()
            spec_json = spec.model_dump_json()
            strategy = "SPREAD"

            def new_actor():
                return Worker.options(scheduling_strategy=strategy).remote(spec_json)

            actors = [new_actor() for _ in range(n_workers)]
            outcome.nodes = sorted(set(ray.get([a.node.remote() for a in actors])))
            outcome.workers = n_workers
            outcome.startup_s = time.perf_counter() - t_start
            prog = Progress(spec.cases, len(done), progress)
            t_loop = time.perf_counter()
            queue = list(reversed(todo_run))
            pending: dict = {}  # ObjectRef -> (actor slot, case)

            def submit(slot: int) -> None:
                if queue:
                    i = queue.pop()
                    pending[actors[slot].run.remote(i)] = (slot, i)

            for slot in range(n_workers):
                for _ in range(QUEUED_PER_WORKER):
                    submit(slot)
            while pending:
                ready, _ = ray.wait(list(pending), num_returns=1)
                ref = ready[0]
                slot, i = pending.pop(ref)
                try:
                    row = ray.get(ref)
                except ray.exceptions.RayActorError as exc:
                    row = error_row(i, f"worker died running case {i}: {exc}")
                    # the actor's other queued case died with it: give it back to the queue
                    for r, (s, j) in list(pending.items()):
                        if s == slot:
                            pending.pop(r)
                            queue.append(j)
                    actors[slot] = new_actor()
                    submit(slot)
                except ray.exceptions.RayTaskError as exc:  # CaseRunner catches, so: the machinery
                    row = error_row(i, f"case {i}: {exc}")
                store.write(row)
                prog.add(row)
                outcome.ran += 1
                outcome.errors += row.get("status") != "ok"
                outcome.failed += row.get("status") == "ok" and not row.get("success")
                submit(slot)
            outcome.loop_s = time.perf_counter() - t_loop
            if record_failures and stop_after is None:
                # on a cluster the workers' disks are not the run folder's: replay here instead
                _record_failures(store, None if address else actors, record_failures, progress)
        if stop_after is None or len(todo_run) == len(todo):
            outcome.results = store.compact()
    finally:
        if started:
            ray.shutdown()
    outcome.wall_s = time.perf_counter() - t_start
    return outcome


def _record_failures(store: Store, actors, n: int, progress) -> None:
    """Replay the first ``n`` failed or crashed cases with a Rerun recording each, on the
    workers (``actors``) or in this process (None)."""
    import pyarrow.compute as pc
    import ray

    from fathom.orchestration.runner.sweep.store import read_results

    t = read_results(store.dir)
    bad = t.filter(pc.or_(pc.not_equal(t["status"], "ok"), pc.invert(pc.fill_null(t["success"], False))))
    cases = sorted(bad.column("case").to_pylist())[:n]
    if not cases:
        return
    if progress:
        progress(f"recording {len(cases)} failed case(s) into {store.dir / 'recordings'}")
    folders = [str((store.dir / "recordings" / f"case-{i}").resolve()) for i in cases]
    if actors:
        ray.get([actors[k % len(actors)].run.remote(i, f) for k, (i, f) in enumerate(zip(cases, folders))])
    else:
        runner = CaseRunner(store.spec)
        for i, f in zip(cases, folders):
            runner.run(i, f)
