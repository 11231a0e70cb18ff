"""Run the lumped model on a Case: the paper's 2-DOF asymptotic model (Li et al. 2022, eqs 1-19) or its 3-DOF variant."""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from cases.case import Case
from cases.errors import CaseError, SolverError
from cases.hertz import hertz_deflection_m
from cases.response import SENSOR, Response, interval_mean_acceleration_m_s2
from cases.slip import ball_slip_offsets_rad, passes_needed
from cases.static import combined_equilibrium, static_equilibrium
from lumped.housing import HousingModes, housing_modes
from lumped.kernel import KernelParameters, defect_table, integrate, workspace
from lumped.part_deviation import model_shapes
from lumped.schedule import edge_crossing_times_s, slip_schedule
from lumped.settings import MODEL_NAME, LumpedSettings

RK4_STABILITY_LIMIT = 2.78  # |h λ| where the classical RK4's stability region ends on the real axis


def contact_stiffness(case: Case, settings: LumpedSettings) -> tuple[float, float]:
    """(k, p) of the ball contact Q = k δ^p: (K, 1.5) Hertz, (1.5 K δ_0^{1/2}, 1) linear, (K δ_0^{3/2-p}, p) power.

    δ_0 = (Q_max / K)^{2/3} is the most loaded ball's static Hertz deflection (``cases.static``).
    """
    constant = case.combined_constant_n_m15
    if settings.contact_law == "hertz":
        return constant, 1.5
    deflection = hertz_deflection_m(rest_ball_loads_n(case, settings).max(), constant)
    if settings.contact_law == "linear":
        return 1.5 * constant * math.sqrt(deflection), 1.0
    exponent = settings.contact_exponent
    return constant * deflection ** (1.5 - exponent), exponent


def rest_ball_loads_n(case: Case, settings: LumpedSettings) -> np.ndarray:
    """Q_j of the healthy bearing at rest: the radial equilibrium (2-DOF) or the combined one (3-DOF)."""
    if settings.degrees_of_freedom == 3:
        return combined_equilibrium(case).ball_load_n
    return static_equilibrium(case).ball_load_n


def require_degrees_of_freedom(case: Case, settings: LumpedSettings) -> None:
    """The paper's 2-DOF model has no axial dimension: a case with an axial load is refused, not ignored."""
    if settings.degrees_of_freedom == 2 and case.operating.axial_load_n > 0.0:
        raise CaseError(
            f"operating.axial_load_n: {case.operating.axial_load_n:g} is outside the allowed range [0, 0] of the "
            f"2-DOF lumped model (no axial dimension); use --degrees-of-freedom 3"
        )


def kernel_parameters(case: Case, settings: LumpedSettings) -> KernelParameters:
    """The scalars of eq. (15) for the compiled kernel; e of eq. (4) with half the diametral clearance."""
    require_degrees_of_freedom(case, settings)
    op = case.operating
    stiffness, exponent = contact_stiffness(case, settings)
    return KernelParameters(
        cage_speed_rad_s=case.cage_speed_rad_s,
        first_ball_angle_rad=case.simulation.first_ball_angle_rad,
        contact_stiffness=stiffness,
        contact_exponent=exponent,
        radial_clearance_m=case.radial_clearance_m,
        mass_kg=op.mass_kg,
        damping_n_s_m=op.damping_n_s_m,
        radial_load_n=op.radial_load_n,
        eccentric_load_n=op.eccentric_load_n,
        gravity_m_s2=op.gravity_m_s2,
        shaft_speed_rad_s=op.shaft_speed_rad_s,
        axial_free=1.0 if settings.degrees_of_freedom == 3 else 0.0,
        centre_distance_m=case.geometry.curvature_centre_distance_m,
        axial_load_n=op.axial_load_n,
    )


def output_times_s(case: Case) -> np.ndarray:
    """Uniform output grid 0, 1/fs, ... up to the duration (s)."""
    count = int(math.floor(case.simulation.duration_s * case.simulation.sampling_rate_hz + 1e-9)) + 1
    return np.arange(count) / case.simulation.sampling_rate_hz


def stable_step_s(case: Case, settings: LumpedSettings) -> float:
    """A step that keeps RK4 stable on the linearised shaft motion: half of 2.78 / |λ|_max (s).

    λ² + (c/m) λ + ω² = 0 with ω² = Σ_j k_t,j / m, the trace of the static tangent stiffness
    (k_t,j = p k δ_j^{p-1} of the loaded balls of the healthy bearing; a bound on the stiffest
    mode) over the mass; 2.78 is where RK4's stability region crosses the real and (nearly) the
    imaginary axis.
    """
    stiffness, exponent = contact_stiffness(case, settings)
    loads = rest_ball_loads_n(case, settings)
    deflections = hertz_deflection_m(loads[loads > 0], case.combined_constant_n_m15)
    omega_squared = np.sum(exponent * stiffness * deflections ** (exponent - 1.0)) / case.operating.mass_kg
    half_damping = 0.5 * case.operating.damping_n_s_m / case.operating.mass_kg
    discriminant = half_damping**2 - omega_squared
    fastest = half_damping + math.sqrt(discriminant) if discriminant > 0.0 else math.sqrt(omega_squared)
    return 0.5 * RK4_STABILITY_LIMIT / fastest


def _divergence(case: Case, settings: LumpedSettings, time_s: float, state: np.ndarray) -> SolverError:
    limit_mm = case.geometry.ball_diameter_m * 1e3
    if np.all(np.isfinite(state)):
        reason = f"the shaft displacement exceeded the ball diameter ({limit_mm:g} mm): the run diverged"
    else:
        reason = "the state became non-finite: the run diverged"
    try:
        step_s = stable_step_s(case, settings)
        hint = f", e.g. to {step_s:.2g} s (RK4 stability of the contact stiffness and damping over the mass)"
    except CaseError:
        hint = ""
    return SolverError(case.name, MODEL_NAME, time_s, reason, f"reduce max_step_s (now {settings.max_step_s:g} s){hint}")


