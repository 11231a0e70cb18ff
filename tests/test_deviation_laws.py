"""lumped: the geometric deviation law against a brute-force rigid-ball placement."""

import math

import numpy as np
import pytest
from test_lumped_kernel import quasi_static_deflections  # tests/ is on sys.path (pytest's rootdir-less test dir)

from cases import builtin_case
from cases.lines import line_amplitudes
from lumped import LumpedSettings, deviation_shapes, simulate
from lumped.kernel import geometric_deviation_m

CASE = builtin_case("single-defect")
SHAPE = deviation_shapes(CASE, "geometric")[0]
R, r, DEPTH, HALF = SHAPE.raceway_radius_m, SHAPE.ball_radius_m, SHAPE.depth_m, SHAPE.half_span_rad


def law(offset_rad: float) -> float:
    return geometric_deviation_m(math.cos(offset_rad + HALF), math.cos(offset_rad - HALF), R, r, DEPTH)


def brute_force_drop_m(offset_rad: float) -> float:
    """Push a ball of radius r outward along angle ``offset_rad`` until it touches the notched raceway."""
    outside = np.concatenate([np.linspace(-0.2, -HALF, 20000), np.linspace(HALF, 0.2, 20000)])
    material = [np.c_[R * np.cos(outside), R * np.sin(outside)]]
    for edge in (-HALF, HALF):  # notch walls, radial
        radii = np.linspace(R, R + DEPTH, 2000)
        material.append(np.c_[radii * math.cos(edge), radii * math.sin(edge)])
    bottom = np.linspace(-HALF, HALF, 2000)
    material.append(np.c_[(R + DEPTH) * np.cos(bottom), (R + DEPTH) * np.sin(bottom)])
    points = np.vstack(material)
    direction = np.array([math.cos(offset_rad), math.sin(offset_rad)])
    low, high = R - r, R + DEPTH
    for _ in range(60):
        middle = 0.5 * (low + high)
        clear = np.min(np.linalg.norm(points - middle * direction, axis=1)) >= r
        low, high = (middle, high) if clear else (low, middle)
    return low - (R - r)


@pytest.mark.parametrize("fraction", [-0.9, -0.5, 0.0, 0.3, 0.7, 0.99])
def test_geometric_law_matches_brute_force_placement(fraction):
    # Boundary sampled at ~2e-8 rad (0.5 nm on the raceway); 2 nm tolerance on a ~1 µm drop.
    offset = fraction * HALF
    assert law(offset) == pytest.approx(brute_force_drop_m(offset), abs=2e-9)


def test_geometric_law_vanishes_at_the_edges_and_peaks_at_eq_8():
    assert law(HALF) == pytest.approx(0.0, abs=1e-12)
    assert law(-HALF) == pytest.approx(0.0, abs=1e-12)
    assert law(0.0) == pytest.approx(SHAPE.max_deviation_m, rel=1e-9)  # C_dr - C_do, eq. 8
    assert law(0.5 * HALF) == pytest.approx(law(-0.5 * HALF), rel=1e-12)


def test_shallow_notch_bottoms_the_ball():
    assert geometric_deviation_m(math.cos(HALF), math.cos(HALF), R, r, 0.2e-6) == pytest.approx(0.2e-6, rel=1e-9)


def test_smooth_entry_excites_less_than_the_asymptotic_jump():
    lines = {}
    for name in ("asymptotic", "geometric"):
        response = simulate(CASE, LumpedSettings(deviation_law=name))
        lines[name] = line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, CASE.outer_race_frequency_hz,
                                      (1, 2, 3), CASE.simulation.transient_s).amplitudes
    assert np.all(lines["geometric"] < lines["asymptotic"])


def test_linearised_contact_keeps_the_static_deflection_of_the_most_loaded_ball():
    healthy = builtin_case("healthy")
    hertz = simulate(healthy)
    linear = simulate(healthy, LumpedSettings(contact_law="linear"))
    steady = hertz.t_s > healthy.simulation.transient_s
    # Tangent stiffness 1.5 K δ_0^0.5 at δ_0 = x(0): stiffer than Hertz below δ_0, so x is smaller.
    # Closed form (Stribeck's summation, cage-angle mean): 0.60952; the model 0.61000 (gravity's
    # 3.2 N across the load, dynamics): 0.08 % apart, held to 0.3 %.
    ratio = np.mean(linear.x_m[steady]) / np.mean(hertz.x_m[steady])
    hertz_closed = quasi_static_deflections(1.5, 1.0)
    expected = quasi_static_deflections(1.0, 1.5 * hertz_closed[0] ** 0.5).mean() / hertz_closed.mean()
    assert ratio == pytest.approx(expected, rel=3e-3)
