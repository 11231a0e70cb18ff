"""Run many (model, case) jobs: local processes on every core by default, or an existing Dask
distributed scheduler for sweeps beyond one machine. Results come back in the order of the jobs."""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

from cases.case import Case
from cases.response import Response
from comparisons.runs.cache import CachedRun, cached_run
from comparisons.runs.specs import ModelSpec

Progress = Callable[[float, int], None]
_PROGRESS_POLL_S = 0.5


@dataclass(frozen=True)
class RunBatch:
    """The responses of a batch, in job order, and how many had to be computed."""

    responses: list[Response]
    computed: int


def _job(spec: ModelSpec, case: Case, cache_dir: Path | None, queue=None, index: int = 0) -> CachedRun:
    """One run; with a queue, report (index, simulated fraction) to the parent as the model goes."""
    duration_s = case.simulation.duration_s
    report = None if queue is None else (lambda simulated_s: queue.put((index, min(simulated_s / duration_s, 1.0))))
    return cached_run(spec, case, cache_dir, report)


def run_jobs(
    jobs: Sequence[tuple[ModelSpec, Case]],
    cache_dir: Path | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Progress | None = None,
) -> RunBatch:
    """Run every job; ``scheduler`` is a Dask scheduler address (e.g. ``tcp://host:8786``).

    With a cache, each result is written by the worker that computed it, as soon as it is done.
    ``progress(done, total)`` counts runs; on local processes ``done`` includes the simulated
    fraction of the runs still going (for models that report it), so long runs show movement.
    """
    results: list[CachedRun | None] = [None] * len(jobs)
    if scheduler is not None:
        _run_dask(jobs, cache_dir, scheduler, results, progress)
    else:
        _run_local(jobs, cache_dir, workers, results, progress)
    finished = [r for r in results if r is not None]
    return RunBatch([r.response for r in finished], sum(r.computed for r in finished))


def _run_local(jobs, cache_dir, workers, results, progress) -> None:
    workers = max(1, min(workers or os.cpu_count() or 1, len(jobs)))
    if workers == 1:
        for index, (spec, case) in enumerate(jobs):
            results[index] = _job(spec, case, cache_dir)
            if progress:
                progress(index + 1, len(jobs))
        return
    with multiprocessing.Manager() as manager, ProcessPoolExecutor(max_workers=workers) as pool:
        queue = manager.Queue() if progress else None
        futures = {pool.submit(_job, spec, case, cache_dir, queue, index): index for index, (spec, case) in enumerate(jobs)}
        fractions = [0.0] * len(jobs)
        pending = set(futures)
        while pending:
            finished, pending = wait(pending, timeout=_PROGRESS_POLL_S, return_when=FIRST_COMPLETED)
            for future in finished:
                results[futures[future]] = future.result()
                fractions[futures[future]] = 1.0
            while queue is not None and not queue.empty():
                index, fraction = queue.get()
                if results[index] is None:
                    fractions[index] = fraction
            if progress:
                progress(sum(fractions), len(jobs))


def _run_dask(jobs, cache_dir, scheduler, results, progress) -> None:
    from dask.distributed import Client
    from dask.distributed import as_completed as dask_as_completed

    with Client(scheduler) as client:
        futures = [client.submit(_job, spec, case, cache_dir, pure=False) for spec, case in jobs]
        index_of = {future.key: index for index, future in enumerate(futures)}
        for done, future in enumerate(dask_as_completed(futures), start=1):
            results[index_of[future.key]] = future.result()
            if progress:
                progress(done, len(jobs))
