"""The healthy contact by the half-space solver next to Hertz's elliptic-integral solution."""

from __future__ import annotations

from dataclasses import dataclass

from cases.case import Case
from cases.hertz_contact import HertzContact, hertz_contact
from cases.validation import require_range
from contact.gap import Raceway, paraboloid_gap_m, raceway_curvature
from contact.grid import GridSettings, grid_around
from contact.influence import Convolver, compliance_per_pa
from contact.solver import ContactSolution, SolverSettings, solve_for_load

HERTZ_GRID = GridSettings(rolling_cells=128, axial_cells=128, extent=1.1)
"""Default grid of the check: 128 x 128 cells over ±1.1 Hertz semi-axes (the Hertz ellipse is
the contact, so 10 % margin suffices; the solver refuses a pressed region touching the edge)."""


@dataclass(frozen=True)
class Pair:
    """One quantity by the half-space solver and by Hertz, in the same SI unit."""

    half_space: float
    hertz: float

    @property
    def relative_difference(self) -> float:
        """half_space / hertz - 1."""
        return self.half_space / self.hertz - 1.0


@dataclass(frozen=True)
class HertzCheck:
    """Approach (m), semi-major (across the groove) and semi-minor axis (m), peak pressure (Pa)."""

    raceway: Raceway
    load_n: float
    approach_m: Pair
    semi_major_m: Pair
    semi_minor_m: Pair
    peak_pressure_pa: Pair
    solution: ContactSolution

    def as_record(self) -> dict[str, object]:
        """The entry of ``contact.json``'s ``hertz`` list (issue 12 layout) plus the CG's figures."""
        record: dict[str, object] = {"contact": self.raceway, "load_n": self.load_n}
        for name, pair in self.pairs.items():
            record[name] = {"half_space": pair.half_space, "hertz": pair.hertz}
        record["solver"] = {
            "iterations": self.solution.iterations,
            "pressure_change": self.solution.pressure_change,
            "gap_residual": self.solution.gap_residual,
            "grid_cells": list(self.solution.grid.shape),
        }
        return record

    @property
    def pairs(self) -> dict[str, Pair]:
        return {
            "approach_m": self.approach_m,
            "semi_major_m": self.semi_major_m,
            "semi_minor_m": self.semi_minor_m,
            "peak_pressure_pa": self.peak_pressure_pa,
        }


def healthy_hertz(case: Case, raceway: Raceway, load_n: float) -> HertzContact:
    """Hertz's solution of the ball on the healthy ``raceway`` of ``case`` under ``load_n``.

    A load that is not a positive finite number is a ``CaseError`` naming ``load_n``."""
    require_range("load_n", load_n, low=0.0, low_inclusive=False)
    geometry = case.geometry
    return hertz_contact(
        raceway_curvature(geometry, raceway), geometry.elastic_modulus_pa, geometry.poisson_ratio, load_n
    )


def healthy_solution(
    case: Case,
    raceway: Raceway,
    load_n: float,
    grid: GridSettings = HERTZ_GRID,
    solver: SolverSettings = SolverSettings(),
) -> ContactSolution:
    """The half-space solution of the healthy contact at ``load_n``, domain from the Hertz semi-axes."""
    hertz = healthy_hertz(case, raceway, load_n)
    contact_grid = grid_around(grid, hertz.semi_minor_m, hertz.semi_major_m)
    gap = paraboloid_gap_m(contact_grid, raceway_curvature(case.geometry, raceway))
    convolver = Convolver(contact_grid, compliance_per_pa(case.geometry))
    return solve_for_load(gap, contact_grid, convolver, load_n, solver, case_name=case.name)


def hertz_check(
    case: Case,
    raceway: Raceway,
    load_n: float,
    grid: GridSettings = HERTZ_GRID,
    solver: SolverSettings = SolverSettings(),
) -> HertzCheck:
    """Half-space vs Hertz for one contact ("outer" or "inner") of ``case`` at ``load_n`` (N)."""
    hertz = healthy_hertz(case, raceway, load_n)
    solution = healthy_solution(case, raceway, load_n, grid, solver)
    return HertzCheck(
        raceway=raceway,
        load_n=float(load_n),
        approach_m=Pair(solution.approach_m, hertz.approach_m),
        semi_major_m=Pair(solution.semi_axial_m, hertz.semi_major_m),
        semi_minor_m=Pair(solution.semi_rolling_m, hertz.semi_minor_m),
        peak_pressure_pa=Pair(solution.peak_pressure_pa, hertz.peak_pressure_pa),
        solution=solution,
    )
