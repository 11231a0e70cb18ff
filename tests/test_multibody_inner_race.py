"""mesh3d's inner-race defect (issue 19): the inner ring's height field and the contact that reads it in the
ring's rotating frame (``multibody.inner_raceway``), at kernel level. CI, about 15 s in all (the coarse fields'
builds, numba's compilation); the runs are in tests/test_multibody_inner_race_runs.py."""

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.defects import Notch
from cases.hertz import inner_contact_curvature
from cases.hertz_contact import hertz_contact
from meshes.heightfield import HeightFieldSettings, ring_height_field
from multibody.inner_raceway import InnerContactLaw, connector_force_n, inner_contact_law

CASE = builtin_case("cwru-ir007")  # one 0.1778 mm pit, 0.2794 mm deep, at 0 deg of the inner ring's frame
COARSE = HeightFieldSettings(around_step_m=1e-5)
"""10 µm around (the default 2 µm) keeps the builds to seconds; walls are still bisected to 2^-14 of a cell."""
WIDE_NOTCH = Notch(0.0, 1.0e-3, 0.1e-3, part="inner")
"""A through notch 1 mm along, wider than any contact here (rolling half-width 0.15 mm at 50 N)."""


def _field(case, settings=COARSE):
    return ring_height_field(case, settings, part="inner")


def _centre_m(law: InnerContactLaw, ball_load_n: float, angle_rad: float, contact_angle_rad: float = 0.0) -> np.ndarray:
    """The ball centre (m, from the ring's centre) δ = (Q / K_i)^(2/3) into the nominal torus at ``angle_rad``
    around and ``contact_angle_rad`` across the groove."""
    distance = law.groove_radius_m - law.ball_radius_m + (ball_load_n / law.inner_constant_n_m15) ** (2.0 / 3.0)
    rho = law.centre_radius_m - distance * math.cos(contact_angle_rad)
    return np.array([rho * math.cos(angle_rad), rho * math.sin(angle_rad), distance * math.sin(contact_angle_rad)])


def _force_n(law: InnerContactLaw, centre_m, ring_angle_rad: float = 0.0, prefix=None) -> np.ndarray:
    """The force on the ball (N, global frame), at rest."""
    return -connector_force_n(law.parameters, law.grid_m, law.step_fraction,
                              law.rough_prefix if prefix is None else prefix, np.asarray(centre_m, dtype=float),
                              np.zeros(3), ring_angle_rad)


def _normal(angle_rad: float, contact_angle_rad: float) -> np.ndarray:
    """The nominal contact normal on the ball, away from the inner raceway (unit)."""
    return np.array([math.cos(contact_angle_rad) * math.cos(angle_rad), math.cos(contact_angle_rad) * math.sin(angle_rad),
                     -math.sin(contact_angle_rad)])


def test_the_unnotched_inner_rings_field_is_the_torus_and_the_pit_is_measured_back():
    """The intact inner ring's ray-cast field is 0 everywhere (its facets within the 120 nm tolerance, measured 0)
    with no wall; the CWRU pit's field has its depth 0.2794 mm (measured 0.27942 mm: facets, 2e-4 held 1e-3),
    walls on the centre row at ±r_pit = ±0.0889 mm around R_i (measured within 1 nm on the 2 µm grid; held to
    0.5 % of r_pit here on the 10 µm grid), and no row beyond the pit's radius across the groove touched."""
    healthy = _field(dataclasses.replace(CASE, defects=(), name="intact"))
    assert np.all(healthy.grid_m == 0.0) and not np.any(np.isfinite(healthy.step_fraction))
    field = _field(CASE)
    pit = CASE.defects[0]
    assert field.grid_m.max() == pytest.approx(pit.depth_m, rel=1e-3)
    middle = field.grid_m.shape[0] // 2
    cells = np.flatnonzero(np.isfinite(field.step_fraction[middle]))
    columns = field.grid_m.shape[1]
    edges = (cells + field.step_fraction[middle, cells] + 0.5 * columns) % columns - 0.5 * columns
    edges_m = np.sort(edges) * field.around_step_rad * field.raceway_radius_m
    np.testing.assert_allclose(edges_m, [-pit.radius_m, pit.radius_m], rtol=5e-3)
    touched = np.flatnonzero(field.grid_m.max(axis=1) > 0.0)
    assert np.all(np.abs(field.across_rad[touched] * field.groove_radius_m) < pit.radius_m)


