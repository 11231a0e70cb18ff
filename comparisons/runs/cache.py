"""On-disk cache of model runs, keyed by a hash of the case, the model settings and the version.

One ``<key>.npz`` per run, written atomically (temporary file, then rename), so a sweep killed
halfway leaves only whole results and resumes where it stopped.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from collections.abc import Callable
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from cases.case import Case
from cases.response import Response
from comparisons.runs.specs import ModelSpec, run_model


def package_version() -> str:
    try:
        return metadata.version("bearing-xcheck")
    except metadata.PackageNotFoundError:
        return "unknown"


def run_key(spec: ModelSpec, case: Case) -> str:
    """SHA-256 of every field of the case, the model and its options, and the package version."""
    payload = {
        "case": dataclasses.asdict(case),
        "model": spec.model,
        "options": list(spec.options),
        "version": package_version(),
    }
    return hashlib.sha256(json.dumps(payload, sort_keys=True, default=repr).encode("utf-8")).hexdigest()[:32]


@dataclass(frozen=True)
class CachedRun:
    """A response and whether it was computed now (False: read from the cache)."""

    response: Response
    computed: bool


def cached_run(
    spec: ModelSpec, case: Case, cache_dir: Path | None, progress: Callable[[float], None] | None = None
) -> CachedRun:
    """The response of ``spec`` on ``case``: from ``cache_dir`` if there, else computed and stored.

    ``progress(simulated_s)`` is passed to models that report it.
    """
    if cache_dir is None:
        return CachedRun(run_model(spec, case, progress), True)
    path = Path(cache_dir) / f"{run_key(spec, case)}.npz"
    if path.exists():
        return CachedRun(Response.load_npz(path), False)
    response = run_model(spec, case, progress)
    response.save_npz(path)
    return CachedRun(response, True)
