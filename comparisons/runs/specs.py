"""The fidelities the comparisons can run, behind one interface: (ModelSpec, Case) -> Response."""

from __future__ import annotations

import importlib.util
from collections.abc import Callable
from dataclasses import dataclass

from cases.case import Case
from cases.errors import CaseError
from cases.response import Response

LUMPED_LAWS = ("asymptotic", "literal", "rectangular", "geometric")
MULTIBODY_OUTER = ("planar", "torus")  # mesh3d is refused by multibody (see its README section)
MULTIBODY_CAGE = ("kinematic", "free")


@dataclass(frozen=True)
class ModelSpec:
    """A model by name with its options (picklable, so it can run in another process).

    ``lumped``: option ``deviation_law`` and ``contact_law``; ``multibody``: ``outer``, ``cage``.
    """

    model: str
    options: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        if self.model not in ("lumped", "multibody"):
            raise CaseError(f"model: unknown model {self.model!r}; allowed: ['lumped', 'multibody']")

    @property
    def label(self) -> str:
        """Name of the source in reports: the model, plus any option that is not its default."""
        defaults = {"deviation_law": "asymptotic", "contact_law": "hertz", "outer": "planar", "cage": "kinematic"}
        extras = [value for key, value in self.options if defaults.get(key) != value]
        return "-".join([self.model, *extras])

    def option(self, key: str, default: str) -> str:
        return dict(self.options).get(key, default)


def multibody_available() -> bool:
    """Whether the multibody package is installed here."""
    return importlib.util.find_spec("multibody") is not None


def default_specs(multibody_outer: str = "planar") -> list[ModelSpec]:
    """The lumped model, and the multibody model where it is installed."""
    specs = [ModelSpec("lumped")]
    if multibody_available():
        specs.append(ModelSpec("multibody", (("outer", multibody_outer),)))
    return specs


def run_model(spec: ModelSpec, case: Case, progress: Callable[[float], None] | None = None) -> Response:
    """Simulate ``case`` with the model ``spec`` names; ``progress(simulated_s)`` where the model reports it."""
    if spec.model == "lumped":
        from lumped import LumpedSettings, simulate

        settings = LumpedSettings(
            deviation_law=spec.option("deviation_law", "asymptotic"), contact_law=spec.option("contact_law", "hertz")
        )
        return simulate(case, settings)
    from multibody import MultibodySettings
    from multibody import simulate as simulate_multibody

    settings = MultibodySettings(outer=spec.option("outer", "planar"), cage=spec.option("cage", "kinematic"))
    return simulate_multibody(case, settings, progress=progress)
