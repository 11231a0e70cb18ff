"""The multibody model's entry in the model registry (``cases.registry``); imports no Exudyn."""

from __future__ import annotations

import importlib.util
from collections.abc import Callable

from cases.case import Case
from cases.registry import ModelEntry, package_versions
from cases.response import Response
from multibody.settings import CARRIED_PARTS, MODEL_NAME, MultibodySettings


def _simulate(case: Case, settings: MultibodySettings, progress: Callable[[float], None] | None = None) -> Response:
    from multibody.simulate import simulate

    return simulate(case, settings, progress=progress)


def _unavailable_reason() -> str | None:
    if importlib.util.find_spec("exudyn") is None:
        return "Exudyn is not installed (pip install exudyn)"
    return None


MODEL = ModelEntry(
    name=MODEL_NAME,
    settings_type=MultibodySettings,
    simulate=_simulate,
    source_packages=("multibody", "meshes"),
    engine_versions=lambda: package_versions("exudyn", "trimesh", "manifold3d", "numpy"),
    unavailable_reason=_unavailable_reason,
    assumption_fields=(("outer", ("planar",)), ("cage", None), ("footprint", None)),
    supported_parts=CARRIED_PARTS,  # inner, ball: mesh3d with the kinematic cage only (inner_field, ball_surface)
    description="Exudyn multibody model: individual balls, cage, notched outer- and inner-ring geometry",
)
