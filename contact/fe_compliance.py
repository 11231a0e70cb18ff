"""The ring's surface compliance around a through notch by finite elements (issue 20).

The ring near a through notch does not change across the groove (y), so its displacement under
a load on one surface cell is expanded in Fourier modes along y over a period L_y (the block is
repeated every L_y across the groove; far beyond the contact, see ``FeSettings``):

    u_x = U_x(x, z) cos k y,   u_y = U_y(x, z) sin k y,   u_z = U_z(x, z) cos k y,   k = 2π n / L_y,

and each mode is a 2-D problem on the section (``contact.fe_mesh``) in the three amplitudes,
quadratic triangles (scikit-fem ``ElementTriP2``; linear elements lock), isotropic steel, the
block's base fixed, its sides and the raceway free. Its strain amplitudes are those of u with
∂/∂y -> ±k, so its stiffness is K₀ + k K₁ + k² K₂ (three matrices assembled once); k = 0 is
plane strain. Per mode: one sparse LU factorisation (SciPy ``splu``) and one back-substitution
per load cell, the cell's uniform pressure being (2/L_y) ∫ cos k y dy over its width across.

The compliance of the surface cells is cell-averaged (load on cell a, the mean normal
displacement over cell b, both of the same strips along x and width c across the groove):

    C[b, j; a] = Σ_n w_n cos(k_n y_j) sinc(k_n c / 2) F_bᵀ K_n⁻¹ F_a / ℓ_b,

with F_a the consistent load vector of unit traction on strip a, ℓ_b its length, y_j = j c.
The reciprocity of the discrete model makes C[b, j; a] ℓ_b symmetric in a, b. The notched ring
and the intact one are the same mesh with and without the notch's elements; the difference of
their compliances is the notch's walls' contribution, which ``contact.fe_operator`` adds to the
half-space's Love coefficients (the far field of both, base, sides and period, cancels in it).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.sparse import csc_matrix
from scipy.sparse.linalg import splu
from skfem import Basis, BilinearForm, ElementTriP2, ElementVector, FacetBasis, LinearForm, asm

from contact.fe_mesh import NotchSection


@dataclass(frozen=True)
class ModeCompliance:
    """Per Fourier mode n = 0..N across the groove (period ``period_m``), the strips' compliance
    F_bᵀ K_n⁻¹ F_a (m³/Pa, [n, b, a]) of the ``notched`` and the ``intact`` ring; the
    strips are the section's surface cells (``edges_m``, ``surface``)."""

    edges_m: np.ndarray
    surface: np.ndarray
    period_m: float
    notched: np.ndarray
    intact: np.ndarray

    @property
    def lengths_m(self) -> np.ndarray:
        return np.diff(self.edges_m)[self.surface]

    def walls_kernel(self, cross_cell_m: float, cross_cells: int) -> np.ndarray:
        """C_walls[b, a, j] (m/Pa), notched minus intact: the mean normal displacement over strip b,
        cell j across, per pascal on strip a, cell 0, from the modes kept (the load's projection on
        them: a low-pass across the groove at k_max, where a through notch's contact pressure is
        smooth; modes 0..2 against 0..24 move the entry-edge load by 0.19 %)."""
        strips = self.notched - self.intact
        modes = np.arange(strips.shape[0])
        wavenumber = 2.0 * np.pi * modes / self.period_m
        sinc = np.sinc(0.5 * wavenumber * cross_cell_m / np.pi)
        amplitude = np.where(modes == 0, 1.0, 2.0) * cross_cell_m * sinc / self.period_m
        across = sinc[:, None] * np.cos(wavenumber[:, None] * (np.arange(cross_cells) * cross_cell_m)[None, :])
        return np.einsum("n,nba,nj->baj", amplitude, strips, across) / self.lengths_m[:, None, None]


def _strain_orders(u, k_order: int) -> list:
    """The six strain amplitudes' terms of order k^k_order (0 or 1): (xx, yy, zz, xz, xy, yz)."""
    grad, value = u.grad, np.asarray(u)
    if k_order == 0:
        return [grad[0][0], 0.0 * value[1], grad[2][1], 0.5 * (grad[0][1] + grad[2][0]), 0.5 * grad[1][0],
                0.5 * grad[1][1]]
    return [0.0 * value[0], value[1], 0.0 * value[2], 0.0 * value[0], -0.5 * value[0], -0.5 * value[2]]


