"""The entry point: a case in, the shaft centre's uniformly sampled response out."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from cases import Case, CaseError, Response
from cases.response import interval_mean_acceleration_m_s2
from multibody.model import build_planar_model, calibration_loads_n
from multibody.outer_contact import hertz_footprint_ratio
from multibody.settings import MODEL_NAME, SPATIAL_OUTER, MultibodySettings
from multibody.slip import RAMP_ANGLE_RAD, slip_fingerprint
from multibody.solver import solve


def require_radial_load_state(case: Case) -> None:
    """No representation carries an axial load or a diametral clearance yet (the inner ring's z is
    held): such a case is refused naming the key, not simulated as if they were zero."""
    for key, value, unit in (("operating.axial_load_n", case.operating.axial_load_n, "N"),
                             ("geometry.diametral_clearance_mm", case.geometry.diametral_clearance_m * 1e3, "mm")):
        if value > 0.0:
            raise CaseError(f"{key}: {value:g} {unit} is outside the allowed range [0, 0] of the {MODEL_NAME} "
                            f"model (every outer; the inner ring's axial displacement is held); the lumped model "
                            f"carries it with --degrees-of-freedom 3 (mesh3d: planned)")


def simulate(case: Case, settings: MultibodySettings | None = None,
             progress: Callable[[float], None] | None = None) -> Response:
    """Simulate ``case`` with the Exudyn model; ``progress(simulated_time_s)`` is called periodically.

    The response is sampled every step dt = T_o / round(T_o / target), from 0 to the duration; the
    acceleration is the interval mean of the velocity (the lumped model's anti-alias convention).
    Raises SolverError if the run diverges; nothing is returned or written then.
    """
    settings = settings or MultibodySettings()
    require_radial_load_state(case)
    if settings.outer in SPATIAL_OUTER:
        from multibody.spatial import build_spatial_model

        model = build_spatial_model(case, settings)
    else:
        model = build_planar_model(case, settings)
    solution = solve(model, progress)
    rate_hz = 1.0 / model.time_step_s
    velocity = solution.ring_velocity_m_s
    recorded = settings.as_dict()
    recorded.update(
        time_step_s=model.time_step_s,
        steps_per_ball_pass=round(1.0 / (case.outer_race_frequency_hz * model.time_step_s)),
        segment_count=model.segment_count,
        outer_penalty_n_m2=None if model.penalty_n_m2 is None else float(model.penalty_n_m2),
        calibration_loads_used_n=None if model.penalty_n_m2 is None
        else [float(q) for q in calibration_loads_n(model.static, settings)],
        inner_constant_n_m15=float(case.inner_constant_n_m15),
        outer_constant_n_m15=float(case.outer_constant_n_m15),
        newton_iterations=solution.newton_iterations,
        retried_step_samples=solution.retried_step_samples,
        integrator="generalized-alpha, modified Newton, fixed periodic step (a step Newton fails on retried at half steps)",
        bodies="spatial (6-DOF)" if settings.outer in SPATIAL_OUTER else "planar (3-DOF)",
        hertz_footprint_ratio=hertz_footprint_ratio(case.geometry, model.static.max_ball_load_n),
        slip_jitter=case.operating.slip_jitter,
        slip_correlation=case.operating.slip_correlation,
        seed=case.simulation.seed,
    )
    if model.pockets is not None:  # the offsets ε[n, j] the pockets carried (cases.slip): a fingerprint, their rms, the ramp
        offsets = model.pockets.slip.offsets_rad
        recorded.update(slip_offsets_sha256=slip_fingerprint(offsets), slip_passes=int(offsets.shape[0]),
                        slip_offsets_rms_rad=float(np.sqrt(np.mean(offsets ** 2))),
                        slip_ramp_deg=math.degrees(RAMP_ANGLE_RAD))
    return Response(
        t_s=solution.t_s,
        x_m=solution.ring_position_m[:, 0],
        y_m=solution.ring_position_m[:, 1],
        vx_m_s=velocity[:, 0],
        vy_m_s=velocity[:, 1],
        ax_m_s2=interval_mean_acceleration_m_s2(velocity[:, 0], rate_hz),
        ay_m_s2=interval_mean_acceleration_m_s2(velocity[:, 1], rate_hz),
        case_name=case.name,
        model=MODEL_NAME,
        settings=recorded,
        wall_time_s=solution.wall_time_s,
        ball_force_n=solution.ball_force_n,
        cage_speed_rad_s=solution.cage_speed_rad_s,
    )
