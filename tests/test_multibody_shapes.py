"""Physics gates of the defect shapes on mesh3d (issue 11), one defect at 0 deg (the load-zone
centre) of the single-defect case, lines at f_o, 2f_o, 3f_o along x (acceleration and displacement):

1. a centred round pit (0.1778 mm, 0.2794 mm deep: CWRU's 0.007 in EDM pit) gives smaller lines
   than a through notch of the same width along the ball path and the same depth, because the
   ball's contact (about 0.96 mm across the groove at the largest static ball load) bridges it;
2. a partial-width notch of that width and depth converges to the through notch as its axial width
   reaches the groove's width (within 2 % at full width), monotonically on 4 widths;
3. a pit deeper than the ball's drop into it changes nothing: 0.2794 mm and 0.5 mm deep move the
   lines by less than 1 %.

CI runs are 0.14 s with a 0.035 s transient (11 whole ball-pass periods analysed), as in
tests/test_multibody_mesh3d.py, two at a time; the ``slow`` versions run the case's own 0.4 s
(0.1 s transient), and the same short runs on a 4 x finer grid across the groove
(``FINE_ACROSS``). The 2 % scale of the tolerances is the one the mesh3d lines of through notches
are converged to (halving the time step or the height-field grid moves them by < 2 %,
tests/test_multibody_mesh3d.py); on the pit, halving the time step or the step around the ring
moves the lines by < 0.1 %, but the grid across the groove matters more: the pit / notch ratios
below are, per grid (rows across, cell size), f_o / 2f_o / 3f_o:
49, 25 um (default) 0.493 / 0.221 / 0.181; 97, 25 um 0.474 / 0.195 / 0.154; 97, 12.5 um 0.477 /
0.199 / 0.158; 193, 12.5 um 0.474 / 0.196 / 0.155; 193, 6.25 um 0.473 / 0.194 / 0.153; 385,
6.25 um 0.471 / 0.191 / 0.150 (the default grid widens the pit across by up to one row, 21 um on
its 89 um radius). Every gate holds on both grids by a margin larger than that spread. Measured
numbers are in each test's docstring; the full-length runs give the same to 6 digits (a single
defect under a kinematic cage is periodic from the first ball pass on).
"""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

import numpy as np
import pytest

from cases import Case, builtin_case
from cases.defects import Notch, Pit
from cases.lines import line_amplitudes
from cases.static import static_equilibrium
from multibody import MultibodySettings, simulate

PIT_DIAMETER_M = 0.1778e-3
PIT_DEPTH_M = 0.2794e-3
DEEP_PIT_DEPTH_M = 0.5e-3
WIDTH_FRACTIONS = (1.0 / 32.0, 1.0 / 16.0, 1.0 / 8.0, 1.0)
"""Axial widths of the partial notches as fractions of the outer groove's width at its lands
(2 x ``outer_groove_half_width_m``, 6.59 mm for the 6205): 0.21, 0.41, 0.82 mm lie inside the
0.96 mm the contact spans across the groove, the last is the whole groove."""
SIGNALS = ("ax_m_s2", "x_m")
ORDERS = (1, 2, 3)
SHORT_S = (0.14, 0.035)


def gate_cases(duration_s: float | None = None, transient_s: float | None = None) -> dict[str, Case]:
    """The gates' cases by name, from the built-in single-defect case (its own duration when None)."""
    base = builtin_case("single-defect")
    if duration_s is not None:
        base = replace(base, simulation=replace(base.simulation, duration_s=duration_s, transient_s=transient_s))
    groove_width_m = 2.0 * base.geometry.outer_groove_half_width_m
    defects = {
        "pit": Pit(0.0, PIT_DIAMETER_M, PIT_DEPTH_M),
        "deep-pit": Pit(0.0, PIT_DIAMETER_M, DEEP_PIT_DEPTH_M),
        **{f"partial-{fraction:.4g}": Notch(0.0, PIT_DIAMETER_M, PIT_DEPTH_M, axial_width_m=fraction * groove_width_m)
           for fraction in WIDTH_FRACTIONS},
        "through": Notch(0.0, PIT_DIAMETER_M, PIT_DEPTH_M),
    }
    return {name: base.with_defects((defect,), name=name) for name, defect in defects.items()}


FINE_ACROSS = {"height_field_across_points": 193, "across_slice_m": 6.25e-6}
"""A 4 x finer grid across the groove (rows 5.3 um apart instead of 21 um, cells 6.25 um instead of
25 um): the height field interpolates linearly across ψ (it locates walls along θ only), so a
pit's or partial notch's side walls are ramps one row wide, which the default grid makes wider."""


def _lines(job: tuple[Case, dict]) -> dict[str, np.ndarray]:
    case, settings = job
    response = simulate(case, MultibodySettings(outer="mesh3d", **settings))
    return {signal: line_amplitudes(getattr(response, signal), response.sampling_rate_hz, case.outer_race_frequency_hz,
                                    ORDERS, case.simulation.transient_s).amplitudes for signal in SIGNALS}


def run_lines(cases: dict[str, Case], settings: dict | None = None) -> dict[str, dict[str, np.ndarray]]:
    """Lines per case name and signal (mesh3d with these settings), two runs at a time."""
    with ProcessPoolExecutor(max_workers=2) as pool:
        return dict(zip(cases, pool.map(_lines, [(case, settings or {}) for case in cases.values()])))


@pytest.fixture(scope="module")
def short_lines():
    return run_lines(gate_cases(*SHORT_S))


