"""The edge sweep: the load a ball carries at a fixed approach as its centre crosses a defect.

The ball's contact point moves along the outer raceway in the direction of cage rotation;
``position_m`` is its arc length at R_o from the defect's centre angle θ_s (negative before
it). At every position the half-space contact is solved at the same approach δ (the ball's
rigid approach to the healthy raceway; the inner contact and the ring's motion are held, as the
other contact laws are compared at the same δ), on a grid that moves with the ball.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from cases.case import Case
from cases.defect_shape import DefectShape
from cases.errors import CaseError
from cases.static import static_equilibrium
from cases.validation import require_range
from contact.deviation import RacewayDeviation, deviation_on_grid
from contact.fe_operator import WallsConvolver, WallsKernel
from contact.fe_walls import FeSettings, walls_model
from contact.gap import paraboloid_gap_m, raceway_curvature, rigid_overlap_semi_axes_m
from contact.grid import ContactGrid, GridSettings, boundary_on, grid_around
from contact.hertz_check import healthy_hertz
from contact.influence import Convolver, compliance_per_pa
from contact.solver import Compliance, ContactSolution, SolverSettings, require_compliance, solve_for_approach

SWEEP_GRID = GridSettings(rolling_cells=512, axial_cells=32, extent=1.05)
"""Default sweep grid: 512 x 32 cells over ±1.05 x the rigid-overlap semi-axes at δ (no pressure
can lie outside the region where the undeformed surfaces overlap, notch or not). Along x the
cells are 0.51 um at the 6205's static approach. With the notch edges on cell boundaries the
load converges at first order in the cell (singular edge pressure): at the centre of the
single-defect notch 9.88, 9.98, 10.03, 10.06 N on 128, 256, 512, 1024 cells (Richardson limit
10.08 N; 512 cells within 0.5 %). Across the groove a through notch needs few cells (32 and 128
agree to 0.1 %); a pit needs more (``axial_cells`` 64-128)."""


WALLS_NEGLIGIBLE = 1e-5
"""A ball whose healthy pressed area the notch's walls (``compliance="fe"``) move by at most this
fraction of δ keeps the healthy load (the load changes by about 1.5 x that fraction: Q ∝ δ^1.5);
nearer the walls every position is solved."""


@dataclass(frozen=True)
class EdgeSweep:
    """Load (N) against position (m) at approach ``approach_m``, and how it was computed.

    ``healthy_load_n``: the half-space load at δ on the healthy raceway; ``edges_m``: the
    defect's entry and exit edge positions on the ball path (z = 0); ``contact_width_m``: 2 b,
    twice the Hertz semi-minor axis at δ; ``iterations`` per position (0 where the raceway is
    intact under the healthy pressed area, whose solution is then exact); ``gap_residual``: the
    largest complementarity residual over the positions (relative to δ; every solve is held below
    ``SolverSettings.gap_tolerance`` by the solver, which raises a ``SolverError`` otherwise).
    """

    positions_m: np.ndarray
    load_n: np.ndarray
    approach_m: float
    healthy_load_n: float
    edges_m: tuple[float, float]
    contact_width_m: float
    grid: ContactGrid
    iterations: np.ndarray
    gap_residual: float

    def as_record(self) -> dict[str, object]:
        """Plain numbers for ``contact.json``'s ``edge`` entry (SI units)."""
        return {
            "position_m": self.positions_m.tolist(),
            "load_n": self.load_n.tolist(),
            "approach_m": self.approach_m,
            "healthy_load_n": self.healthy_load_n,
            "edges_m": list(self.edges_m),
            "contact_width_m": self.contact_width_m,
            "min_load_n": self.min_load_n,
            "load_at_centre_n": self.load_at_centre_n,
            "load_loss_integral_n_m": self.load_loss_integral_n_m,
            "grid_cells": list(self.grid.shape),
            "cell_m": [self.grid.cell_rolling_m, self.grid.cell_axial_m],
            "iterations_max": int(self.iterations.max()),
            "gap_residual": self.gap_residual,
        }

    @property
    def min_load_n(self) -> float:
        return float(self.load_n.min())

    @property
    def load_at_centre_n(self) -> float:
        """The load interpolated at the defect's centre (position 0)."""
        return float(np.interp(0.0, self.positions_m, self.load_n))

    @property
    def load_loss_integral_n_m(self) -> float:
        """∫ (Q_healthy - Q) ds over the sweep (N m), trapezoidal."""
        loss = self.healthy_load_n - self.load_n
        return float(np.sum(0.5 * (loss[1:] + loss[:-1]) * np.diff(self.positions_m)))


def static_outer_approach_m(case: Case) -> float:
    """δ_o = (Q_max / K_o)^{2/3}: the outer-contact approach of the most loaded ball at rest
    (``cases.static``, healthy bearing)."""
    load_n = static_equilibrium(case).max_ball_load_n
    return healthy_hertz(case, "outer", load_n).approach_m


