"""Frictionless normal contact on the grid: the constrained conjugate gradient of Polonsky & Keer.

Unknowns: the cell pressures p_ij >= 0. With the rigid gap h_ij (ball and raceway surfaces
before deformation, raceway deviation included), the combined elastic displacement
u = K * p (``contact.influence``) and the approach δ of the two bodies, the deformed gap is

    g_ij = h_ij + u_ij - δ >= 0,   p_ij >= 0,   p_ij g_ij = 0.

Polonsky & Keer 1999 (Wear 231, 206-219) solve it by conjugate gradients restricted to the
cells in contact (p > 0), with negative pressures cut to zero and cells that penetrate while
carrying no pressure put back into contact (the conjugacy is then restarted). Two controls:

- given load W (``solve_for_load``): δ is the mean of h + u over the contact cells at every
  step, the search direction is made mean-free there too, and the pressure is rescaled after
  every step so that Σ p ΔA = W exactly (load balance);
- given approach δ (``solve_for_approach``): the same iteration without the mean and the
  rescaling; the load is the outcome.

Iterations stop when the relative pressure change Σ|p - p_old| / Σ p falls below the tolerance;
the solution reports that change, the iterations and the complementarity residual, which must be
below ``SolverSettings.gap_tolerance`` of δ. A solve that does not get there is a ``SolverError``
naming the residual: too many iterations, a search direction of non-positive curvature d·Kd (an
influence operator that is not positive definite, e.g. a negative compliance), or a stopping rule
met while the gap is still open under pressure or penetrated outside it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from cases.errors import CaseError, SolverError
from contact.grid import ContactGrid
from contact.influence import Convolver
from contact.measure import contact_semi_axes_m

MODEL = "contact (half-space)"
"""The name a ``SolverError`` of this solver gives as its model (time_s is always 0: a static solve);
an operator with a ``model`` attribute (``contact.fe_operator.WallsConvolver``) names its own."""

Compliance = Literal["half-space", "fe"]
COMPLIANCES: tuple[Compliance, ...] = ("half-space", "fe")
"""The body's compliance: ``half-space`` (Love's coefficients for ball and ring, ``contact.influence``)
or ``fe`` (the same plus the notch's walls by finite elements, ``contact.fe_operator``); the solver
itself only applies the operator it is given (any callable p -> u on the grid)."""


def require_compliance(compliance: str) -> Compliance:
    """``compliance`` if it is one of ``COMPLIANCES``, else a ``CaseError`` naming it."""
    if compliance not in COMPLIANCES:
        raise CaseError(f"contact.compliance: {compliance!r} is not one of {COMPLIANCES}")
    return compliance  # type: ignore[return-value]


@dataclass(frozen=True)
class SolverSettings:
    """Stopping rule of the conjugate gradient: relative pressure change below ``tolerance``; the
    result is accepted only if its complementarity residual (``ContactSolution.gap_residual``) is
    below ``gap_tolerance`` of δ.

    At 1e-7 the loads of the 6205 edge sweep agree with those at 1e-9 to 3e-8 and the gap
    residual is below 1e-7 of δ, at 3/4 of the iterations. ``gap_tolerance`` 1e-6: the largest
    residual measured is 1.1e-7 (single-defect edge sweep, 512 x 32 cells) and 7.7e-8 (healthy
    Hertz checks, 5-60 N, 128² and 256² cells), so 1e-6 is 9 x the worst accepted solve; a CG
    stopped at a pressure change of 1e-3 leaves 3.1e-4, at 1e-5 still 1.5e-6 (49 N, 64² cells,
    ``tests/test_contact_solver.py``)."""

    tolerance: float = 1e-7
    max_iterations: int = 2000
    gap_tolerance: float = 1e-6

    def __post_init__(self) -> None:
        for name in ("tolerance", "gap_tolerance"):
            value = getattr(self, name)
            if not 0.0 < value < 1.0:
                raise CaseError(f"contact.{name}: {value!r} is outside the allowed range (0, 1)")
        if not isinstance(self.max_iterations, int) or self.max_iterations < 1:
            raise CaseError(f"contact.max_iterations: {self.max_iterations!r} is outside the allowed range [1, inf)")


@dataclass(frozen=True)
class ContactSolution:
    """The pressure field (Pa, [i_x, j_y] on ``grid``) and what is measured from it.

    ``approach_m``: δ, the approach of ball and raceway (m); ``load_n``: Σ p ΔA;
    ``semi_rolling_m`` / ``semi_axial_m``: half-lengths of the pressed region through the
    pressure peak along x and y (``contact.measure``); ``pressure_change``: the last relative
    pressure change of the iteration; ``gap_residual``: max |g| over the contact cells and max
    penetration over the others, relative to δ.
    """

    grid: ContactGrid
    pressure_pa: np.ndarray
    approach_m: float
    load_n: float
    peak_pressure_pa: float
    semi_rolling_m: float
    semi_axial_m: float
    iterations: int
    pressure_change: float
    gap_residual: float


def solve_for_load(
    gap_m: np.ndarray,
    grid: ContactGrid,
    convolver: Convolver,
    load_n: float,
    settings: SolverSettings = SolverSettings(),
    initial_pressure_pa: np.ndarray | None = None,
    case_name: str = "",
) -> ContactSolution:
    """Pressure carrying ``load_n`` exactly on the rigid gap ``gap_m`` (m); δ is the outcome.

    ``case_name`` names the case in a ``SolverError``."""
    if not load_n > 0.0:
        raise ValueError(f"load must be positive, got {load_n} N")
    return _iterate(gap_m, grid, convolver, settings, initial_pressure_pa, load_n, None, case_name)


def solve_for_approach(
    gap_m: np.ndarray,
    grid: ContactGrid,
    convolver: Convolver,
    approach_m: float,
    settings: SolverSettings = SolverSettings(),
    initial_pressure_pa: np.ndarray | None = None,
    case_name: str = "",
) -> ContactSolution:
    """Pressure at the approach ``approach_m`` (m) on the rigid gap ``gap_m`` (m); the load is the outcome."""
    if not approach_m > 0.0:
        raise ValueError(f"approach must be positive, got {approach_m} m")
    return _iterate(gap_m, grid, convolver, settings, initial_pressure_pa, None, approach_m, case_name)


def _initial_pressure(
    gap_m: np.ndarray, convolver: Convolver, load_n: float | None, approach_m: float | None
) -> np.ndarray:
    """Load control: uniform pressure; approach control: √(rigid overlap), scaled to fit it best."""
    if load_n is not None:
        return np.ones_like(gap_m)
    overlap = np.clip(approach_m - gap_m, 0.0, None)
    shape = np.sqrt(overlap)
    displacement = convolver(shape)
    pressed = overlap > 0.0
    return shape * (displacement[pressed] @ overlap[pressed]) / (displacement[pressed] @ displacement[pressed])


def _iterate(
    gap_m: np.ndarray,
    grid: ContactGrid,
    convolver: Convolver,
    settings: SolverSettings,
    initial_pressure_pa: np.ndarray | None,
    load_n: float | None,
    approach_m: float | None,
    case_name: str,
) -> ContactSolution:
    area = grid.cell_area_m2
    model = getattr(convolver, "model", MODEL)
    load_control = load_n is not None
    if not load_control and not (gap_m < approach_m).any():
        return _solution(grid, np.zeros_like(gap_m), gap_m, convolver, approach_m, 0, 0.0, settings, case_name)
    if initial_pressure_pa is None:
        initial_pressure_pa = _initial_pressure(gap_m, convolver, load_n, approach_m)
    pressure = np.clip(np.array(initial_pressure_pa, dtype=float), 0.0, None)
    if load_control:
        pressure *= load_n / (pressure.sum() * area)
    else:
        pressure[gap_m >= approach_m] = 0.0  # a warm start may press where no overlap is left
    displacement = convolver(pressure)
    direction = np.zeros_like(pressure)
    previous_norm, conjugate, restarted, change = 1.0, False, False, np.inf
    for iteration in range(1, settings.max_iterations + 1):  # noqa: B007 (the count is reported after the loop)
        contact = pressure > 0.0
        count = np.count_nonzero(contact)
        if count == 0:  # a start far from the solution was cut to nothing: restart from the gap
            if load_control or restarted:
                raise SolverError(case_name, model, 0.0, "all pressures vanished", "check the gap field")
            restarted, conjugate = True, False
            pressure = np.clip(_initial_pressure(gap_m, convolver, None, approach_m), 0.0, None)
            displacement = convolver(pressure)
            contact = pressure > 0.0
            count = np.count_nonzero(contact)
            if count == 0:
                raise SolverError(case_name, model, 0.0, "no positive start pressure fits the rigid overlap",
                                  "check the influence coefficients (compliance > 0) and the gap field")
        residual = gap_m + displacement
        residual -= _masked_sum(residual, contact) / count if load_control else approach_m
        residual_in_contact = np.where(contact, residual, 0.0)
        norm = _dot(residual_in_contact, residual_in_contact)
        direction = residual_in_contact + (norm / previous_norm if conjugate else 0.0) * direction * contact
        previous_norm = norm
        response = convolver(direction)
        shift = _masked_sum(response, contact) / count if load_control else 0.0
        curvature = _dot(direction, response) - shift * direction.sum()
        if curvature <= 0.0:
            if norm == 0.0:  # the residual vanished exactly: nothing left to minimise
                break
            raise SolverError(
                case_name, model, 0.0,
                f"conjugate-gradient curvature d·Kd = {curvature:.3g} is not positive at iteration {iteration} "
                f"(complementarity residual {_residual_m(residual, contact):.3g} m, relative pressure change "
                f"{change:.3g})",
                "check the influence coefficients (compliance > 0) and the gap field",
            )
        step = _dot(residual_in_contact, direction) / curvature
        trial = pressure - step * direction
        updated = np.clip(trial, 0.0, None)
        overlap = (updated == 0.0) & (residual < 0.0)
        conjugate = not overlap.any()
        updated[overlap] -= step * residual[overlap]
        if conjugate and not (trial < 0.0).any():
            displacement -= step * response  # linear step: no convolution needed
        else:
            displacement = convolver(updated)
        if load_control:
            scale = load_n / (updated.sum() * area)
            updated *= scale
            displacement *= scale
        total = updated.sum()
        change = np.abs(updated - pressure).sum() / total if total > 0.0 else np.inf
        pressure = updated
        if change < settings.tolerance:
            break
    else:
        raise SolverError(
            case_name, model, 0.0,
            f"conjugate gradient not converged in {settings.max_iterations} iterations "
            f"(relative pressure change {change:.3g})",
            "raise SolverSettings.max_iterations or loosen the tolerance",
        )
    return _solution(grid, pressure, gap_m, convolver, approach_m, iteration, float(change), settings, case_name)


def _residual_m(deformed_gap_m: np.ndarray, contact: np.ndarray) -> float:
    """The complementarity residual (m): max |g| over the contact cells and max penetration -g elsewhere."""
    return float(max(np.abs(deformed_gap_m[contact]).max(initial=0.0), -deformed_gap_m[~contact].min(initial=0.0)))


def _dot(first: np.ndarray, second: np.ndarray) -> float:
    return float(np.dot(first.ravel(), second.ravel()))


def _masked_sum(values: np.ndarray, mask: np.ndarray) -> float:
    return float(np.dot(values.ravel(), mask.ravel().astype(float)))


def _solution(
    grid: ContactGrid,
    pressure_pa: np.ndarray,
    gap_m: np.ndarray,
    convolver: Convolver,
    approach_m: float | None,
    iterations: int,
    change: float,
    settings: SolverSettings,
    case_name: str,
) -> ContactSolution:
    contact = pressure_pa > 0.0
    model = getattr(convolver, "model", MODEL)
    rigid_and_elastic = gap_m + convolver(pressure_pa)
    if approach_m is None:
        approach_m = float(rigid_and_elastic[contact].mean())
    if contact.any() and (contact[0].any() or contact[-1].any() or contact[:, 0].any() or contact[:, -1].any()):
        raise SolverError(
            case_name, model, 0.0,
            "the pressed region reaches the edge of the grid",
            "enlarge GridSettings.extent",
        )
    residual_m = _residual_m(rigid_and_elastic - approach_m, contact)
    gap_residual = residual_m / approach_m if approach_m > 0.0 else float("inf")
    if not gap_residual <= settings.gap_tolerance:
        raise SolverError(
            case_name, model, 0.0,
            f"complementarity not reached: gap residual {residual_m:.3g} m = {gap_residual:.3g} of δ after "
            f"{iterations} iterations "
            f"(allowed {settings.gap_tolerance:.3g}, relative pressure change {change:.3g})",
            "tighten SolverSettings.tolerance",
        )
    semi_rolling, semi_axial = contact_semi_axes_m(grid, pressure_pa)
    return ContactSolution(
        grid=grid,
        pressure_pa=pressure_pa,
        approach_m=float(approach_m),
        load_n=float(pressure_pa.sum() * grid.cell_area_m2),
        peak_pressure_pa=float(pressure_pa.max()),
        semi_rolling_m=semi_rolling,
        semi_axial_m=semi_axial,
        iterations=iterations,
        pressure_change=change,
        gap_residual=gap_residual,
    )
