"""Long multibody gates (``-m slow``): convergence in time step and segment length, and the free
cage's mean speed over a full default-length run. Short versions run in CI
(tests/test_multibody_physics.py)."""

from __future__ import annotations

import dataclasses
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from cases import builtin_case
from cases.lines import line_amplitudes
from multibody import MultibodySettings, simulate

pytestmark = pytest.mark.slow
TRANSIENT_S = 0.05


def case_of(name: str, duration_s: float):
    case = builtin_case(name)
    return dataclasses.replace(
        case, simulation=dataclasses.replace(case.simulation, duration_s=duration_s, transient_s=TRANSIENT_S)
    )


def _run(job):
    name, duration, settings = job
    return simulate(case_of(name, duration), settings)


def dominant_lines(response) -> np.ndarray:
    f_o = builtin_case(response.case_name).outer_race_frequency_hz
    return line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, f_o, (2, 4), TRANSIENT_S).amplitudes


def _converged_lines(step_factor: float, segment_factor: float) -> tuple[np.ndarray, np.ndarray]:
    """ax lines 2 f_o and 4 f_o (the two largest) of the 2-notch case at the default settings and
    with the time step and the segment length scaled by the given factors."""
    reference = MultibodySettings(outer="planar")
    changed = dataclasses.replace(reference, target_time_step_s=step_factor * reference.target_time_step_s,
                                  segment_m=segment_factor * reference.segment_m)
    jobs = [("two-defects-20deg", 0.16, settings) for settings in (reference, changed)]
    with ProcessPoolExecutor(max_workers=2) as pool:
        base, other = (dominant_lines(r) for r in pool.map(_run, jobs))
    return base, other


def test_halving_the_time_step_changes_the_dominant_lines_by_less_than_2_percent():
    base, half_dt = _converged_lines(0.5, 1.0)
    assert np.all(np.abs(half_dt / base - 1.0) < 0.02), (base, half_dt)  # measured 0.5 %, 0.2 % (2e-5 -> 1e-5 s, 5 um)


def test_halving_the_segment_changes_the_dominant_lines_by_less_than_2_percent():
    base, half_segment = _converged_lines(1.0, 0.5)
    # measured 0.7 %, 0.9 % (2.5 -> 1.25 um); 5 -> 2.5 um moved them by 2.3 % and 2.7 %
    assert np.all(np.abs(half_segment / base - 1.0) < 0.02), (base, half_segment)


def test_free_cage_runs_at_the_eq3_speed_over_a_default_run():
    case = case_of("healthy", 0.4)
    response = simulate(case, MultibodySettings(outer="planar", cage="free"))
    after = response.t_s >= TRANSIENT_S
    assert response.cage_speed_rad_s[after].mean() == pytest.approx(case.cage_speed_rad_s, rel=0.01)
