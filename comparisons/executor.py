"""Run many (model, case) jobs: local processes on every core by default, or an existing Dask
distributed scheduler for sweeps beyond one machine. Results come back in the order of the jobs."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

from cases.case import Case
from cases.response import Response
from comparisons.cache import CachedRun, cached_run
from comparisons.models import ModelSpec

Progress = Callable[[int, int], None]


@dataclass(frozen=True)
class RunBatch:
    """The responses of a batch, in job order, and how many had to be computed."""

    responses: list[Response]
    computed: int


def _job(spec: ModelSpec, case: Case, cache_dir: Path | None) -> CachedRun:
    return cached_run(spec, case, cache_dir)


def run_jobs(
    jobs: Sequence[tuple[ModelSpec, Case]],
    cache_dir: Path | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Progress | None = None,
) -> RunBatch:
    """Run every job; ``scheduler`` is a Dask scheduler address (e.g. ``tcp://host:8786``).

    With a cache, each result is written by the worker that computed it, as soon as it is done.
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
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(_job, spec, case, cache_dir): index for index, (spec, case) in enumerate(jobs)}
        for done, future in enumerate(as_completed(futures), start=1):
            results[futures[future]] = future.result()
            if progress:
                progress(done, len(jobs))


def _run_dask(jobs, cache_dir, scheduler, results, progress) -> None:
    from dask.distributed import Client, as_completed as dask_as_completed

    with Client(scheduler) as client:
        futures = [client.submit(_job, spec, case, cache_dir, pure=False) for spec, case in jobs]
        index_of = {future.key: index for index, future in enumerate(futures)}
        for done, future in enumerate(dask_as_completed(futures), start=1):
            results[index_of[future.key]] = future.result()
            if progress:
                progress(done, len(jobs))
