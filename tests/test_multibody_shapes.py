"""Physics gates of the defect shapes on mesh3d (issues 11, 16), one defect at 0 deg (the load-zone
centre) of the single-defect case, lines at f_o, 2f_o, 3f_o along x (acceleration and displacement):

1. a centred round pit (0.1778 mm, 0.2794 mm deep: CWRU's 0.007 in EDM pit) gives smaller lines
   than a through notch of the same width along the ball path and the same depth, because the
   ball's contact (about 0.96 mm across the groove at the largest static ball load) bridges it;
2. a partial-width notch of that width and depth converges to the through notch as its axial width
   reaches the groove's width (within 2 % at full width), monotonically on 4 widths;
3. what a pit's depth changes: a pit deeper than the ball's drop into it (10 um, 4 x the drop, and
   0.2794 mm) gives the same lines, the ball never reaching its floor; a 1 um pit, shallower than
   the ball's static overlap, has its floor touched and gives other lines;
4. the pit's force and lines are converged on the default height-field grid (issue 16): a ball
   rolled over the pit against the continuum limit of the law, and the lines against a grid twice
   as fine across the groove.

CI runs are 0.14 s with a 0.035 s transient (11 whole ball-pass periods analysed), as in
tests/test_multibody_mesh3d.py, two at a time; the ``slow`` versions run the case's own 0.4 s
(0.1 s transient), and the same short runs on a 2 x finer grid across the groove
(``FINE_ACROSS``). The 2 % scale of the tolerances is the one the mesh3d lines of through notches
are converged to (halving the time step or the height-field grid moves them by < 2 %,
tests/test_multibody_mesh3d.py). Across the groove the contact is cut along the field's own rows
(each row ray cast, its walls located along θ), each cell weighing the wetted part of its strip
(``meshes.heightfield_interp.mean_overlap_m`` with p = 1/2): before issue 16 the cells sat 25 um
apart between rows blended linearly, which widened a pit by up to a row, and the pit / notch
ratios moved from 0.493 / 0.221 / 0.181 (49 rows) to 0.471 / 0.191 / 0.150 (385 rows). Measured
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
BEYOND_DROP_DEPTH_M = 10e-6
"""4 x the ball's largest drop into the pit (2.5 um, ``ball_drop_m``): the floor stays out of reach."""
SHALLOW_DEPTH_M = 1e-6
"""Below the ball's static overlap (1.63 um at the largest static ball load): the ball meets the floor."""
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
        "pit-10um": Pit(0.0, PIT_DIAMETER_M, BEYOND_DROP_DEPTH_M),
        "pit-1um": Pit(0.0, PIT_DIAMETER_M, SHALLOW_DEPTH_M),
        **{f"partial-{fraction:.4g}": Notch(0.0, PIT_DIAMETER_M, PIT_DEPTH_M, axial_width_m=fraction * groove_width_m)
           for fraction in WIDTH_FRACTIONS},
        "through": Notch(0.0, PIT_DIAMETER_M, PIT_DEPTH_M),
    }
    return {name: base.with_defects((defect,), name=name) for name, defect in defects.items()}


FINE_ACROSS = {"height_field_across_points": 193, "across_slice_m": 10e-6}
"""A 2 x finer grid across the groove: 193 rows over the field instead of 97 (7.6 um apart instead of
15.2 um for the single-defect case's ±0.724 mm), a cell on every row (``across_slice_m`` 10 um, so
every row lies within it)."""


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


@pytest.fixture(scope="module")
def fine_pit_lines():
    return run_lines({"pit": gate_cases(*SHORT_S)["pit"]}, FINE_ACROSS)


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
    3f_o, measured: ax and x alike [0.470, 0.191, 0.149] (before issue 16's cells on the rows: [0.493,
    0.221, 0.181], and on a 4 x finer grid then [0.473, 0.194, 0.153]).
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
    notch's. Measured (partial / through at f_o, 2f_o, 3f_o; ax and x alike): 0.21 mm [0.52, 0.26,
    0.22], 0.41 mm [0.69, 0.51, 0.47], 0.82 mm [0.94, 0.89, 0.88], 6.59 mm [1.000, 1.000, 1.000]
    (before issue 16, 49 rows: [0.54, 0.29, 0.25], [0.70, 0.51, 0.48], [0.92, 0.86, 0.85]); |move|
    < 5e-7 at full width: a notch across the whole field's width reads as uniform across, so the law
    uses the through notch's strips."""
    lines = request.getfixturevalue(length)
    names = [f"partial-{fraction:.4g}" for fraction in WIDTH_FRACTIONS]
    for signal in SIGNALS:
        ratios = np.array([ratio(lines, name, "through", signal) for name in names])
        assert np.all(np.abs(ratios[-1] - 1.0) < 0.02), (signal, ratios)
        assert np.all(np.diff(ratios, axis=0) > 0.005), (signal, ratios)