def contact_width_m(case: Case, approach_m: float) -> float:
    """2 b: the Hertz contact's length along the rolling direction at outer approach δ."""
    load_n = case.outer_constant_n_m15 * approach_m**1.5
    return 2.0 * healthy_hertz(case, "outer", load_n).semi_minor_m


def edge_positions_m(case: Case, defect: DefectShape) -> tuple[float, float]:
    """Entry and exit edges on the ball path (z = 0), arc length at R_o from θ_s (m)."""
    radius_m = case.geometry.outer_raceway_radius_m
    half = radius_m * defect.half_span_rad(radius_m, 0.0)
    return -half, half


def sweep_positions_m(case: Case, defect: DefectShape, approach_m: float, count: int = 100) -> np.ndarray:
    """``count`` positions from one contact width before the entry edge to one after the exit edge."""
    entry, exit_ = edge_positions_m(case, defect)
    width = contact_width_m(case, approach_m)
    return np.linspace(entry - width, exit_ + width, count)


class ApproachSolver:
    """Solves the outer contact of ``case`` at approach δ for a ball anywhere on a deviated raceway.

    With ``edge_spacing_m`` (the distance between a defect's edges on the ball path) the rolling
    cell is shortened to a whole fraction of it, so that once one edge is put on a cell boundary
    (``at(..., edge_m=...)``) the other is too: the deviation is then sampled exactly and the
    load varies smoothly with position instead of in steps of one cell.
    """

    def __init__(
        self,
        case: Case,
        approach_m: float,
        grid: GridSettings = SWEEP_GRID,
        solver: SolverSettings = SolverSettings(),
        edge_spacing_m: float | None = None,
        compliance: Compliance = "half-space",
        defect: DefectShape | None = None,
        fe: FeSettings = FeSettings(),
    ) -> None:
        curvature = raceway_curvature(case.geometry, "outer")
        rolling_m, axial_m = rigid_overlap_semi_axes_m(curvature, approach_m)
        base = grid_around(grid, rolling_m, axial_m)
        if edge_spacing_m is not None and edge_spacing_m >= base.cell_rolling_m:
            cell = edge_spacing_m / math.floor(edge_spacing_m / base.cell_rolling_m)
            base = replace(base, half_rolling_m=0.5 * cell * base.rolling_cells)
        self.grid = base
        self.curvature = curvature
        self.approach_m = approach_m
        self.settings = solver
        self.radius_m = case.geometry.outer_raceway_radius_m
        self.case_name = case.name
        self.compliance = require_compliance(compliance)
        self._convolver = Convolver(self.grid, compliance_per_pa(case.geometry))
        self._walls: WallsKernel | None = None
        self._defect_angle_rad = 0.0 if defect is None else defect.angle_rad
        if self.compliance == "fe":
            if defect is None:
                raise CaseError("contact.compliance: 'fe' needs the defect whose walls it models")
            model = walls_model(case, defect, edge_positions_m(case, defect), fe)
            kernel = model.walls_kernel(self.grid.cell_axial_m, self.grid.axial_cells)
            self._walls = WallsKernel(kernel, model.edges_m, model.surface)

    def operator(self, grid: ContactGrid, ball_angle_rad: float) -> Convolver | WallsConvolver:
        """The compliance operator on ``grid`` for a ball at θ_b: the half-space's, or with the walls."""
        if self._walls is None:
            return self._convolver
        position_m = (ball_angle_rad - self._defect_angle_rad) * self.radius_m
        return WallsConvolver(self._convolver, self._walls, grid, position_m)

    def walls_negligible(self, healthy: ContactSolution, ball_angle_rad: float) -> bool:
        """True for the half-space; for ``fe``, whether the walls move the healthy contact's pressed
        cells by at most ``WALLS_NEGLIGIBLE`` of δ (its load then changes by less than that fraction)."""
        operator = self.operator(healthy.grid, ball_angle_rad)
        if not isinstance(operator, WallsConvolver):
            return True
        shift = operator.walls(healthy.pressure_pa)[healthy.pressure_pa > 0.0]
        return float(np.abs(shift).max(initial=0.0)) <= WALLS_NEGLIGIBLE * self.approach_m

    def healthy(self) -> ContactSolution:
        gap = paraboloid_gap_m(self.grid, self.curvature)
        return solve_for_approach(gap, self.grid, self._convolver, self.approach_m, self.settings, case_name=self.case_name)

    def at(
        self,
        deviation: RacewayDeviation,
        ball_angle_rad: float,
        initial_pressure_pa: np.ndarray | None = None,
        edge_m: float | None = None,
    ) -> ContactSolution:
        """The contact of a ball whose contact point lies at θ_b on the raceway ``deviation``;
        ``edge_m``: a defect edge's x from the ball (m), put on a cell boundary."""
        grid = self.grid if edge_m is None else boundary_on(self.grid, edge_m)
        gap = paraboloid_gap_m(grid, self.curvature) + deviation_on_grid(grid, deviation, ball_angle_rad, self.radius_m)
        return solve_for_approach(
            gap, grid, self.operator(grid, ball_angle_rad), self.approach_m, self.settings, initial_pressure_pa,
            self.case_name,
        )


