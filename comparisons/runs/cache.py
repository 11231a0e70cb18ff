"""On-disk cache of model runs, keyed by everything that can change a run's result.

The key is the SHA-256 of: the whole case, the model's whole resolved settings (defaults
included), a hash of every source file of the model's packages and of ``cases``, and the
versions of the engines the model runs on. A change of any of them (a new default, an edited
kernel, another Exudyn) gives a new key, so a cache cannot return a run of an older model.
Each run is ``<key>.npz`` with ``<key>.json`` beside it holding the key's contents (readable:
it says why a run was or was not reused); both are written atomically, the .npz last, so a
sweep killed halfway leaves only whole results and resumes where it stopped.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib.util
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cases.atomic_io import write_text_atomic
from cases.case import Case
from cases.response import Response
from comparisons.runs.specs import ModelSpec, run_model

ALWAYS_HASHED_PACKAGES = ("cases",)


@functools.cache
def source_hash(package: str) -> str:
    """SHA-256 over the relative paths and bytes of every ``.py`` file of an importable package."""
    spec = importlib.util.find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        raise ValueError(f"{package!r} is not an importable package")
    digest = hashlib.sha256()
    for root in spec.submodule_search_locations:
        root_path = Path(root)
        for path in sorted(root_path.rglob("*.py")):
            digest.update(str(path.relative_to(root_path)).encode("utf-8") + b"\0")
            digest.update(path.read_bytes() + b"\0")
    return digest.hexdigest()


def key_contents(spec: ModelSpec, case: Case) -> dict[str, Any]:
    """What the cache key hashes, as plain JSON-able values."""
    entry = spec.entry
    packages = sorted(set(ALWAYS_HASHED_PACKAGES) | set(entry.source_packages))
    return {
        "model": spec.model,
        "settings": dataclasses.asdict(spec.settings),
        "case": dataclasses.asdict(case),
        "source_sha256": {package: source_hash(package) for package in packages},
        "engine_versions": entry.engine_versions(),
    }


def _canonical(contents: dict[str, Any]) -> str:
    return json.dumps(contents, sort_keys=True, indent=1, default=repr)


def _key(canonical_contents: str) -> str:
    return hashlib.sha256(canonical_contents.encode("utf-8")).hexdigest()[:32]


def run_key(spec: ModelSpec, case: Case) -> str:
    """The first 32 hex digits of the SHA-256 of :func:`key_contents`."""
    return _key(_canonical(key_contents(spec, case)))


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
    contents = _canonical(key_contents(spec, case))
    path = Path(cache_dir) / f"{_key(contents)}.npz"
    if path.exists():
        return CachedRun(Response.load_npz(path), False)
    response = run_model(spec, case, progress)
    write_text_atomic(path.with_suffix(".json"), contents + "\n")
    response.save_npz(path)  # last: a run is in the cache once its .npz is
    return CachedRun(response, True)
