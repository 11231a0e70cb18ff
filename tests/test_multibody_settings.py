"""Multibody settings, contact geometry and the press-test calibration (fast, no dynamics)."""

import math

import numpy as np
import pytest

from cases import CaseError, builtin_case
from multibody import MultibodySettings, press_test, simulate
from multibody.model import calibration_loads_n
from multibody.raceway import calibrated_penalty_n_m2, penalty_force_n, raceway_segments
from cases.static import static_equilibrium


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("outer", "spline", "allowed: ['planar', 'torus']"),
        ("cage", "loose", "allowed: ['kinematic', 'free']"),
        ("segment_m", 1e-3, "segment_m: 0.001 is outside the allowed range"),
        ("target_time_step_s", 1e-3, "target_time_step_s"),
        ("discontinuous_iterations", 0, "discontinuous_iterations: 0 is outside the allowed range [1, 5]"),
        ("spectral_radius", float("nan"), "spectral_radius: must be a finite number"),
    ],
)
def test_invalid_settings_name_the_field_and_the_range(field, value, message):
    with pytest.raises(CaseError, match=message.replace("[", r"\[").replace("(", r"\(")):
        MultibodySettings(**{field: value})


def test_mesh3d_is_refused_as_not_available():
    with pytest.raises(CaseError, match="outer: 'mesh3d' is not available"):
        MultibodySettings(outer="mesh3d")


def test_torus_reference_refuses_defects():
    with pytest.raises(CaseError, match="outer: 'torus' is the healthy reference"):
        simulate(builtin_case("single-defect"), MultibodySettings(outer="torus"))


def test_segments_are_the_clockwise_meshes_profile_with_notch_edges_kept():
    case = builtin_case("two-defects-20deg")
    segments = raceway_segments(case.geometry, case.defects, 5e-6, 36)
    p0, p1 = segments.segments_m[:, :2], segments.segments_m[:, 2:]
    signed_area = 0.5 * np.sum(p0[:, 0] * p1[:, 1] - p1[:, 0] * p0[:, 1])
    assert signed_area < 0.0  # clockwise: the balls (inside) lie right of p0 -> p1
    np.testing.assert_allclose(p1, np.roll(p0, -1, axis=0))  # closed
    radius = np.hypot(p0[:, 0], p0[:, 1])
    depth = case.defects[0].depth_m
    assert math.isclose(radius.max(), case.geometry.outer_raceway_radius_m + depth, rel_tol=1e-12)
    # the notch bottoms: arc length on R_o + d' between the bottom corners = the chord angle of the width
    bottom = radius > case.geometry.outer_raceway_radius_m + 0.999 * depth
    angles = np.degrees(np.arctan2(p0[bottom, 1], p0[bottom, 0]))
    assert abs(angles[(angles > -1) & (angles < 1)].mean()) < 0.01
    assert abs(angles[(angles > 19) & (angles < 21)].mean() - 20.0) < 0.01
    assert set(np.unique(segments.arc_index)) == set(range(36))


def test_press_test_reproduces_hertz_with_outer_constant_within_3_percent():
    """One ball pressed into the unnotched polyline (static solve): F vs K_o δ^1.5 over the
    calibration range 0.1..1.25 x the largest static ball load, at a node and between nodes."""
    case = builtin_case("healthy")
    settings = MultibodySettings()
    loads = calibration_loads_n(static_equilibrium(case), settings)
    penalty = calibrated_penalty_n_m2(case.geometry, case.outer_constant_n_m15, settings.segment_m, loads)
    sample = np.geomspace(*loads, 7)
    for angle in (0.0, 0.5 * settings.segment_m / case.geometry.outer_raceway_radius_m, 1.234):
        test = press_test(case.geometry, case.outer_constant_n_m15, penalty, settings.segment_m, sample, angle)
        assert np.max(np.abs(test.relative_error)) < 0.03, test.relative_error
        # the measured law is the one the calibration assumes (within 0.5 %)
        predicted = penalty_force_n(case.geometry, penalty, settings.segment_m, test.deflection_m)
        np.testing.assert_allclose(test.force_n, predicted, rtol=5e-3)


def test_press_test_error_halves_with_the_segment():
    """The h δ artefact is first order in the segment length: halving h halves the error band."""
    case = builtin_case("healthy")
    loads = (5.0, 60.0)
    spread = []
    for segment in (10e-6, 5e-6):
        penalty = calibrated_penalty_n_m2(case.geometry, case.outer_constant_n_m15, segment, loads)
        test = press_test(case.geometry, case.outer_constant_n_m15, penalty, segment, np.array(loads))
        spread.append(np.ptp(test.relative_error))
    assert spread[1] == pytest.approx(0.5 * spread[0], rel=0.15)