def edge_solution(
    case: Case,
    defect: DefectShape,
    deviation: RacewayDeviation,
    position_m: float,
    approach_m: float,
    grid: GridSettings = SWEEP_GRID,
    compliance: Compliance = "half-space",
    fe: FeSettings = FeSettings(),
) -> ContactSolution:
    """The contact (pressure field) of one ball at ``position_m`` from ``defect``'s centre."""
    entry_m, exit_m = edge_positions_m(case, defect)
    solver = ApproachSolver(case, approach_m, grid, edge_spacing_m=exit_m - entry_m, compliance=compliance,
                            defect=defect, fe=fe)
    return solver.at(deviation, defect.angle_rad + position_m / solver.radius_m, edge_m=entry_m - position_m)


def warm_start_pa(
    healthy: ContactSolution, previous: tuple[float, ContactSolution] | None, position_m: float, grid: ContactGrid
) -> np.ndarray:
    """The start pressure (Pa) on ``grid`` for the ball at ``position_m``: the healthy pressure (it moves
    with the ball) plus the last solution's departure from it (at ``previous[0]``, m), which the defect
    and its walls cause and which therefore stays with the ring, moved by the whole cells the ring moved
    on the grid (every grid has the defect's edge on a cell boundary, so these are whole). Against the
    last pressure itself: single-defect's 100-position sweep, FE walls, 10635 CG iterations instead of
    15323, the loads within 4.1e-8 (the solver's tolerance 1e-7)."""
    if previous is None:
        return healthy.pressure_pa
    previous_m, solution = previous
    count = grid.rolling_cells
    cells = round((position_m + grid.rolling_m[0] - previous_m - solution.grid.rolling_m[0]) / grid.cell_rolling_m)
    departure = solution.pressure_pa - healthy.pressure_pa
    moved = np.zeros_like(departure)  # moved[i] = departure[i + cells]
    if abs(cells) < count:
        moved[max(-cells, 0):count - max(cells, 0)] = departure[max(cells, 0):count - max(-cells, 0)]
    return healthy.pressure_pa + moved


def edge_sweep(
    case: Case,
    defect: DefectShape,
    deviation: RacewayDeviation,
    positions_m: np.ndarray,
    approach_m: float,
    grid: GridSettings = SWEEP_GRID,
    solver: SolverSettings = SolverSettings(),
    progress: Callable[[int], None] | None = None,
    compliance: Compliance = "half-space",
    fe: FeSettings = FeSettings(),
) -> EdgeSweep:
    """The half-space load at approach δ for the ball at each of ``positions_m`` around ``defect``.

    ``deviation`` is the raceway (``contact.deviation``: the height field of the ring that holds
    ``defect``, or the shapes' own depth); each solve starts from the previous one (``warm_start_pa``).
    ``progress(done)`` is called after each position.
    """
    require_range("approach_m", approach_m, low=0.0, low_inclusive=False)
    positions = np.asarray(positions_m, dtype=float)
    if positions.ndim != 1 or positions.size == 0 or not np.isfinite(positions).all():
        raise CaseError(f"positions_m: expected a non-empty 1-D array of finite positions, got shape {positions.shape}")
    entry_m, exit_m = edge_positions_m(case, defect)
    approach = ApproachSolver(case, approach_m, grid, solver, exit_m - entry_m, compliance, defect, fe)
    healthy = approach.healthy()
    loads, iterations, residual = np.empty(positions.size), np.empty(positions.size, dtype=int), healthy.gap_residual
    previous: tuple[float, ContactSolution] | None = None
    pressed = healthy.pressure_pa > 0.0
    for index, position in enumerate(positions):
        angle = defect.angle_rad + position / approach.radius_m
        if (not deviation_on_grid(approach.grid, deviation, angle, approach.radius_m)[pressed].any()
                and approach.walls_negligible(healthy, angle)):
            # the raceway is intact under the healthy pressed area: the deformed gap is open
            # wherever it deviates, so the healthy solution is this one's exact solution
            loads[index], iterations[index] = healthy.load_n, 0
        else:
            start = warm_start_pa(healthy, previous, position, boundary_on(approach.grid, entry_m - position))
            solution = approach.at(deviation, angle, start, edge_m=entry_m - position)
            loads[index], iterations[index] = solution.load_n, solution.iterations
            residual = max(residual, solution.gap_residual)
            if solution.load_n > 0.0:
                previous = (float(position), solution)
        if progress is not None:
            progress(index + 1)
    return EdgeSweep(
        positions_m=positions,
        load_n=loads,
        approach_m=float(approach_m),
        healthy_load_n=healthy.load_n,
        edges_m=(entry_m, exit_m),
        contact_width_m=contact_width_m(case, approach_m),
        grid=approach.grid,
        iterations=iterations,
        gap_residual=float(residual),
    )
