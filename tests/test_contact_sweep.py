"""contact: the edge sweep of a ball across a through notch at the static approach (issue 12)."""

import json
from functools import cache

import numpy as np
import pytest

from cases import builtin_case
from cases.errors import CaseError
from cases.notch import Notch
from cases.pit import Pit
from contact import (
    SWEEP_GRID,
    ApproachSolver,
    GridSettings,
    edge_positions_m,
    edge_solution,
    edge_sweep,
    height_field_deviation,
    hertz_check,
    shape_deviation,
    static_outer_approach_m,
    sweep_positions_m,
)
from meshes.heightfield import ring_height_field

CASE = builtin_case("single-defect")  # one 0.2 mm x 0.1 mm through notch at 0 deg
NOTCH = CASE.defects[0]
APPROACH_M = static_outer_approach_m(CASE)
COARSE = GridSettings(rolling_cells=128, axial_cells=32, extent=1.05)


@cache
def _sweep(source: str, grid: GridSettings):
    deviation = shape_deviation(CASE.geometry, [NOTCH]) if source == "shape" else height_field_deviation(ring_height_field(CASE))
    return edge_sweep(CASE, NOTCH, deviation, sweep_positions_m(CASE, NOTCH, APPROACH_M), APPROACH_M, grid)


def test_positions_span_one_contact_width_beyond_each_edge():
    positions = sweep_positions_m(CASE, NOTCH, APPROACH_M)
    entry, exit_ = edge_positions_m(CASE, NOTCH)
    width = _sweep("shape", COARSE).contact_width_m
    assert positions.size == 100
    assert positions[0] == pytest.approx(entry - width) and positions[-1] == pytest.approx(exit_ + width)
    assert exit_ - entry == pytest.approx(NOTCH.width_m, rel=1e-4)  # arc vs chord of 0.2 mm at R_o


def test_healthy_load_at_the_static_approach_is_the_static_ball_load():
    # δ_o = (Q_max / K_o)^{2/3}; the half-space carries Q_max back (measured 48.7234 N against
    # 48.7131 N, +2.1e-4 on the 128 x 32 grid; held at 6e-4, 3 x).
    sweep = _sweep("shape", COARSE)
    assert sweep.healthy_load_n == pytest.approx(CASE.outer_constant_n_m15 * APPROACH_M**1.5, rel=6e-4)


def test_load_is_healthy_until_the_notch_reaches_the_pressed_area():
    # Outside the pressed ellipse the deformed gap is open, so removing material there changes
    # nothing: the load is the healthy one (to the sub-cell shift of the grid, 1e-4) until an edge
    # enters |x| < b, and lower as soon as it has (2 cells of margin either way).
    sweep = _sweep("shape", COARSE)
    half_width = 0.5 * sweep.contact_width_m
    margin = 2 * sweep.grid.cell_rolling_m
    entry, exit_ = sweep.edges_m
    clear = (sweep.positions_m < entry - half_width - margin) | (sweep.positions_m > exit_ + half_width + margin)
    assert clear.sum() >= 20
    assert np.allclose(sweep.load_n[clear], sweep.healthy_load_n, rtol=1e-4)
    assert (sweep.iterations[clear] == 0).all()  # recognised as intact, not solved
    inside = (sweep.positions_m > entry - half_width + margin) & (sweep.positions_m < exit_ + half_width - margin)
    assert (sweep.load_n[inside] < sweep.healthy_load_n * (1 - 1e-4)).all()


SYMMETRY_RTOL = 2e-7
"""The notch is symmetric and the positions too, so Q(s) = Q(-s) up to the CG's stopping noise:
measured 4.0e-8 (128 cells) and 4.3e-8 (512 cells) at the largest; held at 2e-7 (5 x)."""


def test_sweep_is_symmetric_about_the_notch_centre_and_lowest_there():
    # The lowest load is the centre's (interpolated between the two middle positions, which mirror
    # each other): measured 1.2e-9 apart, held at 1e-7 (the CG noise, SYMMETRY_RTOL's source).
    sweep = _sweep("shape", COARSE)
    assert np.allclose(sweep.load_n, sweep.load_n[::-1], rtol=SYMMETRY_RTOL, atol=0.0)
    assert 0.0 < sweep.min_load_n < sweep.healthy_load_n
    assert sweep.min_load_n == pytest.approx(sweep.load_at_centre_n, rel=1e-7)
    assert (sweep.load_n >= 0).all() and sweep.gap_residual < 1e-6


def test_centre_load_converges_at_first_order_in_the_cell():
    # Edges on cell boundaries: the error falls in proportion to the rolling cell (singular edge
    # pressure). Successive changes halve (ratio 1.5-3) and the Richardson limit is within 3 %.
    loads = []
    for cells in (64, 128, 256):
        entry, exit_ = edge_positions_m(CASE, NOTCH)
        solver = ApproachSolver(CASE, APPROACH_M, GridSettings(cells, 32, 1.05), edge_spacing_m=exit_ - entry)
        loads.append(solver.at(shape_deviation(CASE.geometry, [NOTCH]), NOTCH.angle_rad, edge_m=entry).load_n)
    first, second = loads[1] - loads[0], loads[2] - loads[1]
    assert 1.5 < first / second < 3.0
    limit = loads[2] + second
    assert abs(loads[1] / limit - 1) < 0.03


