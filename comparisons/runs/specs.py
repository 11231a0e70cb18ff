"""A model run as data: a registered model's name and its non-default settings (picklable).

Models are found only through the registry of ``cases.registry`` (built-in ones through the
``bearing_xcheck.models`` entry points); nothing here names a particular model.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from cases.case import Case
from cases.errors import CaseError
from cases.registry import ModelEntry, model_entry, registered_models
from cases.response import Response


def _format_value(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


@dataclass(frozen=True)
class ModelSpec:
    """A registered model by name with the settings fields that differ from its defaults.

    ``overrides``: ``((field, value), ...)``; each field must exist in the model's settings
    dataclass and the resulting settings are validated when the spec is made.
    """

    model: str
    overrides: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self) -> None:
        entry = self.entry
        known = {f.name for f in dataclasses.fields(entry.settings_type)}
        for name, _ in self.overrides:
            if name not in known:
                raise CaseError(f"{self.model}.{name}: unknown setting; allowed: {sorted(known)}")
        self.settings  # noqa: B018 - validates the values (the settings dataclass raises CaseError)

    @classmethod
    def of(cls, model: str, **overrides: Any) -> ModelSpec:
        """``ModelSpec.of("multibody", cage="free")``: keeps only the values that differ from the defaults."""
        defaults = model_entry(model).default_settings()
        return cls(model, tuple((k, v) for k, v in overrides.items() if getattr(defaults, k, object()) != v))

    @property
    def entry(self) -> ModelEntry:
        return model_entry(self.model)

    @property
    def settings(self) -> Any:
        """The model's settings dataclass with the overrides applied (defaults elsewhere)."""
        return dataclasses.replace(self.entry.default_settings(), **dict(self.overrides))

    @property
    def label(self) -> str:
        """Name of the source in reports: the model, then each non-default setting.

        A string setting with fixed choices shows its value (``multibody-free``); any other shows
        ``field=value`` (``lumped-max_step_s=5e-06``).
        """
        defaults = self.entry.default_settings()
        fields = {f.name: f for f in dataclasses.fields(self.entry.settings_type)}
        parts = [self.model]
        for name, value in self.overrides:
            if getattr(defaults, name) == value:
                continue
            parts.append(str(value) if "choices" in fields[name].metadata else f"{name}={_format_value(value)}")
        return "-".join(parts)


def available_models() -> list[str]:
    """Registered models that can run here (e.g. multibody needs Exudyn)."""
    return [name for name, entry in registered_models().items() if entry.unavailable_reason() is None]


def default_specs() -> list[ModelSpec]:
    """Every available registered model with its default settings."""
    return [ModelSpec(name) for name in available_models()]


def run_model(spec: ModelSpec, case: Case, progress: Callable[[float], None] | None = None) -> Response:
    """Simulate ``case`` with the model ``spec`` names; ``progress(simulated_s)`` where the model reports it."""
    entry = spec.entry
    reason = entry.unavailable_reason()
    if reason is not None:
        raise CaseError(f"model: {spec.model} cannot run here: {reason}")
    return entry.run(case, spec.settings, progress)
