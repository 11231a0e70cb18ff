"""Physics gates of the planar multibody model on short runs (issue 4).

Every run is 0.14 s with a 0.035 s transient: the response starts from the static estimate and
is periodic to < 1e-4 after 0.03 s, which leaves 11 whole ball-pass periods
(0.102 s) for the line estimator. The runs are computed once, two at a time.
"""

from __future__ import annotations

import dataclasses
import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from cases import builtin_case
from cases.errors import SolverError
from cases.hertz import combined_constant_n_m15
from cases.lines import line_amplitudes
from cases.static import static_equilibrium
from multibody import MultibodySettings, simulate

DURATION_S = 0.14
TRANSIENT_S = 0.035
WIDE_MARGIN_RAD = math.radians(2.0)
RUNS = {
    "healthy": ("healthy", {}),
    "torus": ("healthy", {"outer": "torus"}),
    "one": ("single-defect", {}),
    "two": ("two-defects-20deg", {}),
    "three": ("three-defects-13.33deg", {}),
    "two-wide": ("two-defects-20deg", {"contact_margin_rad": WIDE_MARGIN_RAD}),
    "two-half-step": ("two-defects-20deg", {"target_time_step_s": 0.5 * MultibodySettings().target_time_step_s}),
    "two-half-segment": ("two-defects-20deg", {"segment_m": 0.5 * MultibodySettings().segment_m}),
}


def short(name: str):
    case = builtin_case(name)
    return dataclasses.replace(
        case, simulation=dataclasses.replace(case.simulation, duration_s=DURATION_S, transient_s=TRANSIENT_S)
    )


def _run(job: tuple[str, dict]):
    name, settings = job
    return simulate(short(name), MultibodySettings(**{"outer": "planar", **settings}))


@pytest.fixture(scope="module")
def runs():
    with ProcessPoolExecutor(max_workers=2) as pool:
        return dict(zip(RUNS, pool.map(_run, RUNS.values())))


def lines(response, signal: str = "ax_m_s2") -> np.ndarray:
    f_o = builtin_case(response.case_name).outer_race_frequency_hz
    return line_amplitudes(getattr(response, signal), response.sampling_rate_hz, f_o, (1, 2, 3), TRANSIENT_S).amplitudes


def test_static_deflection_and_ball_loads_match_the_healthy_equilibrium(runs):
    """Mean shaft deflection and the ball loads at t = k T_o (when the balls are back at their start
    angles) against the static equilibrium with K from the same K_i, K_o (eq. 12): within 3 %."""
    response, case = runs["healthy"], short("healthy")
    assert case.combined_constant_n_m15 == combined_constant_n_m15(case.inner_constant_n_m15, case.outer_constant_n_m15)
    reference = static_equilibrium(case)
    after = response.t_s >= TRANSIENT_S
    assert response.x_m[after].mean() == pytest.approx(reference.x_m, rel=0.03)
    period_steps = response.settings["steps_per_ball_pass"]
    first = math.ceil(TRANSIENT_S * case.outer_race_frequency_hz) * period_steps
    loads = response.ball_force_n[first::period_steps]
    loaded = reference.ball_load_n > 0.1 * reference.ball_load_n.max()
    for sample in loads:
        # after k ball passes ball j sits where ball j - k started; compare as sorted sets
        np.testing.assert_allclose(np.sort(sample)[-loaded.sum():], np.sort(reference.ball_load_n[loaded]), rtol=0.03)
    stribeck = 4.37 * case.operating.radial_load_n / case.geometry.ball_count
    assert loads.max() == pytest.approx(stribeck, rel=0.10)


def test_unnotched_polyline_matches_the_healthy_torus(runs):
    """The same segments without notches show no defect lines. f_o (varying compliance) within 5 %;
    2f_o and 3f_o are noise-level (sub-nm): their difference must stay below 5 % of the f_o line
    along x and 10 % along ax, i.e. far below any defect line (next test)."""
    for signal, noise_tolerance in (("x_m", 0.05), ("ax_m_s2", 0.10)):
        polyline, torus = lines(runs["healthy"], signal), lines(runs["torus"], signal)
        assert polyline[0] == pytest.approx(torus[0], rel=0.05), (signal, polyline, torus)
        assert np.all(np.abs(polyline[1:] - torus[1:]) < noise_tolerance * torus[0]), (signal, polyline, torus)