def test_height_field_of_the_mesh_gives_the_shape_curve():
    # The mesh's height field locates each wall by bisection to 0.1 nm (meshes.heightfield) and the
    # sweep puts the edges on cell boundaries, so every cell centre reads the same side of the wall as
    # the exact shape: measured identical loss and healthy load (difference 0.0, 128 and 512 cells).
    # Held at 1e-6: a wall 0.1 nm off would move the loss by about 0.1 nm / 0.2 mm = 5e-7.
    exact, mesh = _sweep("shape", COARSE), _sweep("height-field", COARSE)
    assert mesh.healthy_load_n == pytest.approx(exact.healthy_load_n, rel=1e-6)
    assert mesh.load_loss_integral_n_m == pytest.approx(exact.load_loss_integral_n_m, rel=1e-6)


def test_a_warm_start_lying_inside_the_notch_gives_the_cold_start_solution():
    # The healthy pressure as the start at the notch centre presses only where the notch is: the
    # solver drops it and restarts from the gap instead of returning zero load.
    entry, exit_ = edge_positions_m(CASE, NOTCH)
    solver = ApproachSolver(CASE, APPROACH_M, COARSE, edge_spacing_m=exit_ - entry)
    deviation = shape_deviation(CASE.geometry, [NOTCH])
    cold = solver.at(deviation, NOTCH.angle_rad, edge_m=entry)
    warm = solver.at(deviation, NOTCH.angle_rad, solver.healthy().pressure_pa, edge_m=entry)
    assert cold.load_n > 0.1 * CASE.outer_constant_n_m15 * APPROACH_M**1.5
    assert warm.load_n == pytest.approx(cold.load_n, rel=1e-6)


def test_the_ball_bridges_a_round_pit_but_not_a_through_notch_of_the_same_width():
    # CWRU's 0.007 in pit (0.1778 mm, 0.2794 mm deep) under the ball path is far narrower than the
    # contact's 0.8 mm across the groove: the contact bridges it and keeps most of its load, while a
    # through notch of the same width along the path takes most of it away (issue 11's question).
    pit = Pit(NOTCH.angle_rad, 0.1778e-3, 0.2794e-3)
    notch = Notch(NOTCH.angle_rad, 0.1778e-3, 0.2794e-3)
    grid = GridSettings(rolling_cells=128, axial_cells=64, extent=1.05)
    centre = {
        defect.shape_name: edge_solution(CASE.with_defects((defect,)), defect, shape_deviation(CASE.geometry, [defect]),
                                         0.0, APPROACH_M, grid)
        for defect in (pit, notch)
    }
    healthy = CASE.outer_constant_n_m15 * APPROACH_M**1.5
    assert 0.85 * healthy < centre["pit"].load_n < 0.99 * healthy
    assert centre["notch"].load_n < 0.5 * healthy


def test_bad_grid_settings_name_the_field():
    with pytest.raises(CaseError, match=r"contact.rolling_cells: 4 is outside the allowed range \[8, 4096\]"):
        GridSettings(rolling_cells=4)
    with pytest.raises(CaseError, match=r"contact.extent"):
        GridSettings(extent=0.9)


OUTSIDE_CHECK = """The outside check cited in issue 20 (the review read as an outside engineer would): two maintained
half-space libraries, ContactMechanics 1.8.3 and tamaas 2.9.0, solving the same frictionless
contact on the sweep grid (512 cells along the rolling direction, 32 across, single-defect's
0.2 x 0.1 mm notch at the static approach δ_o = 1.62845 um), reproduced the project's 41.6758 N
with the ball centred on the entry edge and 4.9775 N mm load loss to 7 digits; healthy 48.7229 N.
The digits beyond those quoted are this solver's (measured 2026-12-18: 41.675790 N, 4.9775233 N mm,
48.722868 N), which the outside check matched to 7 digits. Held at 1e-6 relative: the CG's
stopping rule moves a load by <= 3e-8 (contact.SolverSettings) and round-off by ~1e-12, while a
real change of the discretisation moves them by more (256 cells: 41.655164 N, 5e-4; healthy
48.722978 N, 2.3e-6)."""
PINNED_EDGE_LOAD_N = 41.675790
PINNED_HEALTHY_LOAD_N = 48.722868
PINNED_LOSS_N_MM = 4.9775233


