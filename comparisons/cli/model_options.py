"""CLI options generated from the registered models' settings dataclasses.

Every settings field of a simple type (str, float, int, bool) becomes one option with the same
name on every command: ``--outer``, ``--cage``, ``--deviation-law``, ``--max-step-s``. A field
name that two models share, or that a command already uses, is prefixed with its model
(``--lumped-max-step-s``). ``--models`` picks which registered models run (default: every one
that can run here).
"""

from __future__ import annotations

import argparse
import dataclasses
from typing import Any

from cases.errors import CaseError
from cases.registry import registered_models
from comparisons.runs.specs import ModelSpec, available_models

RESERVED = {"out", "cache", "workers", "scheduler", "models", "measured", "channel", "baseline", "case", "cases"}
_TYPES = {"str": str, "float": float, "int": int, "bool": "bool"}


def _parse_bool(text: str) -> bool:
    lowered = text.strip().lower()
    if lowered in ("true", "yes", "1", "on"):
        return True
    if lowered in ("false", "no", "0", "off"):
        return False
    raise argparse.ArgumentTypeError(f"expected true or false, got {text!r}")


@dataclasses.dataclass(frozen=True)
class SettingOption:
    """One generated option: the model and settings field it sets."""

    model: str
    field: dataclasses.Field
    flag: str

    @property
    def dest(self) -> str:
        return f"setting__{self.model}__{self.field.name}"

    def add_to(self, group: argparse._ArgumentGroup) -> None:
        kind = _TYPES[str(self.field.type)]
        default = self.field.default
        choices = self.field.metadata.get("choices")
        help_text = f"{self.field.metadata.get('help', self.field.name.replace('_', ' '))} (default {default})"
        group.add_argument(
            self.flag, dest=self.dest, default=None, choices=choices, help=help_text,
            type=_parse_bool if kind == "bool" else kind, metavar=None if choices else kind.__name__.upper()
            if kind != "bool" else "BOOL",
        )


def setting_options() -> list[SettingOption]:
    """The generated options of every registered model, in registry and field order."""
    models = registered_models()
    counts: dict[str, int] = {}
    for entry in models.values():
        for f in dataclasses.fields(entry.settings_type):
            counts[f.name] = counts.get(f.name, 0) + 1
    options = []
    for name, entry in models.items():
        for f in dataclasses.fields(entry.settings_type):
            if str(f.type) not in _TYPES:
                continue
            shared = counts[f.name] > 1 or f.name in RESERVED
            stem = f"{name}_{f.name}" if shared else f.name
            options.append(SettingOption(name, f, "--" + stem.replace("_", "-")))
    return options


def _model_list(text: str) -> list[str]:
    names = [name.strip() for name in text.split(",") if name.strip()]
    known = sorted(registered_models())
    unknown = [name for name in names if name not in known]
    if not names or unknown:
        raise argparse.ArgumentTypeError(f"expected a comma-separated list of {known}, got {text!r}")
    return names


def add_model_options(parser: argparse.ArgumentParser, models: list[str] | None = None, select: bool = True) -> None:
    """``--models`` (when ``select``) and the generated settings options of ``models`` (default: all)."""
    if select:
        parser.add_argument("--models", type=_model_list, default=None, metavar="NAME[,NAME]",
                            help=f"models to run (default: every one that can run here; registered: "
                                 f"{', '.join(registered_models())})")
    groups: dict[str, argparse._ArgumentGroup] = {}
    for option in setting_options():
        if models is not None and option.model not in models:
            continue
        if option.model not in groups:
            groups[option.model] = parser.add_argument_group(f"{option.model} settings")
        option.add_to(groups[option.model])


def _spec(model: str, arguments: argparse.Namespace, options: list[SettingOption]) -> ModelSpec:
    overrides: dict[str, Any] = {}
    flags = {}
    for option in options:
        value = getattr(arguments, option.dest, None)
        if option.model == model and value is not None:
            overrides[option.field.name] = value
            flags[option.field.name] = option.flag
    try:
        return ModelSpec.of(model, **overrides)
    except CaseError as error:  # name the option the user typed, not the dataclass field
        text = str(error)
        for name, flag in flags.items():
            if text.startswith(f"{name}:") or text.startswith(f"{model}.{name}:"):
                raise CaseError(flag + text[text.index(":"):]) from None
        raise


def specs_from_arguments(arguments: argparse.Namespace) -> list[ModelSpec]:
    """One spec per model chosen by ``--models`` (default: every available one), with the settings given."""
    options = setting_options()
    chosen = getattr(arguments, "models", None) or available_models()
    for option in options:
        if option.model not in chosen and getattr(arguments, option.dest, None) is not None:
            raise CaseError(f"{option.flag}: a setting of {option.model}, which --models {','.join(chosen)} leaves out")
    return [_spec(model, arguments, options) for model in chosen]


def single_spec(model: str, arguments: argparse.Namespace) -> ModelSpec:
    """The spec of one model's own command (``bearing-xcheck lumped ...``)."""
    return _spec(model, arguments, setting_options())
