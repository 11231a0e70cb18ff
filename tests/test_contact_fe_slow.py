"""contact (slow): the FE walls' reference of single-defect's notch on the default FE model (issue 20).

Every FE model is built once (1-5 min of CPU each) and cached (``contact.fe_walls``); the figures
held here were measured with the models below on 2026-12-18 (printed with ``-s``).
"""

from dataclasses import replace
from functools import cache

import numpy as np
import pytest
from test_contact_fe import half_space_strips_m3_per_pa

from cases import builtin_case
from contact import (
    SWEEP_GRID,
    GridSettings,
    edge_positions_m,
    edge_solution,
    edge_sweep,
    shape_deviation,
    static_outer_approach_m,
    sweep_positions_m,
)
from contact.fe_compliance import mode_compliance
from contact.fe_mesh import SectionSettings, notch_section
from contact.fe_walls import FeSettings, walls_model

pytestmark = pytest.mark.slow

CASE = builtin_case("single-defect")
NOTCH = CASE.defects[0]
APPROACH_M = static_outer_approach_m(CASE)
EDGES_M = edge_positions_m(CASE, NOTCH)
DEVIATION = shape_deviation(CASE.geometry, [NOTCH])
HALF_SPACE_EDGE_N = 41.675790  # tests/test_contact_sweep.py's pin (the outside check)
MIRROR_EDGE_N = 30.6  # issue 20: the mirror (symmetric-loading quarter-space) bound of the wall
DEFAULT = FeSettings()
FEW_MODES = replace(DEFAULT, modes=2)
"""Modes 0..2: the refinement and far-field checks below compare models with as few modes (cheaper
to build), where modes 2 -> 24 move the edge load by 0.19 % and the load loss by 0.10 %."""


@cache
def edge_load_n(fe: FeSettings, grid: GridSettings = SWEEP_GRID) -> float:
    """The FE walls' load with the ball centred on the entry edge (N)."""
    solution = edge_solution(CASE, NOTCH, DEVIATION, EDGES_M[0], APPROACH_M, grid, "fe", fe)
    return solution.load_n


def test_intact_ring_of_the_default_model_is_the_half_space():
    # Default model (10 um cells, two elements each, 4 mm block, period 2.5 mm), modes n = 1..8
    # against the closed-form half-space (K₀), self, neighbour and third strip 0.3 mm from the
    # notch centre: measured within 1.37 % (the self-strip, at the highest modes); held at the
    # issue's 2 %.
    model = walls_model(CASE, NOTCH, EDGES_M, DEFAULT)
    low, high = model.edges_m[:-1][model.surface], model.edges_m[1:][model.surface]
    b = int(np.argmin(np.abs(0.5 * (low + high) - 0.3e-3)))
    worst = 0.0
    for n in range(1, DEFAULT.modes + 1):
        k = 2.0 * np.pi * n / DEFAULT.period_m
        for a in (b, b + 1, b + 3):
            exact = half_space_strips_m3_per_pa(low[b], high[b], low[a], high[a], k)
            worst = max(worst, abs(model.intact[n, b, a] / exact - 1.0))
    print(f"intact vs half-space, modes 1..{DEFAULT.modes}: worst {worst:.4f}")
    assert worst < 0.02


def test_entry_edge_load_lies_between_the_mirror_bound_and_the_half_space():
    # The walls give way: the edge carries less than the half-space's 41.68 N and more than the
    # mirror bound's 30.6 N (the mirror makes the wall's face a plane of symmetry, which frees it
    # more than a free face does). Measured 34.2228 N on the 512 x 32 sweep grid (-17.9 %).
    load = edge_load_n(DEFAULT)
    print(f"FE walls, ball centred on the entry edge: {load:.4f} N")
    assert MIRROR_EDGE_N < load < HALF_SPACE_EDGE_N
    assert load == pytest.approx(34.2228, rel=1e-4)  # the README figure to its printed digits (CG noise 3e-8)