def test_half_space_loads_on_the_sweep_grid_are_the_outside_checks():
    # OUTSIDE_CHECK (above). One solve on the 512 x 32 grid with the ball centred on the entry edge
    # (about 4 s) and the healthy solve; the height field gives the same edge load to the last digit
    # (its columns hold the notch's walls on the cell boundaries).
    entry, exit_ = edge_positions_m(CASE, NOTCH)
    edge = edge_solution(CASE, NOTCH, shape_deviation(CASE.geometry, [NOTCH]), entry, APPROACH_M, SWEEP_GRID)
    assert edge.grid.shape == (512, 32)
    assert edge.load_n == pytest.approx(PINNED_EDGE_LOAD_N, rel=1e-6)
    assert round(edge.load_n, 4) == 41.6758  # as the outside check quotes it
    healthy = ApproachSolver(CASE, APPROACH_M, SWEEP_GRID, edge_spacing_m=exit_ - entry).healthy()  # the sweep's grid
    assert healthy.load_n == pytest.approx(PINNED_HEALTHY_LOAD_N, rel=1e-6)
    assert round(healthy.load_n, 4) == 48.7229


@pytest.mark.slow
def test_full_sweep_load_loss_is_the_outside_checks():
    # OUTSIDE_CHECK (above): the 100-position sweep on the 512 x 32 grid (3-7 min on this machine).
    full = _sweep("shape", SWEEP_GRID)
    assert full.load_loss_integral_n_m * 1e3 == pytest.approx(PINNED_LOSS_N_MM, rel=1e-6)
    assert round(full.load_loss_integral_n_m * 1e3, 4) == 4.9775
    assert full.healthy_load_n == pytest.approx(PINNED_HEALTHY_LOAD_N, rel=1e-6)


@pytest.mark.slow
def test_full_sweep_is_grid_converged():
    # The default grid (512 x 32) against half its rolling cells: measured 10.0553 against 10.0023 N
    # at the minimum (0.53 %, held at 1 %, 1.9 x) and 4.9775 against 4.9857 N mm lost (0.16 %, held
    # at 0.5 %, 3 x); first-order convergence, the finer grid about twice as close.
    full = _sweep("shape", SWEEP_GRID)
    half = _sweep("shape", GridSettings(SWEEP_GRID.rolling_cells // 2, SWEEP_GRID.axial_cells, SWEEP_GRID.extent))
    assert full.min_load_n == pytest.approx(half.min_load_n, rel=0.01)
    assert full.load_loss_integral_n_m == pytest.approx(half.load_loss_integral_n_m, rel=0.005)
    assert np.allclose(full.load_n, full.load_n[::-1], rtol=SYMMETRY_RTOL, atol=0.0)
    assert full.gap_residual < 1e-6


def test_records_are_plain_json():
    sweep = json.loads(json.dumps(_sweep("shape", COARSE).as_record()))
    assert len(sweep["position_m"]) == len(sweep["load_n"]) == 100
    hertz = json.loads(json.dumps(hertz_check(CASE, "outer", 20.0).as_record()))
    assert set(hertz) >= {"contact", "load_n", "approach_m", "semi_major_m", "semi_minor_m", "peak_pressure_pa"}
    assert set(hertz["approach_m"]) == {"half_space", "hertz"}


@pytest.mark.slow
def test_full_pit_sweep_loses_a_small_fraction_of_what_a_notch_of_its_width_loses():
    # 100 positions across CWRU's 0.1778 mm pit and a through notch of the same width and depth
    # (128 x 64 cells; 256 x 128 moves the pit's loss integral by 2.3 %, its minimum by 0.2 %):
    # measured 0.49 vs 4.03 N mm lost, minimum 45.1 vs 16.3 N of 48.7 N.
    grid = GridSettings(rolling_cells=128, axial_cells=64, extent=1.05)
    sweeps = {}
    for defect in (Pit(NOTCH.angle_rad, 0.1778e-3, 0.2794e-3), Notch(NOTCH.angle_rad, 0.1778e-3, 0.2794e-3)):
        case = CASE.with_defects((defect,))
        deviation = shape_deviation(case.geometry, [defect])
        positions_m = sweep_positions_m(case, defect, APPROACH_M)
        sweeps[defect.shape_name] = edge_sweep(case, defect, deviation, positions_m, APPROACH_M, grid)
    pit, notch = sweeps["pit"], sweeps["notch"]
    assert pit.load_loss_integral_n_m < 0.2 * notch.load_loss_integral_n_m
    assert pit.min_load_n > 0.9 * pit.healthy_load_n and notch.min_load_n < 0.4 * notch.healthy_load_n
    assert np.allclose(pit.load_n, pit.load_n[::-1], rtol=1e-4)


def test_bad_load_approach_or_positions_name_the_argument():
    with pytest.raises(CaseError, match=r"load_n: -5 is outside the allowed range \(0, inf\)"):
        hertz_check(CASE, "outer", -5.0)
    deviation = shape_deviation(CASE.geometry, [NOTCH])
    with pytest.raises(CaseError, match=r"approach_m: 0 is outside the allowed range \(0, inf\)"):
        edge_sweep(CASE, NOTCH, deviation, np.zeros(3), 0.0, COARSE)
    with pytest.raises(CaseError, match=r"positions_m: expected a non-empty 1-D array"):
        edge_sweep(CASE, NOTCH, deviation, np.array([0.0, np.nan]), APPROACH_M, COARSE)
    with pytest.raises(CaseError, match=r"contact.raceway: 'middle'"):
        hertz_check(CASE, "middle", 20.0)