@pytest.mark.parametrize("length", LENGTHS)
def test_a_pit_deeper_than_the_ball_drop_gives_the_same_lines_and_a_shallow_one_does_not(request, length):
    """The 0.1778 mm pit 10 um and 0.2794 mm deep: both exceed the ball's drop over a through notch of
    that width (2.5 um at the largest static load; the pit, bridged across, lets it drop less), so the
    ball never reaches the floor and the lines agree to 2e-5 (measured 1.7e-6, 5.8e-6, 7.3e-6 at f_o,
    2f_o, 3f_o, ax and x alike: where the two meshes place the pit's rim, 1.3 nm apart). 1 um deep,
    below the static overlap (1.63 um), the floor carries part of the load and every line falls by more
    than 5 %, the scale the pit lines are converged to on the grid (measured -11.0 %, -36.5 %, -46.9 %)."""
    case = gate_cases(*SHORT_S)["pit"]
    assert BEYOND_DROP_DEPTH_M > 4.0 * ball_drop_m(case, 0.5 * PIT_DIAMETER_M) > 4.0 * SHALLOW_DEPTH_M
    lines = request.getfixturevalue(length)
    for signal in SIGNALS:
        beyond = ratio(lines, "pit-10um", "pit", signal) - 1.0
        assert np.all(np.abs(beyond) < 2e-5), (signal, beyond)
        shallow = ratio(lines, "pit-1um", "pit", signal) - 1.0
        assert np.all(shallow < -0.05), (signal, shallow)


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


def _torus_level_m(case: Case, overlap_m: float, along_m: np.ndarray, axial_m: np.ndarray) -> np.ndarray:
    """δ - g: the rigid interference of a ball at nominal overlap δ (centre in z = 0) with the nominal
    groove torus at the surface point ``along_m`` (arc at R_o) from the ball and ``axial_m`` across,
    from the exact distance of ball centre and torus point (an independent restatement of the gap)."""
    geometry = case.geometry
    groove, ball = geometry.outer_groove_radius_m, geometry.ball_radius_m
    centre_circle = geometry.outer_raceway_radius_m - groove
    psi = np.arcsin(axial_m / groove)
    theta = along_m / geometry.outer_raceway_radius_m
    rho = centre_circle + groove * np.cos(psi)
    centre = centre_circle + groove - ball + overlap_m
    distance = np.sqrt((rho * np.cos(theta) - centre) ** 2 + (rho * np.sin(theta)) ** 2 + (groove * np.sin(psi)) ** 2)
    return overlap_m - (distance - (ball - overlap_m))


def continuum_force_ratio(case: Case, load_n: float, offsets_m: np.ndarray, points: int = 400) -> np.ndarray:
    """Force on a ball at the nominal overlap of ``load_n`` with the pit ``offsets_m`` ahead of its
    centre, over the unnotched force: the continuum limit of the cut law, whose cells weigh
    max(0, δ - g - d)^(1/2) per area, 1 - ∫∫_pit [√(δ - g) - √(δ - g - d')₊] / ∫∫ √(δ - g)₊ (midpoint
    sums, the pit's disc on a points² grid, the whole contact on 8 x as fine a grid per axis)."""
    pit = case.defects[0]
    overlap_m = (load_n / case.outer_constant_n_m15) ** (2.0 / 3.0)
    geometry = case.geometry
    along_half = 1.1 * math.sqrt(2.0 * overlap_m / (1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_raceway_radius_m))
    across_half = 1.1 * math.sqrt(2.0 * overlap_m / (1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_groove_radius_m))
    along = (np.arange(8 * points) + 0.5) / (8 * points) * 2.0 - 1.0
    s, z = np.meshgrid(along * along_half, along * across_half, indexing="ij")
    whole = np.sqrt(np.clip(_torus_level_m(case, overlap_m, s, z), 0.0, None)).sum() * (4.0 * along_half * across_half
                                                                                          / along.size**2)
    unit = (np.arange(points) + 0.5) / points * 2.0 - 1.0
    t, z = np.meshgrid(unit * pit.radius_m, unit * pit.radius_m, indexing="ij")
    inside = t**2 + z**2 < pit.radius_m**2
    t, z = t[inside], z[inside]
    ratios = []
    for offset in offsets_m:
        level = _torus_level_m(case, overlap_m, t + offset, z)
        lost = np.sqrt(np.clip(level, 0.0, None)) - np.sqrt(np.clip(level - pit.depth_m, 0.0, None))
        ratios.append(1.0 - lost.sum() * (2.0 * pit.radius_m / points) ** 2 / whole)
    return np.array(ratios)