def test_the_field_path_on_an_intact_ring_is_the_exact_torus_law_and_hertz():
    """Healthy limit of the law itself: the strips (and cells) forced everywhere (a rough-cell count standing in
    for a defect) over the intact ring's zero field give K_i δ^1.5 along the nominal normal at 40 random balls
    (loads 1-150 N, contact angles ±15 deg, any ring angle): measured 8.3e-12 of Q, held 1e-10 (round-off of
    ~40 strip sums). Press test: at the Hertz approach of ``cases.hertz_contact`` for the inner raceway's own
    curvatures (an independent elliptic-integral solution), the force is Q within 3.6e-12 (held 1e-10)."""
    law = inner_contact_law(CASE, 100.0, _field(dataclasses.replace(CASE, defects=(), name="intact")), 10e-6, 15e-6)
    rough = np.arange(law.rough_prefix.size, dtype=np.int64)  # every cell "rough": the field is read everywhere
    generator = np.random.default_rng(19)
    for _ in range(40):
        load, alpha = generator.uniform(1.0, 150.0), generator.uniform(-0.26, 0.26)
        angle, ring = generator.uniform(-math.pi, math.pi), generator.uniform(0.0, 2.0 * math.pi)
        for across in (0.0, law.across_spacing_m):
            cut = dataclasses.replace(law, across_spacing_m=across)
            force = _force_n(cut, _centre_m(cut, load, angle, alpha), ring, rough)
            np.testing.assert_allclose(force, load * _normal(angle, alpha), rtol=0.0, atol=1e-10 * load)
    geometry = CASE.geometry
    for load in (5.0, 20.0, 50.0, 100.0):
        approach = hertz_contact(inner_contact_curvature(geometry), geometry.elastic_modulus_pa, geometry.poisson_ratio,
                                 load).approach_m
        centre = np.array([law.centre_radius_m - (law.groove_radius_m - law.ball_radius_m + approach), 0.0, 0.0])
        assert np.linalg.norm(_force_n(law, centre)) == pytest.approx(load, rel=1e-10)


def test_the_field_is_read_in_the_rings_rotating_frame():
    """A ball at θ + φ on the ring turned by φ feels the force of the ball at θ on the unturned ring, turned by φ
    (the pit rides with the ring): measured 1e-13 of Q at 12 positions over the pit, held 1e-9; and the pit
    takes 24 % of a 30 N ball's force at its centre (a ball away from it: the nominal force, within 1e-10 of Q)."""
    law = inner_contact_law(CASE, 100.0, _field(CASE), 10e-6, 15e-6)
    turn = 2.1
    rotation = np.array([[math.cos(turn), -math.sin(turn), 0.0], [math.sin(turn), math.cos(turn), 0.0], [0.0, 0.0, 1.0]])
    for offset_m in np.linspace(-0.3e-3, 0.3e-3, 12):
        angle = offset_m / CASE.geometry.inner_raceway_radius_m
        still = _force_n(law, _centre_m(law, 30.0, angle))
        turned = _force_n(law, _centre_m(law, 30.0, angle + turn), turn)
        np.testing.assert_allclose(turned, rotation @ still, rtol=0.0, atol=1e-9 * 30.0)
    centred = np.linalg.norm(_force_n(law, _centre_m(law, 30.0, 0.0)))
    assert 0.6 < centred / 30.0 < 0.9  # measured 0.756
    away = _force_n(law, _centre_m(law, 30.0, 0.5))  # the nominal law: K_i δ^1.5 n (measured 4.1e-12 of Q: δ's round trip)
    np.testing.assert_allclose(away, 30.0 * _normal(0.5, 0.0), rtol=0.0, atol=1e-10 * 30.0)


def test_a_notch_edge_at_the_contact_centre_carries_half_the_load_and_a_notch_none():
    """Through notch 1 mm along: with its entry edge under the contact centre, the rigid footprint is wet on one
    side only, so by symmetry the normal force is Q / 2 (the centre strip half wet): measured 0.5 within 2e-4
    (the wall placed to 2^-14 of a 10 µm cell, the convex ring's strips slightly uneven), held 2e-3; the edge's
    remaining strips push the ball toward the notch (tangential part > 0 along +θ). A ball in the middle of the
    notch, less deep than it, is free: 0 N to round-off (measured 2e-17 N, held 1e-12 Q)."""
    case = dataclasses.replace(CASE, defects=(WIDE_NOTCH,), name="inner-notch")
    field = _field(case)
    assert field.uniform_across()  # 100 µm deep: beyond any ball's reach at every ψ, so strips only
    law = inner_contact_law(case, 100.0, field, 10e-6, 0.0)
    entry_rad = WIDE_NOTCH.edges_rad(CASE.geometry.inner_raceway_radius_m)[0]
    for load in (10.0, 50.0):
        force = _force_n(law, _centre_m(law, load, entry_rad))
        normal = _normal(entry_rad, 0.0)
        assert force @ normal / load == pytest.approx(0.5, abs=2e-3)
        assert force @ np.array([-math.sin(entry_rad), math.cos(entry_rad), 0.0]) > 0.0
        np.testing.assert_allclose(_force_n(law, _centre_m(law, load, WIDE_NOTCH.angle_rad)), 0.0, atol=1e-12 * load)
