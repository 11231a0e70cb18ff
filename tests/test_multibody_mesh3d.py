"""``outer = mesh3d`` (3D GeneralContact against the triangle band) is refused; these fast press
tests (static solves) pin down the measured reasons, see ``multibody.band_contact``. If Exudyn's
GeneralContact changes so that one of them fails, mesh3d is worth revisiting (prototype on branch
``mesh3d-prototype``)."""

from __future__ import annotations

import numpy as np
import pytest

from cases import CaseError, builtin_case
from multibody import MultibodySettings
from multibody.band_contact import band_press_test
from multibody.model import calibration_loads_n
from multibody.static import healthy_static_estimate

NARROW_M = 0.08e-3
"""The band width at which the area penalty is closest to Hertz (line-contact regime)."""


@pytest.fixture(scope="module")
def case():
    return builtin_case("healthy")


@pytest.fixture(scope="module")
def loads(case):
    return np.geomspace(*calibration_loads_n(healthy_static_estimate(case), MultibodySettings()), 5)


def test_mesh3d_is_refused_with_the_reason():
    with pytest.raises(CaseError, match=r"outer: 'mesh3d' is not available \(.*press test"):
        MultibodySettings(outer="mesh3d")


def test_a_band_covering_the_contact_is_a_winkler_foundation_not_hertz(case, loads):
    """The default band (0.505 mm, the Hertz semi-major axis at 100 N; the contact's is 0.40 mm at
    the largest ball load) with a linear penalty per unit area: F ∝ δ^2, so no stiffness gets within
    3 % of K_o δ^1.5 over the load range (measured: exponent 2.06, ±44 % with the best k_A)."""
    test = band_press_test(case.geometry, case.outer_constant_n_m15, loads, 1e15, shrink=1e-4)
    assert test.log_slope > 1.8
    assert test.best_single_constant_error > 0.3


def test_general_contact_drops_penetrated_triangles_of_a_connected_band(case, loads):
    """With shared vertices GeneralContact keeps fewer contacts than triangles penetrated (either
    value of excludeOverlappingTrigSphereContacts), so the penalty is not the sum over them."""
    for exclude in (True, False):
        test = band_press_test(case.geometry, case.outer_constant_n_m15, loads, 1e15, NARROW_M,
                               exclude_overlapping=exclude)
        assert np.all(test.active_contacts < test.penetrated_triangles), exclude


def test_a_narrow_band_depends_on_the_ball_position_beyond_3_percent(case, loads):
    """±0.08 mm, 20 µm triangles: F / (K_o δ^1.5) at positions a fraction of a column apart
    spreads beyond what one k_A can bring within 3 % (measured ±4-7.5 %)."""
    column = 20e-6 / case.geometry.outer_raceway_radius_m
    ratios = np.array([
        band_press_test(case.geometry, case.outer_constant_n_m15, loads, 1e15, NARROW_M,
                        angle_rad=2.5 + fraction * column, shrink=shrink).force_n
        / (case.outer_constant_n_m15 * ((loads / case.outer_constant_n_m15) ** (2.0 / 3.0)) ** 1.5)
        for fraction in (0.0, 0.5, 1.0) for shrink in (0.0, 1e-4)])
    for shrink in (0, 1):
        spread = ratios[shrink::2]
        assert (spread.max() - spread.min()) / (spread.max() + spread.min()) > 0.03, (shrink, spread)