def law_force_ratio(case: Case, law, load_n: float, offsets_m: np.ndarray) -> np.ndarray:
    """The law's force along the ball's radial line, a ball at the nominal overlap of ``load_n`` in z = 0
    with the pit ``offsets_m`` ahead of it, over ``load_n``."""
    from multibody.outer_contact import single_ball_force_n

    field = law.field
    overlap_m = (load_n / case.outer_constant_n_m15) ** (2.0 / 3.0)
    distance = field.groove_centre_radius_m + field.groove_radius_m - law.ball_radius_m + overlap_m
    pit_angle = case.defects[0].angle_rad
    ratios = []
    for offset in offsets_m:
        angle = pit_angle - offset / case.geometry.outer_raceway_radius_m
        radial = np.array([math.cos(angle), math.sin(angle), 0.0])
        ratios.append(-single_ball_force_n(law, distance * radial) @ radial / load_n)
    return np.array(ratios)


PIT_CASES = ("single-defect-pit", "cwru-or007-6", "cwru-or021-6")


def pit_case(name: str) -> Case:
    if name == "single-defect-pit":
        return gate_cases()["pit"]
    return builtin_case(name)


@pytest.mark.parametrize("name", PIT_CASES)
def test_the_pit_force_on_the_default_grid_is_converged_to_its_continuum_limit(name):
    """A ball at its largest static load's overlap rolled over the pit (41 positions over ±(pit radius +
    rigid-overlap half-length)): the default grid's force deficit 1 - F / Q against the continuum
    limit of the law (``continuum_force_ratio``, an independent integral), its mean and its largest
    difference within 5 % of the continuum's mean and peak deficit. Measured (mean, peak): single-defect
    pit -1.4 % / 1.9 % (rows 15.1 um apart), OR007 +0.16 % / 0.77 %, OR021 +0.02 % / 0.35 % (rows 12.0 um
    apart); before issue 16 (49 rows over ±0.505 mm, 25 um cells blended between rows) the single-defect
    pit's mean was +17 % off. 2-4 s a case once its field is cached (built once, 5-20 s)."""
    from multibody.spatial import outer_contact_law

    case = pit_case(name)
    load_n = static_equilibrium(case).max_ball_load_n
    law = outer_contact_law(case, MultibodySettings(outer="mesh3d"))
    geometry = case.geometry
    reach_m = math.sqrt(2.0 * (load_n / case.outer_constant_n_m15) ** (2.0 / 3.0)
                        / (1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_raceway_radius_m))
    offsets = np.linspace(-1.0, 1.0, 41) * (case.defects[0].radius_m + reach_m)
    law_deficit = 1.0 - law_force_ratio(case, law, load_n, offsets)
    continuum_deficit = 1.0 - continuum_force_ratio(case, load_n, offsets)
    mean_error = law_deficit.mean() / continuum_deficit.mean() - 1.0
    peak_error = np.max(np.abs(law_deficit - continuum_deficit)) / continuum_deficit.max()
    assert abs(mean_error) < 0.05 and peak_error < 0.05, (name, mean_error, peak_error)


def test_pit_depth_changes_the_force_only_where_the_ball_reaches_the_floor():
    """A ball centred over the 0.1778 mm pit at the largest static ball load's overlap (1.63 um): the
    10 um and 0.2794 mm deep pits give the same force to 5e-6 (measured 1.3e-6: the overlap max(0, δ - g - d)
    is zero over the floor at either depth; what is left is where the two meshes place the rim, 1.3 nm
    apart); the 1 um pit's floor carries load, so the ball keeps more of it: +0.097 Q, the continuum
    limit's +0.095 Q, within 5 % of the deep pit's deficit (measured 1.2 %)."""
    from multibody.spatial import outer_contact_law

    cases = gate_cases()
    load_n = static_equilibrium(cases["pit"]).max_ball_load_n
    centred = np.zeros(1)
    forces = {name: law_force_ratio(cases[name], outer_contact_law(cases[name], MultibodySettings(outer="mesh3d")),
                                    load_n, centred)[0] for name in ("pit", "pit-10um", "pit-1um")}
    assert forces["pit-10um"] == pytest.approx(forces["pit"], rel=5e-6)
    continuum = {name: continuum_force_ratio(cases[name], load_n, centred)[0] for name in ("pit", "pit-1um")}
    assert continuum["pit-1um"] > continuum["pit"] + 0.05  # the floor's support is large enough to see
    assert forces["pit-1um"] - forces["pit"] == pytest.approx(continuum["pit-1um"] - continuum["pit"],
                                                              abs=0.05 * (1.0 - continuum["pit"]))