@cache
def loss_n_mm(fe: FeSettings, grid: GridSettings = SWEEP_GRID) -> float:
    """The FE walls' 100-position load loss ∫(Q_h - Q) ds (N mm)."""
    positions = sweep_positions_m(CASE, NOTCH, APPROACH_M)
    sweep = edge_sweep(CASE, NOTCH, DEVIATION, positions, APPROACH_M, grid, compliance="fe", fe=fe)
    return sweep.load_loss_integral_n_m * 1e3


def test_load_loss_is_above_the_half_spaces_and_converges():
    # The 100-position sweep on the 512 x 32 grid loses 7.1638 N mm (benchmarks/contact_fe_speed.py;
    # half-space 4.9775, the walls' lower bound). Each discretisation changed moves it by (measured):
    # contact grid 256 -> 512 cells +0.23 %; on 256 x 32 cells (cheaper), modes 2 -> 24 -0.10 %, FE
    # cells halved +0.47 %, block and period doubled -0.49 %. Held at the 2 % (4 x the largest).
    coarse = GridSettings(256, 32, SWEEP_GRID.extent)
    default = loss_n_mm(DEFAULT)
    shifts = {
        "contact grid 256 -> 512": loss_n_mm(DEFAULT, coarse) / default - 1.0,
        "modes 2 -> 24": loss_n_mm(FEW_MODES, coarse) / loss_n_mm(DEFAULT, coarse) - 1.0,
        "FE cells halved": loss_n_mm(replace(FEW_MODES, section=FEW_MODES.section.refined()), coarse)
        / loss_n_mm(FEW_MODES, coarse) - 1.0,
        "far field doubled": loss_n_mm(replace(FEW_MODES, section=FEW_MODES.section.larger_block(),
                                               period_m=2 * FEW_MODES.period_m, modes=4), coarse)
        / loss_n_mm(FEW_MODES, coarse) - 1.0,
    }
    print(f"FE walls load loss {default:.4f} N mm", {name: f"{shift:+.4%}" for name, shift in shifts.items()})
    assert default == pytest.approx(7.1638, rel=1e-4)  # the benchmark's figure (README), to the CG's noise
    assert default > 4.9775
    assert all(abs(shift) < 0.02 for shift in shifts.values())


def test_entry_edge_load_converges():
    # Each discretisation halved or doubled, the entry-edge load moves by (measured): contact grid
    # 256 -> 512 cells -0.13 %; Fourier modes 2 -> 24 -0.19 %; FE cells and elements halved (modes
    # 0..2) -0.40 %; block twice as wide and deep and the period twice as long (modes 0..4, the same
    # wavenumbers) +0.22 %: the far field does not matter. Held at the 2 % each (5 x the largest).
    default = edge_load_n(DEFAULT)
    shifts = {
        "contact grid 256 -> 512": edge_load_n(DEFAULT, GridSettings(256, 32, SWEEP_GRID.extent)) / default - 1.0,
        "modes 2 -> 24": edge_load_n(FEW_MODES) / default - 1.0,
        "FE cells halved": edge_load_n(replace(FEW_MODES, section=FEW_MODES.section.refined())) / edge_load_n(FEW_MODES) - 1.0,
        "far field doubled": edge_load_n(replace(FEW_MODES, section=FEW_MODES.section.larger_block(),
                                                 period_m=2 * FEW_MODES.period_m, modes=4)) / edge_load_n(FEW_MODES) - 1.0,
    }
    print({name: f"{shift:+.4%}" for name, shift in shifts.items()})
    assert all(abs(shift) < 0.02 for shift in shifts.values())


