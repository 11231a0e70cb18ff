"""The entry point: a case in, the shaft centre's uniformly sampled response out."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from cases import Case, CaseError, Response
from cases.response import SENSOR, interval_mean_acceleration_m_s2
from multibody.ball_surface import require_ball_defect_support
from multibody.inner_field import require_supported_parts
from multibody.model import BearingModel, build_planar_model, calibration_loads_n
from multibody.outer_contact import hertz_footprint_ratio
from multibody.settings import MODEL_NAME, SPATIAL_OUTER, MultibodySettings
from multibody.slip import RAMP_ANGLE_RAD, slip_fingerprint
from multibody.solver import Solution, solve


def require_radial_load_state(case: Case, settings: MultibodySettings) -> None:
    """Only ``mesh3d`` carries an axial load: the planar bodies have no axial displacement, and torus3d's
    outer contact, Exudyn's ObjectContactSphereTorus, is wrong off the torus plane (1.11 x the Hertz
    force at 2 deg contact angle, 3.1 x at 8 deg, ``tests/test_multibody_axial.py``; mesh3d's inner
    contact then uses ``multibody.inner_contact``, frictionless, so the free cage refuses it too). A
    diametral clearance alone keeps every contact in the groove plane: both spatial outers carry it.
    A refused case names the key, rather than being simulated as if it were zero."""
    axial = case.operating.axial_load_n
    if axial > 0.0 and (settings.outer != "mesh3d" or settings.cage != "kinematic"):
        what = f"outer {settings.outer!r}" if settings.outer != "mesh3d" else "cage 'free' (no inner friction at a contact angle)"
        raise CaseError(f"operating.axial_load_n: {axial:g} N is outside the allowed range [0, 0] of the {MODEL_NAME} "
                        f"model with {what}; use --outer mesh3d with the kinematic cage (or the lumped model with "
                        f"--degrees-of-freedom 3)")
    if case.geometry.diametral_clearance_m > 0.0 and settings.outer not in SPATIAL_OUTER:
        raise CaseError(f"geometry.diametral_clearance_mm: {case.geometry.diametral_clearance_m * 1e3:g} mm is outside "
                        f"the allowed range [0, 0] of the {MODEL_NAME} model with outer {settings.outer!r}; use "
                        f"--outer mesh3d (or the lumped model)")


def require_housing_support(case: Case, settings: MultibodySettings) -> None:
    """Only ``mesh3d`` with the kinematic cage puts the outer ring on the case's pedestal (``multibody.housing``):
    the other outers' contacts sit on the fixed ground, and the free cage's outer traction contact too; a case
    with a ``[housing]`` is refused there rather than run without its housing."""
    if case.housing is not None and (settings.outer != "mesh3d" or settings.cage != "kinematic"):
        what = f"outer {settings.outer!r}" if settings.outer != "mesh3d" else "cage 'free'"
        raise CaseError(f"housing: case {case.name!r} has a [housing] table, which the {MODEL_NAME} model carries only "
                        f"with --outer mesh3d and the kinematic cage (with {what} its outer ring is fixed); use "
                        f"--outer mesh3d --cage kinematic, or remove [housing] to compare the shaft channel")


def simulate(case: Case, settings: MultibodySettings | None = None,
             progress: Callable[[float], None] | None = None) -> Response:
    """Simulate ``case`` with the Exudyn model; ``progress(simulated_time_s)`` is called periodically.

    The response is sampled every step dt = T_o / round(T_o / target), from 0 to the duration; the
    acceleration is the interval mean of the velocity (the lumped model's anti-alias convention).
    Raises SolverError if the run diverges; nothing is returned or written then.
    """
    settings = settings or MultibodySettings()
    require_supported_parts(case, settings)  # inner-race defects: mesh3d only (issue 19)
    require_ball_defect_support(case, settings)  # ball defects: mesh3d with the kinematic cage (issue 19)
    require_radial_load_state(case, settings)
    require_housing_support(case, settings)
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
        **({"housing_integrator": "exact for a force linear over each step (first-order hold), the ring a massless "
                                  "node in the same Newton iteration"} if model.housing is not None else {}),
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
        **housing_channels(case, model, solution),
    )


def housing_channels(case: Case, model: BearingModel, solution: Solution) -> dict:
    """The ``sensor`` channel of ``Response``, as the lumped model defines it: the interval mean of the sensor's
    velocity along its angle (``cases.housing.Housing.sensor_row``), as acceleration; none without a housing."""
    if model.housing is None:
        return {}
    velocity = model.housing.sensor_velocity_m_s(solution.housing_state)
    return {"channels": {SENSOR: interval_mean_acceleration_m_s2(velocity, 1.0 / model.time_step_s)},
            "channel_angles_deg": {SENSOR: math.degrees(case.housing.sensor_angle_rad)}}
