"""The fidelities the comparisons can run, behind one interface: Case -> Response."""

from __future__ import annotations

from collections.abc import Callable

from cases.case import Case
from cases.response import Response
from lumped import LumpedSettings
from lumped import simulate as simulate_lumped

ModelRunner = Callable[[Case], Response]


def lumped_runner(deviation_law: str = "asymptotic") -> ModelRunner:
    """The lumped asymptotic model with the named deviation law."""
    settings = LumpedSettings(deviation_law=deviation_law)
    return lambda case: simulate_lumped(case, settings)


def available_models() -> dict[str, ModelRunner]:
    """Every model installed here, by name, with its default settings."""
    return {"lumped": lumped_runner()}