def test_a_contact_beyond_the_height_field_is_refused():
    """The field of the single-defect pit covers |z| <= 0.724 mm, the contact cut across the groove up
    to 3 x the largest static ball load (146 N): a ball over the pit at 2 x that is recorded with its
    load, and the run-time message names it and the setting to change; at 0.9 x it nothing is recorded."""
    from multibody.spatial import outer_contact_law

    case = gate_cases()["pit"]
    law = outer_contact_law(case, MultibodySettings(outer="mesh3d"))
    static_n = static_equilibrium(case).max_ball_load_n
    assert law.covered_load_n == pytest.approx(3.0 * static_n, rel=1e-8)  # the field's edge rows lie 1e-9 inside
    law_force_ratio(case, law, 0.9 * law.covered_load_n, np.zeros(1))
    assert law.field_exit_load_n == 0.0
    law_force_ratio(case, law, 2.0 * law.covered_load_n, np.zeros(1))
    assert law.field_exit_load_n == pytest.approx(2.0 * law.covered_load_n, rel=1e-9)
    reason = law.field_exit_reason(law.field_exit_load_n)
    assert f"ball load of {2.0 * law.covered_load_n:.4g} N" in reason and "height_field_load_margin" in reason


def test_the_pit_lines_are_converged_on_the_default_grid(short_lines, fine_pit_lines):
    """The 0.1778 mm pit's lines on the default grid (97 rows, a cell on each) against a grid twice as fine
    across the groove (``FINE_ACROSS``): within 5 % (issue 16's target, 3.3 x the measured). Measured
    (default / fine - 1 at f_o, 2f_o, 3f_o; ax and x alike): -0.35 %, -1.17 %, -1.50 %; before issue 16
    the 3f_o line moved by 20 % from the default grid to a 4 x finer one. One extra 0.14 s run: 58 s
    with its field's build, on the 2-core machine shared with other jobs (load average 8-11)."""
    for signal in SIGNALS:
        move = short_lines["pit"][signal] / fine_pit_lines["pit"][signal] - 1.0
        assert np.all(np.abs(move) < 0.05), (signal, move)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["cwru-or007-6", "cwru-or021-6"])
def test_the_cwru_pit_lines_are_converged_on_the_default_grid(name):
    """The CWRU pits at 6 o'clock (0.1778 and 0.5334 mm, 50 N radial load), their own 0.5 s runs, lines
    at f_o, 2f_o, 3f_o on the default grid against ``FINE_ACROSS``: within 5 %. Measured on 0.14 s runs
    (default / fine - 1 at f_o, 2f_o, 3f_o, ax and x alike): OR007 +0.32 %, +0.91 %, +1.12 %; OR021
    +0.07 %, +0.13 %, +0.15 %; tolerance 5 % (issue 16's target, 4.5 x the largest)."""
    case = builtin_case(name)
    with ProcessPoolExecutor(max_workers=2) as pool:
        default, fine = pool.map(_lines, [(case, {}), (case, FINE_ACROSS)])
    for signal in SIGNALS:
        move = default[signal] / fine[signal] - 1.0
        assert np.all(np.abs(move) < 0.05), (name, signal, move)


def test_a_run_whose_contact_leaves_the_height_field_stops_naming_the_load():
    """With ``height_field_load_margin = 1`` the field ends where the cells of a ball at the largest static
    ball load end; the ball at the load-zone centre, over the pit, reaches that at its first step (and
    drops into the pit, its overlap with the nominal torus growing): SolverError (exit 3) naming the
    load (measured: 48.71 N at t = 2e-5 s) and the setting. It stops within the first steps (its own
    field: 5-20 s to build)."""
    from cases.errors import SolverError

    case = gate_cases(*SHORT_S)["pit"]  # stops within its first steps
    with pytest.raises(SolverError, match=r"a ball load of [0-9.]+ N .* beyond the height field .* raise "
                                          r"height_field_load_margin") as refused:
        simulate(case, MultibodySettings(outer="mesh3d", height_field_load_margin=1.0))
    # the refusal's own reason and remedy, not the engine's wrapped error with the step remedy
    assert refused.value.remedy == "raise height_field_load_margin"
    assert "diverged" not in str(refused.value) and "target_time_step_s" not in str(refused.value)
