"""Which inner contact a case gets, and what the multibody model refuses about defect parts (issue 19).

An inner-race defect is seen through the notched inner ring's own geometry: its height field
(``meshes.heightfield`` with ``part = "inner"``, ray cast once per case from the ring's mesh at t = 0,
cached like the outer ring's) read in the ring's rotating frame by ``multibody.inner_raceway``. Only
``mesh3d`` with the kinematic cage carries it: the planar model has no such contact, the healthy
references refuse every defect, and the field contact has no friction, which the free cage's inner
traction needs. A ball defect's case takes this contact too, over the intact ring's field
(``multibody.ball_surface``: the pit read on the ball's own surface).
"""

from __future__ import annotations

from cases import Case, CaseError
from cases.defects import require_parts
from meshes.heightfield import HeightFieldSettings, ring_height_field
from multibody.ball_surface import has_ball_defects
from multibody.inner_raceway import InnerContactLaw, inner_contact_law
from multibody.settings import CARRIED_PARTS, MODEL_NAME, MultibodySettings


def has_inner_defects(case: Case) -> bool:
    """True if a defect of ``case`` sits on the inner race: its inner contact is then the field contact."""
    return any(defect.part == "inner" for defect in case.defects)


def require_supported_parts(case: Case, settings: MultibodySettings) -> None:
    """Refuse, naming the key, a part outside ``CARRIED_PARTS`` and an inner-race defect outside ``mesh3d`` with the
    kinematic cage (a ball defect: ``multibody.ball_surface.require_ball_defect_support``)."""
    require_parts(case.defects, CARRIED_PARTS, MODEL_NAME)
    if has_inner_defects(case) and (settings.outer != "mesh3d" or settings.cage != "kinematic"):
        index = next(i for i, defect in enumerate(case.defects) if defect.part == "inner")
        what = f"outer {settings.outer!r}" if settings.outer != "mesh3d" else "cage 'free' (no inner friction over the field)"
        raise CaseError(f"defects[{index}].part: 'inner' is outside the allowed values ['outer'] of the {MODEL_NAME} "
                        f"model with {what}; use --outer mesh3d with the kinematic cage (or the lumped model)")


def inner_ring_law(case: Case, settings: MultibodySettings) -> InnerContactLaw:
    """The inner contact law of ``case``: the intact torus, or the notched ring's height field (from the cache
    or built; the strips and cells of ``mesh3d``'s outer contact: ``slice_spacing_m``, ``across_slice_m``)."""
    if not has_inner_defects(case) and not has_ball_defects(case):  # a ball's pit is read on the ring's field rows
        return inner_contact_law(case, settings.inner_damping_n_s_m)
    field = ring_height_field(case, HeightFieldSettings(around_step_m=settings.height_field_step_m,
                                                        across_points=settings.height_field_across_points,
                                                        load_margin=settings.height_field_load_margin), part="inner")
    across = 0.0 if field.uniform_across() and not has_ball_defects(case) else settings.across_slice_m
    return inner_contact_law(case, settings.inner_damping_n_s_m, field, settings.slice_spacing_m, across)
