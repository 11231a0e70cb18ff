"""contact.solver: a solve that does not reach complementarity is a SolverError naming its residual (issue 16)."""

import numpy as np
import pytest

from cases import paper_6205
from cases.case import Case
from cases.errors import CaseError, SolverError
from contact import GridSettings, SolverSettings, healthy_hertz, healthy_solution
from contact.gap import paraboloid_gap_m, raceway_curvature
from contact.grid import grid_around
from contact.influence import Convolver, compliance_per_pa
from contact.solver import solve_for_approach, solve_for_load

PARAMETERS = paper_6205()
CASE = Case("healthy-6205", PARAMETERS.geometry, PARAMETERS.operating)
SMALL = GridSettings(64, 64, 1.1)  # 64² cells: each solve below takes well under a second
LOAD_N = 49.0


def _healthy_gap():
    hertz = healthy_hertz(CASE, "outer", LOAD_N)
    grid = grid_around(SMALL, hertz.semi_minor_m, hertz.semi_major_m)
    return hertz, grid, paraboloid_gap_m(grid, raceway_curvature(CASE.geometry, "outer"))


def test_an_influence_operator_of_negative_compliance_is_a_solver_error_naming_the_residual():
    # A deliberately broken body: η < 0 makes K negative definite, so the first search direction
    # has d·Kd < 0. Before issue 16 the iteration stopped there and returned the start field as if
    # converged; now both controls refuse it, naming the curvature and the complementarity residual.
    hertz, grid, gap = _healthy_gap()
    broken = Convolver(grid, -compliance_per_pa(CASE.geometry))
    pattern = r"case 'broken', model contact \(half-space\): conjugate-gradient curvature d·Kd = -.* is not positive " \
              r"at iteration 1 \(complementarity residual .* m.*check the influence coefficients"
    with pytest.raises(SolverError, match=pattern):
        solve_for_load(gap, grid, broken, LOAD_N, case_name="broken")
    start = (gap < hertz.approach_m).astype(float)  # a positive start where the surfaces overlap
    with pytest.raises(SolverError, match=pattern):
        solve_for_approach(gap, grid, broken, hertz.approach_m, initial_pressure_pa=start, case_name="broken")


def test_a_stopping_rule_met_before_complementarity_is_a_solver_error():
    # Stopped at a relative pressure change of 1e-3 the CG leaves a gap residual of 3.1e-4 of δ
    # (measured), 300 x the default gap_tolerance of 1e-6: refused, naming the residual.
    with pytest.raises(SolverError, match=r"complementarity not reached: gap residual .* m = 0.000\d+ of δ after \d+ "
                                          r"iterations \(allowed 1e-06.*tighten SolverSettings.tolerance"):
        healthy_solution(CASE, "outer", LOAD_N, SMALL, SolverSettings(tolerance=1e-3))
    # ... and accepted when the gap tolerance is loosened past it, the residual then reported.
    loose = healthy_solution(CASE, "outer", LOAD_N, SMALL, SolverSettings(tolerance=1e-3, gap_tolerance=1e-2))
    assert 1e-6 < loose.gap_residual < 1e-2


def test_default_settings_converge_well_inside_the_gap_tolerance():
    # Measured 2.5e-8 - 7.7e-8 on the Hertz checks, 1.1e-7 on the 512 x 32 edge sweep (SolverSettings).
    solution = healthy_solution(CASE, "outer", LOAD_N, SMALL)
    assert solution.gap_residual < 0.5 * SolverSettings().gap_tolerance
    assert (solution.pressure_pa >= 0).all()


@pytest.mark.parametrize(("field", "value"), [("tolerance", 0.0), ("gap_tolerance", 1.5), ("max_iterations", 0)])
def test_bad_solver_settings_name_the_field(field, value):
    with pytest.raises(CaseError, match=rf"contact.{field}: {value!r} is outside the allowed range"):
        SolverSettings(**{field: value})


def test_the_no_overlap_shortcut_reports_zero_load_and_zero_residual():
    hertz, grid, gap = _healthy_gap()
    solution = solve_for_approach(gap + 2 * hertz.approach_m, grid, Convolver(grid, compliance_per_pa(CASE.geometry)),
                                  hertz.approach_m)
    assert solution.load_n == 0.0 and solution.gap_residual == 0.0 and not np.any(solution.pressure_pa)
