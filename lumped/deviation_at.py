"""λ at given ball angles: the lumped model's own deviation, evaluated outside a run.

For judging the deviation laws against other contact laws (e.g. the half-space reference of
``contact``) at the same ball positions: the kernel's own test of which defect a ball is in
(β_jk, eq. 17) and its own λ_jk (eqs 7/19, or the geometric drop), one ball at a time.
"""

from __future__ import annotations

import math

import numpy as np

from cases.case import Case
from lumped.deviation import DEFAULT_LAW, deviation_shapes
from lumped.kernel import KernelParameters, _deviation_m, _find_active_defects, defect_table, workspace


def deviation_at(case: Case, angles_rad: np.ndarray, law: str = DEFAULT_LAW) -> np.ndarray:
    """λ (m) of the deviation ``law`` for a ball at each angle θ_b (frame of ``cases``; 0 outside every span)."""
    table = defect_table(deviation_shapes(case, law))
    balls = workspace(1)
    deviations = np.zeros(len(angles_rad))
    at_rest = KernelParameters(*([0.0] * len(KernelParameters._fields)))  # only the two angles below are read
    for index, angle in enumerate(np.asarray(angles_rad, dtype=float)):
        # one ball, the cage at rest (ω_c = 0) with θ_1 = θ_b
        parameters = at_rest._replace(cage_speed_rad_s=0.0, first_ball_angle_rad=float(angle))
        if _find_active_defects(0.0, parameters, table, balls):
            deviations[index] = _deviation_m(table, balls.active_defect[0], math.cos(angle), math.sin(angle))
    return deviations