def ball_schedule(case: Case, shapes) -> tuple[np.ndarray, np.ndarray]:
    """The integration schedule of ``case``: (breakpoints, per-interval ball angles): edge crossings
    only, or with random slip also the pass starts and each interval's slipped ball angles
    (``cases.slip``, ``lumped.schedule``)."""
    sim, op = case.simulation, case.operating
    if op.slip_jitter == 0.0:
        crossings = edge_crossing_times_s(shapes, case.geometry.ball_count, case.cage_speed_rad_s,
                                          sim.first_ball_angle_rad, sim.duration_s)
        return crossings, np.zeros((0, case.geometry.ball_count))
    offsets = ball_slip_offsets_rad(op.slip_jitter, sim.seed, case.geometry.ball_count,
                                    passes_needed(case.cage_speed_rad_s, sim.duration_s), op.slip_correlation)
    return slip_schedule(shapes, case.cage_speed_rad_s, sim.first_ball_angle_rad, sim.duration_s, offsets)


def simulate(case: Case, settings: LumpedSettings | None = None) -> Response:
    """Integrate eq. (15) from rest (Table 1) and return the uniformly sampled response; defects on the outer race,
    the inner race and the balls (``lumped.part_deviation``).

    A run that diverges raises ``cases.errors.SolverError`` naming the simulated time.
    """
    settings = settings or LumpedSettings()
    shapes = model_shapes(case, settings.deviation_law)  # outer race, inner race, balls (lumped.part_deviation)
    started = time.perf_counter()
    times = output_times_s(case)
    breakpoints, slip_angles = ball_schedule(case, shapes)
    parameters = kernel_parameters(case, settings)
    ball_count = case.geometry.ball_count
    rows = 6 if settings.degrees_of_freedom == 3 else 4
    states = np.zeros((rows, len(times)))  # rows x, y, v_x, v_y (, z, v_z): each one contiguous
    forces = np.zeros((len(times) if settings.ball_forces else 0, ball_count))
    housing = housing_modes(case.housing, len(times))
    written = integrate(
        times,
        breakpoints,
        settings.max_step_s,
        parameters,
        defect_table(shapes),
        workspace(ball_count),
        np.zeros(rows),
        case.geometry.ball_diameter_m,
        states,
        forces,
        slip_angles,
        housing,
    )
    if written < len(times):
        raise _divergence(case, settings, float(times[written - 1]), states[:, written - 1])
    return Response(
        t_s=times,
        x_m=states[0],
        y_m=states[1],
        vx_m_s=states[2],
        vy_m_s=states[3],
        ax_m_s2=interval_mean_acceleration_m_s2(states[2], case.simulation.sampling_rate_hz),
        ay_m_s2=interval_mean_acceleration_m_s2(states[3], case.simulation.sampling_rate_hz),
        case_name=case.name,
        model=MODEL_NAME,
        settings={
            "deviation_law": settings.deviation_law,
            "contact_law": settings.contact_law,
            "contact_exponent": parameters.contact_exponent,
            "max_step_s": settings.max_step_s,
            "integrator": "RK4, fixed step, landing on every defect-edge crossing",
            "contact_stiffness": parameters.contact_stiffness,
            "slip_jitter": case.operating.slip_jitter,
            "slip_correlation": case.operating.slip_correlation,
            "seed": case.simulation.seed,
            "degrees_of_freedom": settings.degrees_of_freedom,
            **({"housing_integrator": "ETDRK4 on the housing's modes (exact linear part), same stages"}
               if case.housing is not None else {}),
            **({"axial_displacement_mean_m": float(np.mean(states[4][times >= case.simulation.transient_s]))}
               if rows == 6 else {}),
        },
        wall_time_s=time.perf_counter() - started,
        ball_force_n=forces if settings.ball_forces else None,
        **housing_channels(case, housing),
    )


def housing_channels(case: Case, modes: HousingModes) -> dict:
    """The ``sensor`` channel of ``Response``: the housing's accelerometer (the interval mean of its velocity,
    like the shaft's acceleration) along its angle; none without a housing."""
    if case.housing is None:
        return {}
    velocity = modes.observed[0]  # lumped.housing.sensor_velocity_form
    return {"channels": {SENSOR: interval_mean_acceleration_m_s2(velocity, case.simulation.sampling_rate_hz)},
            "channel_angles_deg": {SENSOR: math.degrees(case.housing.sensor_angle_rad)}}


def _simulate_pair(arguments: tuple[Case, LumpedSettings]) -> Response:
    return simulate(*arguments)


def simulate_many(
    cases: Sequence[Case],
    settings: LumpedSettings | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[Response]:
    """Simulate many cases on all cores (processes); results in the order of ``cases``.

    ``progress(done, total)`` is called after each finished case.
    """
    settings = settings or LumpedSettings()
    workers = workers or os.cpu_count() or 1
    jobs = [(case, settings) for case in cases]
    if workers == 1 or len(jobs) <= 1:
        results = []
        for done, job in enumerate(jobs, start=1):
            results.append(_simulate_pair(job))
            if progress:
                progress(done, len(jobs))
        return results
    with ProcessPoolExecutor(max_workers=workers) as pool:
        results = []
        for done, response in enumerate(pool.map(_simulate_pair, jobs, chunksize=max(1, len(jobs) // (4 * workers))), start=1):
            results.append(response)
            if progress:
                progress(done, len(jobs))
        return results
