"""Contact-mechanics reference: a ball on the (notched) outer raceway as an elastic half-space.

The frictionless normal contact by the semi-analytical method: Boussinesq-Love influence
coefficients of uniform pressure on rectangular cells (``contact.influence``), their
convolution by zero-padded FFT (Liu, Wang & Liu 2000), the pressure by the constrained
conjugate gradient of Polonsky & Keer 1999 (``contact.solver``), on a gap made of the Hertz
paraboloid of the case's curvatures plus the raceway's deviation (``contact.gap``,
``contact.deviation``). Neither model uses it: it judges their contact laws.

- ``hertz_check(case, raceway, load_n)`` -> ``HertzCheck``: healthy contact vs Hertz.
- ``edge_sweep(case, defect, deviation, positions_m, approach_m, grid)`` -> ``EdgeSweep``: the
  load at a fixed approach as the ball crosses a defect; ``sweep_positions_m``,
  ``static_outer_approach_m`` give the issue's positions and approach; ``edge_solution`` one
  pressure field for pictures; ``height_field_deviation`` / ``shape_deviation`` the raceway.

Frame: x along the rolling direction (with the cage), y across the groove (z); SI units.
Imports only ``cases`` and ``meshes``; imported only by ``comparisons``.
"""

from contact.deviation import RacewayDeviation, deviation_on_grid, height_field_deviation, shape_deviation
from contact.gap import RACEWAYS, Raceway
from contact.grid import ContactGrid, GridSettings
from contact.hertz_check import HERTZ_GRID, HertzCheck, Pair, healthy_hertz, healthy_solution, hertz_check
from contact.solver import ContactSolution, SolverSettings, solve_for_approach, solve_for_load
from contact.sweep import (
    SWEEP_GRID,
    ApproachSolver,
    EdgeSweep,
    contact_width_m,
    edge_positions_m,
    edge_solution,
    edge_sweep,
    static_outer_approach_m,
    sweep_positions_m,
)

__all__ = [
    "ApproachSolver",
    "ContactGrid",
    "ContactSolution",
    "EdgeSweep",
    "GridSettings",
    "HERTZ_GRID",
    "HertzCheck",
    "Pair",
    "RACEWAYS",
    "Raceway",
    "RacewayDeviation",
    "SWEEP_GRID",
    "SolverSettings",
    "contact_width_m",
    "deviation_on_grid",
    "edge_positions_m",
    "edge_solution",
    "edge_sweep",
    "healthy_hertz",
    "healthy_solution",
    "height_field_deviation",
    "hertz_check",
    "shape_deviation",
    "solve_for_approach",
    "solve_for_load",
    "static_outer_approach_m",
    "sweep_positions_m",
]