@pytest.fixture(scope="module")
def full_lines():
    return run_lines(gate_cases())


@pytest.fixture(scope="module")
def fine_across_lines():
    return run_lines(gate_cases(*SHORT_S), FINE_ACROSS)


LENGTHS = ["short_lines", pytest.param("full_lines", marks=pytest.mark.slow),
           pytest.param("fine_across_lines", marks=pytest.mark.slow)]


def ratio(lines, name: str, reference: str, signal: str) -> np.ndarray:
    return lines[name][signal] / lines[reference][signal]


def ball_drop_m(case: Case, half_width_m: float) -> float:
    """Radial distance a rigid ball at the largest static ball load moves outward over a through
    notch of half-width b until it rests on both edges: its static overlap δ = (Q / K_o)^(2/3) plus
    the gap of ball and raceway at b along the rolling direction, b² (1/r - 1/R_o) / 2 (the pit,
    bridged across too, lets it drop less)."""
    geometry = case.geometry
    overlap_m = (static_equilibrium(case).max_ball_load_n / case.outer_constant_n_m15) ** (2.0 / 3.0)
    return overlap_m + 0.5 * half_width_m**2 * (1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_raceway_radius_m)


@pytest.mark.parametrize("length", LENGTHS)
def test_a_centred_pit_gives_smaller_lines_than_a_through_notch_of_its_width(request, length):
    """Pit / through notch (0.1778 mm along the path, 0.2794 mm deep, at 0 deg), per line f_o, 2f_o,
    3f_o, measured: ax and x alike [0.493, 0.221, 0.181] (finer across: [0.473, 0.194, 0.153]).
    Each must lie below 0.98: smaller than the notch by more than the 2 % the notch's lines are
    converged to."""
    lines = request.getfixturevalue(length)
    for signal in SIGNALS:
        pit_over_notch = ratio(lines, "pit", "through", signal)
        assert np.all(pit_over_notch < 0.98), (signal, pit_over_notch, lines["pit"][signal], lines["through"][signal])


@pytest.mark.parametrize("length", LENGTHS)
def test_a_partial_notch_converges_to_the_through_notch_as_it_widens(request, length):
    """Partial notches 0.1778 mm x 0.2794 mm, axial widths 1/32, 1/16, 1/8 and 1 of the groove's
    width (0.21, 0.41, 0.82, 6.59 mm): every line grows with the width by more than 0.005 of the
    through notch's line from one width to the next (beyond the 0.2-0.5 % by which halving the
    time step moves mesh3d lines), and at the full width each line is within 2 % of the through
    notch's. Measured (partial / through at f_o, 2f_o, 3f_o; ax and x alike): 0.21 mm [0.54, 0.29,
    0.25], 0.41 mm [0.70, 0.51, 0.48], 0.82 mm [0.92, 0.86, 0.85], 6.59 mm [1.000, 1.000, 1.000]
    (finer across: [0.53, 0.27, 0.23], [0.69, 0.51, 0.47], [0.92, 0.87, 0.85], [1.000, 1.000,
    1.000]); |move| < 5e-7 at full width: a notch across the whole field's width reads as uniform
    across, so the law uses the through notch's strips."""
    lines = request.getfixturevalue(length)
    names = [f"partial-{fraction:.4g}" for fraction in WIDTH_FRACTIONS]
    for signal in SIGNALS:
        ratios = np.array([ratio(lines, name, "through", signal) for name in names])
        assert np.all(np.abs(ratios[-1] - 1.0) < 0.02), (signal, ratios)
        assert np.all(np.diff(ratios, axis=0) > 0.005), (signal, ratios)


@pytest.mark.parametrize("length", LENGTHS)
def test_pit_depth_beyond_the_ball_drop_changes_nothing(request, length):
    """The 0.1778 mm pit 0.2794 mm and 0.5 mm deep: both depths exceed 100 x the ball's drop over a
    through notch of that width (2.5 um at the largest static load), so the ball never reaches
    the bottom and each line moves by less than 1 % (measured: < 2e-11, ax and x: the two fields
    agree wherever the ball reaches: over the pit's floor every slice's overlap max(0, δ - g - d) is 0 at either depth)."""
    case = gate_cases(*SHORT_S)["pit"]
    assert PIT_DEPTH_M > 100.0 * ball_drop_m(case, 0.5 * PIT_DIAMETER_M)
    lines = request.getfixturevalue(length)
    for signal in SIGNALS:
        move = ratio(lines, "deep-pit", "pit", signal) - 1.0
        assert np.all(np.abs(move) < 0.01), (signal, move)


def test_the_gates_partial_widths_fit_the_groove_and_straddle_the_contact():
    """The chosen widths: the full one is the groove's whole width (accepted by the case checks),
    the three others lie inside the rigid overlap's width across the groove at the largest static
    ball load, 2 sqrt(2 δ / (1/r - 1/r_g)), so that the ball feels each change of width."""
    case = gate_cases(*SHORT_S)["through"]
    geometry = case.geometry
    overlap_m = (static_equilibrium(case).max_ball_load_n / case.outer_constant_n_m15) ** (2.0 / 3.0)
    contact_width_m = 2.0 * math.sqrt(2.0 * overlap_m / (1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_groove_radius_m))
    widths = [partial.defects[0].axial_width_m for partial in gate_cases(*SHORT_S).values()
              if partial.name.startswith("partial")]
    assert widths[-1] == pytest.approx(2.0 * geometry.outer_groove_half_width_m, rel=1e-12)
    assert all(width < contact_width_m for width in widths[:-1]), (widths, contact_width_m)
