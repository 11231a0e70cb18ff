"""The lumped model's entry in the model registry (``cases.registry``); imports no numba until a run."""

from __future__ import annotations

from collections.abc import Callable

from cases.case import Case
from cases.registry import ModelEntry, package_versions
from cases.response import Response
from lumped.settings import MODEL_NAME, LumpedSettings


def _simulate(case: Case, settings: LumpedSettings, progress: Callable[[float], None] | None = None) -> Response:
    from lumped.simulate import simulate  # the numba kernel: loaded when a model runs, not with the registry

    return simulate(case, settings)


MODEL = ModelEntry(
    name=MODEL_NAME,
    settings_type=LumpedSettings,
    simulate=_simulate,
    source_packages=("lumped",),
    supported_parts=("outer", "inner", "ball"),  # lumped.part_deviation (issue 19)
    engine_versions=lambda: package_versions("numba", "numpy"),
    description="Li et al. 2022 2-DOF asymptotic model (eqs 1-19), numba RK4",
    # "power" at its default exponent 1.5 is Hertz itself: the assumptions report tries "linear" only
    assumption_fields=(("deviation_law", None), ("contact_law", ("linear",))),
)