def _energy(first: list, second: list, lame: float, shear: float):
    trace = (first[0] + first[1] + first[2]) * (second[0] + second[1] + second[2])
    weights = (1.0, 1.0, 1.0, 2.0, 2.0, 2.0)
    return lame * trace + 2.0 * shear * sum(w * a * b for w, a, b in zip(weights, first, second))


def _stiffness_orders(basis: Basis, modulus_pa: float, poisson: float) -> list[csc_matrix]:
    lame = modulus_pa * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson))
    shear = modulus_pa / (2.0 * (1.0 + poisson))
    forms = [
        BilinearForm(lambda u, v, w: _energy(_strain_orders(u, 0), _strain_orders(v, 0), lame, shear)),
        BilinearForm(lambda u, v, w: _energy(_strain_orders(u, 0), _strain_orders(v, 1), lame, shear)
                     + _energy(_strain_orders(u, 1), _strain_orders(v, 0), lame, shear)),
        BilinearForm(lambda u, v, w: _energy(_strain_orders(u, 1), _strain_orders(v, 1), lame, shear)),
    ]
    return [asm(form, basis).tocsc() for form in forms]


def strip_loads(section: NotchSection, element: ElementVector) -> np.ndarray:
    """Consistent load vectors of unit normal traction (into the ring) on each surface strip, [dof, strip]."""
    mesh = section.mesh
    facets = mesh.facets_satisfying(lambda x: np.abs(x[1]) < 1e-12, boundaries_only=True)
    basis = FacetBasis(mesh, element, facets=facets, intorder=4)
    loads = np.zeros((basis.N, section.cell_is_surface.sum()))
    edges = section.load_cell_edges_m
    strips = [(edges[i], edges[i + 1]) for i in np.flatnonzero(section.cell_is_surface)]
    for column, (low, high) in enumerate(strips):
        form = LinearForm(lambda v, w, low=low, high=high: -np.asarray(v)[2] * ((w.x[0] > low) & (w.x[0] < high)))
        loads[:, column] = asm(form, basis)
    return loads


def mode_compliance(section: NotchSection, modulus_pa: float, poisson: float, period_m: float,
                    modes: int, progress: Callable[[int], None] | None = None) -> ModeCompliance:
    """The strips' compliance of the notched and the intact ring in modes 0..``modes`` across the
    groove (``ModeCompliance``); ``progress(done)`` after each mode."""
    element = ElementVector(ElementTriP2(), 3)
    mesh = section.mesh
    full = Basis(mesh, element, intorder=4)
    loads = strip_loads(section, element)
    base = -np.abs(mesh.p[1]).max()
    fixed = full.get_dofs(lambda x: np.abs(x[1] - base) < 1e-12).all()
    solid = np.setdiff1d(np.arange(mesh.t.shape[1]), section.notch_elements)
    intact = _stiffness_orders(full, modulus_pa, poisson)
    notch = _stiffness_orders(Basis(mesh, element, intorder=4, elements=section.notch_elements), modulus_pa, poisson)
    used = np.unique(Basis(mesh, element, elements=solid).element_dofs.ravel())
    models = [([whole - cut for whole, cut in zip(intact, notch)], np.setdiff1d(used, fixed)),  # the notched ring
              (intact, np.setdiff1d(np.arange(full.N), fixed))]
    count = loads.shape[1]
    mirrored = np.arange(count)[::-1]
    symmetric = np.allclose(section.load_cell_edges_m, -section.load_cell_edges_m[::-1], rtol=0.0, atol=1e-12)
    loaded = np.arange(count // 2, count) if symmetric else np.arange(count)  # the mirror gives the rest
    found = np.zeros((2, modes + 1, count, count))
    for n in range(modes + 1):
        wavenumber = 2.0 * np.pi * n / period_m
        for index, (orders, free) in enumerate(models):
            matrix = (orders[0] + wavenumber * orders[1] + wavenumber**2 * orders[2])[free][:, free]
            local = loads[free]
            found[index, n][:, loaded] = local.T @ splu(csc_matrix(matrix)).solve(np.asfortranarray(local[:, loaded]))
            if symmetric:
                left = mirrored[loaded]
                found[index, n][:, left] = found[index, n][mirrored][:, loaded]
        if progress is not None:
            progress(n + 1)
    return ModeCompliance(section.load_cell_edges_m, section.cell_is_surface, float(period_m), found[0], found[1])
