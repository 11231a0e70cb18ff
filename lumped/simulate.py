"""Run the lumped 2-DOF asymptotic model (Li et al. 2022, eqs 1-19) on a Case."""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from cases.case import Case
from cases.errors import CaseError
from cases.response import Response, interval_mean_acceleration_m_s2
from cases.validation import require_range
from lumped.deviation import DEFAULT_LAW, DEVIATION_LAWS, deviation_shapes
from lumped.kernel import defect_table, integrate
from lumped.schedule import edge_crossing_times_s
from cases.static import static_equilibrium

MODEL_NAME = "lumped"
DEFAULT_MAX_STEP_S = 1e-5


CONTACT_LAWS = ("hertz", "linear")


@dataclass(frozen=True)
class LumpedSettings:
    """Model choices: deviation law (``lumped.deviation``), contact law and the largest RK4 step.

    ``contact_law``: ``hertz`` (Q = K δ^{3/2}, eq. 11) or ``linear`` (Q = k δ with k the Hertz
    tangent stiffness 1.5 K δ_0^{1/2} at the most loaded ball's static deflection δ_0).
    """

    deviation_law: str = field(default=DEFAULT_LAW, metadata={"choices": DEVIATION_LAWS, "help": "defect deviation law"})
    contact_law: str = field(default="hertz", metadata={"choices": CONTACT_LAWS, "help": "ball contact law"})
    max_step_s: float = field(default=DEFAULT_MAX_STEP_S, metadata={"help": "largest RK4 step (s)"})
    ball_forces: bool = field(default=False, metadata={"help": "record every ball's contact force"})

    def __post_init__(self) -> None:
        require_range("lumped.max_step_s", self.max_step_s, low=1e-8, high=1e-4)
        if self.contact_law not in CONTACT_LAWS:
            raise CaseError(f"contact_law: unknown law {self.contact_law!r}; allowed: {list(CONTACT_LAWS)}")


def contact_stiffness(case: Case, contact_law: str) -> tuple[float, float]:
    """(stiffness, exponent) of the ball contact: (K, 1.5) for Hertz, (1.5 K δ_0^{1/2}, 1) linearised."""
    if contact_law == "hertz":
        return case.combined_constant_n_m15, 1.5
    static = static_equilibrium(case)
    deflection = (static.max_ball_load_n / case.combined_constant_n_m15) ** (2.0 / 3.0)
    return 1.5 * case.combined_constant_n_m15 * math.sqrt(deflection), 1.0


def _parameters(case: Case, contact_law: str = "hertz") -> np.ndarray:
    op = case.operating
    stiffness, exponent = contact_stiffness(case, contact_law)
    return np.array(
        [
            case.cage_speed_rad_s,
            case.simulation.first_ball_angle_rad,
            stiffness,
            op.eccentricity_m,
            op.mass_kg,
            op.damping_n_s_m,
            op.radial_load_n,
            op.eccentric_load_n,
            op.gravity_m_s2,
            op.shaft_speed_rad_s,
            exponent,
        ]
    )


def output_times_s(case: Case) -> np.ndarray:
    """Uniform output grid 0, 1/fs, ... up to the duration (s)."""
    count = int(math.floor(case.simulation.duration_s * case.simulation.sampling_rate_hz + 1e-9)) + 1
    return np.arange(count) / case.simulation.sampling_rate_hz


def simulate(case: Case, settings: LumpedSettings | None = None) -> Response:
    """Integrate eq. (15) from rest (Table 1) and return the uniformly sampled response."""
    settings = settings or LumpedSettings()
    shapes = deviation_shapes(case, settings.deviation_law)
    started = time.perf_counter()
    times = output_times_s(case)
    breakpoints = edge_crossing_times_s(
        shapes,
        case.geometry.ball_count,
        case.cage_speed_rad_s,
        case.simulation.first_ball_angle_rad,
        case.simulation.duration_s,
    )
    states, forces = integrate(
        times,
        breakpoints,
        settings.max_step_s,
        _parameters(case, settings.contact_law),
        defect_table(shapes),
        case.geometry.ball_count,
        np.zeros(4),
        settings.ball_forces,
    )
    if not np.all(np.isfinite(states[-1])):  # a NaN or overflow propagates to the last sample
        bad = int(np.argmax(~np.all(np.isfinite(states), axis=1)))
        raise CaseError(f"case {case.name!r}: the lumped model diverged at t = {times[bad]:.6g} s")
    return Response(
        t_s=times,
        x_m=states[:, 0],
        y_m=states[:, 1],
        vx_m_s=states[:, 2],
        vy_m_s=states[:, 3],
        ax_m_s2=interval_mean_acceleration_m_s2(states[:, 2], case.simulation.sampling_rate_hz),
        ay_m_s2=interval_mean_acceleration_m_s2(states[:, 3], case.simulation.sampling_rate_hz),
        case_name=case.name,
        model=MODEL_NAME,
        settings={
            "deviation_law": settings.deviation_law,
            "contact_law": settings.contact_law,
            "max_step_s": settings.max_step_s,
            "integrator": "RK4, fixed step, landing on every defect-edge crossing",
            "contact_stiffness": contact_stiffness(case, settings.contact_law)[0],
        },
        wall_time_s=time.perf_counter() - started,
        ball_force_n=forces if settings.ball_forces else None,
    )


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