def test_quarter_plane_corner_load_is_the_wedge_solution():
    # Plane strain (k = 0) at a deep wall: a notch 2 mm wide and 1.5 mm deep, its exit wall's corner
    # a quarter-plane out to ~0.3 mm. A line load P on the 2.2 um strip at the corner, normal to the
    # raceway: the raceway face's normal displacement of the wedge with a force at its apex (Flamant-
    # Michell wedge solution: σ_rr = 2 (A cos θ + B sin θ) / r, faces θ = 0 and -π/2 traction-free;
    # Timoshenko & Goodier, Theory of Elasticity, 3rd ed., art. 36) rises by (2 B / E') ln(r₂/r₁),
    # B = P / (π/2 - 2/π), 3.36 x Flamant's half-plane 2 P / (π E'). Measured for r 11-33, 17-61,
    # 33-82 um: 0.9985, 0.9944, 0.9896 of it; held at the 5 % (0.97-1.03 here, 3 x).
    section = notch_section(-1e-3, 1e-3, 1.5e-3, SectionSettings(edge_cell_m=2e-6, cell_m=40e-6, growth=1.3,
                                                                 reach_m=1.6e-3, side_m=5e-3, depth_m=5e-3))
    model = mode_compliance(section, CASE.geometry.elastic_modulus_pa, CASE.geometry.poisson_ratio, 1e-3, 0)
    low, high = model.edges_m[:-1][model.surface], model.edges_m[1:][model.surface]
    lengths, middle = high - low, 0.5 * (low + high) - 1e-3
    corner = int(np.flatnonzero(low >= 1e-3 - 1e-12)[0])
    plane_modulus = CASE.geometry.elastic_modulus_pa / (1.0 - CASE.geometry.poisson_ratio**2)
    wedge = 2.0 / (np.pi / 2.0 - 2.0 / np.pi) / plane_modulus
    for near, far in ((11e-6, 33e-6), (17e-6, 61e-6), (33e-6, 82e-6)):
        i, j = (int(np.argmin(np.abs(middle - r))) for r in (near, far))
        rise = (model.notched[0, i, corner] / lengths[i] - model.notched[0, j, corner] / lengths[j]) / lengths[corner]
        ratio = rise / (wedge * np.log(middle[j] / middle[i]))
        print(f"r {middle[i] * 1e6:.0f}-{middle[j] * 1e6:.0f} um: FE / wedge {ratio:.4f}")
        assert ratio == pytest.approx(1.0, abs=0.03)


def test_refinement_moves_the_intact_rings_coefficients_by_less_than_one_percent():
    # Issue 20's gate: mesh refinement moves the healthy (intact) per-mode coefficients by at most 1 %.
    # The modes 0..2 model and the same with every FE cell and element halved (cached, as above); each
    # one's self, neighbour and third-strip coefficient (modes n = 1, 2; n = 0 is plane strain, defined
    # up to a constant) over the closed-form half-space's for its own strips (the refined strips are half
    # as long, so the coefficients themselves are not comparable, their errors are), at the strip just
    # outside the exit wall (2.5 -> 1.25 um cells), 0.15 and 0.3 mm from the notch centre (10 -> 5 um).
    # Measured (2026-12-18): at most +0.31 % (the self strip at the wall, n = 2; neighbour -0.16 %,
    # third 0.006 %), at 0.15 and 0.3 mm at most 0.083 %; held at the 1 % (3 x the largest).
    shifts = {}
    refined = replace(FEW_MODES, section=FEW_MODES.section.refined())
    models = [walls_model(CASE, NOTCH, EDGES_M, fe) for fe in (FEW_MODES, refined)]
    for target_m in (EDGES_M[1] + 1e-6, 0.15e-3, 0.3e-3):
        for offset in (0, 1, 3):
            for n in (1, 2):
                k = 2.0 * np.pi * n / FEW_MODES.period_m
                ratios = []
                for model in models:
                    low, high = model.edges_m[:-1][model.surface], model.edges_m[1:][model.surface]
                    b = int(np.argmin(np.abs(0.5 * (low + high) - target_m)))
                    a = b + offset
                    ratios.append(model.intact[n, b, a] / half_space_strips_m3_per_pa(low[b], high[b], low[a], high[a], k))
                shifts[(round(target_m * 1e6), offset, n)] = ratios[1] / ratios[0] - 1.0
    print({key: f"{shift:+.4%}" for key, shift in shifts.items()})
    assert max(abs(shift) for shift in shifts.values()) < 0.01
