"""The one interface every fidelity exports, and the registry ``comparisons`` finds them in.

A model package (``lumped``, ``multibody``, a later one) exports ``MODEL = ModelEntry(...)``:
its name, a frozen settings dataclass whose fields all have defaults (units in the names;
string fields with a fixed set of values list them in ``field(metadata={"choices": ...})``,
and ``metadata={"help": ...}`` gives the CLI's help line), ``simulate(case, settings,
progress=None) -> Response`` (``progress(simulated_s)`` where the model reports it), the
package whose source files are hashed into cache keys, and the versions of the engines it
runs on. Built-in models are listed in the ``bearing_xcheck.models`` entry-point group of
``pyproject.toml``; :func:`register` adds one at run time (e.g. in a test).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from importlib import metadata
from typing import Any

from cases.case import Case
from cases.defects import require_parts
from cases.errors import CaseError
from cases.response import Response

ENTRY_POINT_GROUP = "bearing_xcheck.models"


def package_versions(*distributions: str) -> dict[str, str]:
    """Installed version of each distribution, ``"not installed"`` where absent."""
    versions = {}
    for name in distributions:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


@dataclass(frozen=True)
class ModelEntry:
    """A fidelity behind the common interface.

    ``settings_type``: frozen dataclass, every field defaulted. ``simulate(case, settings,
    progress)``: the run. ``source_packages``: importable packages whose source files enter the
    cache key (``cases`` is always added). ``engine_versions()``: e.g. ``{"numba": "0.60.0"}``.
    ``unavailable_reason()``: ``None`` when the model can run here, else why not (e.g. Exudyn
    missing). ``description``: one line for reports. ``assumption_fields``: the settings
    fields the assumptions report varies, each with the values to try (``None``: every
    non-default choice of the field).
    """

    name: str
    settings_type: type
    simulate: Callable[..., Response]
    source_packages: tuple[str, ...]
    engine_versions: Callable[[], dict[str, str]] = dict
    unavailable_reason: Callable[[], str | None] = lambda: None
    description: str = ""
    assumption_fields: tuple[tuple[str, tuple[Any, ...] | None], ...] = ()
    supported_parts: tuple[str, ...] = ("outer",)
    """The parts (``cases.defects.PARTS``) whose defects the model carries; ``run`` refuses a case with a
    defect on any other part (CaseError naming ``defects[i].part``) before simulating."""

    def __post_init__(self) -> None:
        if not dataclasses.is_dataclass(self.settings_type):
            raise TypeError(f"model {self.name!r}: settings_type must be a dataclass")
        missing = [
            f.name for f in dataclasses.fields(self.settings_type)
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
        ]
        if missing:
            raise TypeError(f"model {self.name!r}: settings fields without a default: {missing}")

    def default_settings(self) -> Any:
        return self.settings_type()

    def run(self, case: Case, settings: Any = None, progress: Callable[[float], None] | None = None) -> Response:
        """Simulate ``case`` with ``settings`` (default settings when ``None``), refusing a defect on a
        part the model does not carry (``supported_parts``)."""
        require_parts(case.defects, self.supported_parts, self.name)
        return self.simulate(case, settings if settings is not None else self.default_settings(), progress)


_REGISTERED: dict[str, ModelEntry] = {}
_LOADED = False


def register(entry: ModelEntry) -> ModelEntry:
    """Add (or replace) a model at run time; returns it."""
    _REGISTERED[entry.name] = entry
    return entry


def unregister(name: str) -> None:
    """Remove a model registered at run time (tests clean up with it)."""
    _REGISTERED.pop(name, None)


class RegistryError(RuntimeError):
    """An installed model entry point that cannot be loaded (a broken installation, not bad input)."""


def _load_entry_points() -> None:
    """Load every built-in model, all or nothing: a failing entry point registers none of them."""
    global _LOADED
    if _LOADED:
        return
    found: dict[str, ModelEntry] = {}
    for point in metadata.entry_points(group=ENTRY_POINT_GROUP):
        try:
            entry = point.load()
        except Exception as error:
            raise RegistryError(f"entry point {point.name!r} = {point.value!r} of {ENTRY_POINT_GROUP} failed to load: "
                                f"{type(error).__name__}: {error}; no model was registered") from error
        if not isinstance(entry, ModelEntry):
            raise RegistryError(f"entry point {point.name!r} = {point.value!r} of {ENTRY_POINT_GROUP} is not a "
                                f"ModelEntry (got {type(entry).__name__}); no model was registered")
        found.setdefault(entry.name, entry)
    merged = found | _REGISTERED  # built-in ones first; a model registered at run time keeps its entry
    _REGISTERED.clear()
    _REGISTERED.update(merged)
    _LOADED = True


def registered_models() -> dict[str, ModelEntry]:
    """Every model known here, by name (built-in ones first, in entry-point order)."""
    _load_entry_points()
    return dict(_REGISTERED)


def model_entry(name: str) -> ModelEntry:
    """The model called ``name``; a CaseError lists the known names otherwise."""
    models = registered_models()
    if name not in models:
        raise CaseError(f"model: unknown model {name!r}; allowed: {sorted(models)}")
    return models[name]