def test_one_notch_raises_every_line_above_the_healthy_bearing(runs):
    healthy, notched = lines(runs["healthy"]), lines(runs["one"])
    assert np.all(notched > 2.0 * healthy), (notched, healthy)
    assert np.all(notched[1:] > 10.0 * healthy[1:]), (notched, healthy)


@pytest.mark.parametrize(("run", "order"), [("two", 2), ("three", 3)])
def test_dominant_order_follows_the_notch_spacing(runs, run, order):
    """2 notches 20 deg apart -> 2 f_o, 3 notches 13.33 deg apart -> 3 f_o, along x (both signals),
    by a clear margin (x 2) over the next line."""
    for signal in ("ax_m_s2", "x_m"):
        amplitudes = lines(runs[run], signal)
        assert int(np.argmax(amplitudes)) + 1 == order, (signal, amplitudes)
        assert amplitudes[order - 1] > 2.0 * np.delete(amplitudes, order - 1).max(), (signal, amplitudes)


def test_response_is_uniform_and_acceleration_is_the_interval_mean(runs):
    response = runs["two"]
    assert response.model == "multibody" and response.t_s[0] == 0.0
    assert response.t_s[-1] == pytest.approx(DURATION_S, abs=response.settings["time_step_s"])
    np.testing.assert_allclose(np.diff(response.t_s), response.settings["time_step_s"], rtol=1e-9)
    np.testing.assert_allclose(response.ax_m_s2, np.gradient(response.vx_m_s, response.t_s[1] - response.t_s[0]))
    assert response.ball_force_n.shape == (len(response.t_s), 9)


def test_free_cage_turns_at_the_eq3_speed():
    """Cage driven only by ball-raceway friction (healthy torus raceway, the cheap short version of
    the slow planar test). Nothing prescribes it; rolling without slip at the loaded balls'
    deflected contacts (R_i - δ_i, R_o + δ_o) puts it -8.4e-5 below eq. (3) weighted by the ball
    loads. Measured: mean -1.14e-4 after the transient; tolerance 4e-4 (x 3.5, 25 x tighter than 1 %)."""
    case = short("healthy")
    response = simulate(case, MultibodySettings(outer="torus", cage="free"))
    after = response.t_s >= TRANSIENT_S
    assert response.cage_speed_rad_s[after].mean() == pytest.approx(case.cage_speed_rad_s, rel=4e-4)


def test_divergence_is_a_solver_error_naming_case_and_time():
    case = short("healthy")
    diverged = r"case 'healthy', model multibody: diverged \(shaft displacement .*\) at t = [0-9.e-]+ s"
    with pytest.raises(SolverError, match=diverged):
        simulate(case, MultibodySettings(outer="torus", divergence_bound_m=1e-6))


def test_contact_slots_give_the_response_of_a_wider_window(runs):
    """Each ball evaluates only the arcs within the contact margin (0.6 deg), loaded into a few
    slots as it rolls; with a 2 deg margin (more arcs, more slots) the response must be the same
    to round-off: the bookkeeping changes no physics. 1e-7 of the signal's range allows for the
    summation order of the contact forces."""
    narrow, wide = runs["two"], runs["two-wide"]
    for signal in ("x_m", "y_m", "ax_m_s2"):
        a, b = getattr(narrow, signal), getattr(wide, signal)
        assert np.max(np.abs(a - b)) < 1e-7 * np.ptp(a), signal


@pytest.mark.parametrize("refined", ["two-half-step", "two-half-segment"])
def test_halving_the_step_or_the_segment_moves_the_lines_by_less_than_2_percent(runs, refined):
    """The issue's convergence gate on the short run (the long version is in test_multibody_slow):
    the 2-notch case's lines along x at f_o..3f_o and 4 f_o (the largest), each within 2 % of the
    default's. Measured on 0.16 s runs: 0.5 % (step), 0.9 % (segment) at most."""
    default, finer = runs["two"], runs[refined]
    f_o = builtin_case("two-defects-20deg").outer_race_frequency_hz
    orders = (1, 2, 3, 4)
    base = line_amplitudes(default.ax_m_s2, default.sampling_rate_hz, f_o, orders, TRANSIENT_S).amplitudes
    other = line_amplitudes(finer.ax_m_s2, finer.sampling_rate_hz, f_o, orders, TRANSIENT_S).amplitudes
    assert np.all(np.abs(other / base - 1.0) < 0.02), (base, other)
