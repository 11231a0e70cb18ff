"""λ at given ball angles: the lumped model's own deviation, evaluated outside a run.

For judging the deviation laws against other contact laws (e.g. the half-space reference of
``contact``) at the same ball positions: the kernel's own test of which defect a ball is in
(β_jk, eq. 17) and its own λ_jk (eqs 7/19, or the geometric drop), one ball at a time. Outer-race
defects are fixed in space; an inner-race defect is taken at t = 0, where its centre sits at θ_d
(the inner ring's frame and the case's coincide then); a ball defect has no position in ball angle
(it moves with the ball's spin) and is refused.
"""

from __future__ import annotations

import math

import numpy as np

from cases.case import Case
from cases.errors import CaseError
from lumped.defect_table import is_moving, moving_deviation_m, phase_rad
from lumped.deviation import DEFAULT_LAW
from lumped.kernel import KernelParameters, _deviation_m, _find_active_defects, defect_table, workspace
from lumped.part_deviation import model_shapes


def deviation_at(case: Case, angles_rad: np.ndarray, law: str = DEFAULT_LAW) -> np.ndarray:
    """λ (m) of the deviation ``law`` for a ball at each angle θ_b (frame of ``cases``, t = 0; 0 outside every span)."""
    for index, defect in enumerate(case.defects):
        if defect.part == "ball":
            raise CaseError(f"defects[{index}].part: 'ball' is outside the allowed values ['outer', 'inner'] of "
                            "lumped.deviation_at (a ball defect moves with the ball's spin, not with its angle)")
    table = defect_table(model_shapes(case, law))
    balls = workspace(1)
    deviations = np.zeros(len(angles_rad))
    at_rest = KernelParameters(*([0.0] * len(KernelParameters._fields)))  # only the two angles below are read
    for index, angle in enumerate(np.asarray(angles_rad, dtype=float)):
        # one ball, the cage at rest (ω_c = 0) with θ_1 = θ_b, at t = 0
        parameters = at_rest._replace(cage_speed_rad_s=0.0, first_ball_angle_rad=float(angle))
        if _find_active_defects(0.0, parameters, table, balls):
            k = balls.active_defect[0]
            deviations[index] = (moving_deviation_m(table, k, phase_rad(table, k, float(angle), 0.0))
                                 if is_moving(table, k) else _deviation_m(table, k, math.cos(angle), math.sin(angle)))
    return deviations
