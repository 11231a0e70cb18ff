"""``outer = mesh3d``: the spatial bearing whose outer contact reads the notched ring's height field
(issue 10). References: Hertz Q = K_o δ^1.5 (press test), ``cases.static`` (rest deflection and
ball loads), the spatial model's own healthy torus (``torus3d``, all C++), the planar model on the
same notches (signatures, dominant orders) and the paper's stated dominant orders.

Runs are 0.14 s with a 0.035 s transient (11 whole ball-pass periods analysed), computed once,
two at a time.
"""

from __future__ import annotations

import dataclasses
import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from cases import builtin_case
from cases.lines import dominant_order, line_amplitudes
from cases.static import static_equilibrium
from multibody import MultibodySettings, simulate
from multibody.model import calibration_loads_n
from multibody.outer_contact import hertz_footprint_ratio, single_ball_force_n
from multibody.press3d import mesh3d_press_test
from multibody.spatial import outer_contact_law

DURATION_S = 0.14
TRANSIENT_S = 0.035
RUNS = {
    "healthy": ("healthy", {"outer": "mesh3d"}),
    "torus3d": ("healthy", {"outer": "torus3d"}),
    "one": ("single-defect", {"outer": "mesh3d"}),
    "two": ("two-defects-20deg", {"outer": "mesh3d"}),
    "three": ("three-defects-13.33deg", {"outer": "mesh3d"}),
    "two-planar": ("two-defects-20deg", {"outer": "planar"}),
    "two-half-step": ("two-defects-20deg", {"outer": "mesh3d", "target_time_step_s": 1e-5}),
    "two-half-grid": ("two-defects-20deg", {"outer": "mesh3d", "height_field_step_m": 1e-6,
                                            "height_field_across_points": 97}),
}


def short(name: str):
    case = builtin_case(name)
    return dataclasses.replace(
        case, simulation=dataclasses.replace(case.simulation, duration_s=DURATION_S, transient_s=TRANSIENT_S))


def _run(job: tuple[str, dict]):
    name, settings = job
    return simulate(short(name), MultibodySettings(**settings))


@pytest.fixture(scope="module")
def runs():
    with ProcessPoolExecutor(max_workers=2) as pool:
        return dict(zip(RUNS, pool.map(_run, RUNS.values())))


def lines(response, signal: str = "ax_m_s2", orders=(1, 2, 3)):
    f_o = builtin_case(response.case_name).outer_race_frequency_hz
    return line_amplitudes(getattr(response, signal), response.sampling_rate_hz, f_o, orders, TRANSIENT_S)


@pytest.fixture(scope="module")
def two_notch_law():
    case = builtin_case("two-defects-20deg")
    return case, outer_contact_law(case, MultibodySettings(outer="mesh3d"))


def test_press_test_is_hertz_at_random_positions(two_notch_law):
    """A check of the law's scaling only: every coordinate of the ball is prescribed (Exudyn static
    solves of one ball pressed into the height field at random (θ, ψ) off the notches, 0.1-1.25 x
    the largest static ball load) and the law evaluated once, and the slice forces are scaled to
    K_o δ^1.5 over the unnotched overlaps by construction, so only round-off is left. Measured:
    1.89e-11 at most (2026-12-18; README "within 2e-11"); tolerance 1e-10 (5.3 x the measured, the
    static solver's own 1e-10 relative tolerance). Solved equilibria and an independent reference:
    tests/test_multibody_press.py."""
    case, law = two_notch_law
    loads = np.geomspace(*calibration_loads_n(static_equilibrium(case), MultibodySettings()), 5)
    rng = np.random.default_rng(10)
    for angle, across in zip(rng.uniform(math.radians(25.0), math.radians(355.0), 3), rng.uniform(-0.03, 0.03, 3)):
        press = mesh3d_press_test(case, law, loads, float(angle), float(across))
        assert np.all(np.abs(press.relative_error) < 1e-10), (angle, press.relative_error)


def test_a_notch_unloads_the_ball_and_its_edges_push_tangentially(two_notch_law):
    """A ball held at its static deflection over the notch at 0 deg: the radial force drops to a
    fraction of Q at the centre (only the edges carry), symmetric about the notch; the tangential
    force is antisymmetric and nonzero where one edge lies under the footprint."""
    case, law = two_notch_law
    field = law.field
    load = static_equilibrium(case).max_ball_load_n
    distance = field.groove_radius_m - law.ball_radius_m + (load / case.outer_constant_n_m15) ** (2.0 / 3.0)
    angles = np.radians([-0.3, 0.0, 0.3, 5.0])
    radial, tangential = [], []
    for angle in angles:
        direction = np.array([math.cos(angle), math.sin(angle), 0.0])
        force = single_ball_force_n(law, (field.groove_centre_radius_m + distance) * direction)
        radial.append(-force @ direction)
        tangential.append(force @ np.array([-direction[1], direction[0], 0.0]))
    assert radial[3] == pytest.approx(load, rel=1e-9)
    assert radial[1] < 0.2 * load
    assert radial[0] == pytest.approx(radial[2], rel=1e-6)
    assert tangential[0] == pytest.approx(-tangential[2], rel=1e-6) and abs(tangential[0]) > 1e-3 * load


def test_hertz_footprint_ratio_is_the_closed_form_of_the_hertz_ellipse():
    """λ = b_Hertz / sqrt(2 δ / c_r) against Johnson's elliptical Hertz contact (Contact Mechanics, eqs.
    4.39 and 4.41a) for the gap A x² + B y² (A across the groove, B along the rolling): κ = a/b
    solves B/A = (κ² E(e) - K(e)) / (K(e) - E(e)), and δ = p_0 b K(e) / E* with the curvature
    relation for B give λ² = (E(e) - (1 - e²) K(e)) / (e² K(e)), e² = 1 - 1/κ² (the circular
    limit is 1/√2), independent of the load. Measured: 0.5563556 (the 6205), 4e-16 from the code's
    (Harris's F(ρ) route, ``cases.hertz``); tolerance 1e-12, round-off of the two root solves."""
    from scipy.optimize import brentq
    from scipy.special import ellipe, ellipk

    geometry = builtin_case("healthy").geometry
    across = 0.5 * (1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_groove_radius_m)
    rolling = 0.5 * (1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_raceway_radius_m)

    def curvature_ratio(kappa: float) -> float:
        m = 1.0 - 1.0 / kappa ** 2
        return (kappa ** 2 * ellipe(m) - ellipk(m)) / (ellipk(m) - ellipe(m))

    kappa = brentq(lambda k: curvature_ratio(k) - rolling / across, 1.0 + 1e-9, 1e3, xtol=1e-14)
    m = 1.0 - 1.0 / kappa ** 2
    expected = math.sqrt((ellipe(m) - (1.0 - m) * ellipk(m)) / (m * ellipk(m)))
    for load in (5.0, 49.0, 200.0):
        assert hertz_footprint_ratio(geometry, load) == pytest.approx(expected, rel=1e-12), load


def test_rest_deflection_and_largest_ball_load_match_the_static_equilibrium(runs):
    """Healthy mesh3d: mean shaft deflection against ``cases.static`` (measured +6.9e-5: the ball set's
    varying compliance about the static position) within 2e-4 (x 2.9), largest ball load within 0.5 %
    (measured +0.18 %, the same ripple at the most loaded ball; x 2.8)."""
    response, reference = runs["healthy"], static_equilibrium(short("healthy"))
    after = response.t_s >= TRANSIENT_S
    assert response.x_m[after].mean() == pytest.approx(reference.x_m, rel=2e-4)
    assert response.ball_force_n[after].max() == pytest.approx(reference.max_ball_load_n, rel=0.005)


def test_unnotched_mesh_matches_the_healthy_torus(runs):
    """f_o line (varying compliance) of the unnotched mesh against the spatial model's Hertz torus
    (ObjectContactSphereTorus, all C++): measured -5.4e-5 along x and ax (same Hertz stiffness; the
    damping differs: Hunt-Crossley χ Q against the torus's constant 100 N s/m); tolerance 2e-4 (x 3.7)."""
    for signal in ("x_m", "ax_m_s2"):
        mesh, torus = lines(runs["healthy"], signal).amplitudes, lines(runs["torus3d"], signal).amplitudes
        assert mesh[0] == pytest.approx(torus[0], rel=2e-4), (signal, mesh, torus)


def test_through_notches_agree_with_the_planar_model(runs):
    """2 notches: normalised signature (each acceleration line over the largest) per line against the
    planar polyline's: measured 0.0022 / 0 / 0.0024 at f_o / 2f_o / 3f_o; tolerance 0.008 (x 3.3), and
    the same dominant order."""
    mesh, planar = lines(runs["two"]).amplitudes, lines(runs["two-planar"]).amplitudes
    assert np.all(np.abs(mesh / mesh.max() - planar / planar.max()) <= 0.008), (mesh, planar)
    assert int(np.argmax(mesh)) == int(np.argmax(planar))


@pytest.mark.parametrize(("run", "order", "signals"), [("one", 1, ("x_m",)), ("two", 2, ("ax_m_s2", "x_m")),
                                                      ("three", 3, ("ax_m_s2", "x_m"))])
def test_dominant_order_follows_the_notch_count(runs, run, order, signals):
    """1/2/3 notches (0, 20 and 13.33 deg apart) -> f_o / 2f_o / 3f_o, as planar. One notch along the
    displacement x only: it is a single impulse per ball pass, whose acceleration lines grow with
    the order in both models (measured ax: mesh3d [0.0103, 0.0346, 0.0805], planar [0.0100,
    0.0325, 0.0751] m/s^2)."""
    for signal in signals:
        assert dominant_order(lines(runs[run], signal)) == order, (run, signal, lines(runs[run], signal).amplitudes)


@pytest.mark.parametrize(("refined", "tolerance"), [("two-half-step", 0.02), ("two-half-grid", 2e-6)])
def test_halving_the_step_or_the_height_field_grid_barely_moves_the_lines(runs, refined, tolerance):
    """2 notches, acceleration lines at f_o..4f_o against the default's. Measured: step halving
    -0.41 / -0.50 / -0.90 / -0.04 % (the integrator's error at 2e-5 s), tolerance 2 % (x 2.2);
    grid (1 um x 97) at most 4.4e-7 (the walls are located on the mesh to 0.1 nm whatever the
    grid, and each slice integrates the field exactly), tolerance 2e-6 (x 4.5)."""
    base = lines(runs["two"], orders=(1, 2, 3, 4)).amplitudes
    other = lines(runs[refined], orders=(1, 2, 3, 4)).amplitudes
    assert np.all(np.abs(other / base - 1.0) < tolerance), (base, other)


def test_response_records_the_spatial_model(runs):
    response = runs["two"]
    assert response.settings["bodies"] == "spatial (6-DOF)" and response.settings["footprint"] == "rigid"
    np.testing.assert_allclose(np.diff(response.t_s), response.settings["time_step_s"], rtol=1e-9)


def test_balls_stay_in_the_groove_plane_under_radial_load():
    """Pure radial load on a symmetric groove, 10 ms through the first notch exit: ball axial
    motion |z| below 1 um (measured 0: nothing pushes axially)."""
    from multibody.solver import solve
    from multibody.spatial import build_spatial_model

    model = build_spatial_model(builtin_case("two-defects-20deg"), MultibodySettings(outer="mesh3d"))
    solution = solve(model, duration_s=0.01)
    assert np.max(np.abs(solution.ball_position_m[:, :, 2])) < 1e-6


def test_free_cage_is_driven_by_friction_at_both_raceways():
    """cage = free with mesh3d: traction at the inner contact and the outer traction torus, as planar.
    Nothing prescribes the cage; rolling without slip makes it turn at eq. (3) less the loaded
    balls' smaller rolling radii: each ball's contacts sit δ_i and δ_o into the rings, ω_j = ω_s
    (R_i - δ_i) / (R_i - δ_i + R_o + δ_o), -8.4e-5 from eq. 3 weighted by the ball loads. Measured:
    mean -1.14e-4 after the transient (max -1.27e-4; the planar model's free cage on its torus:
    the same); tolerance 4e-4 (x 3.5 the measured, 25 x tighter than a 1 % gate)."""
    case = short("healthy")
    response = simulate(case, MultibodySettings(outer="mesh3d", cage="free"))
    after = response.t_s >= TRANSIENT_S
    assert response.cage_speed_rad_s[after].mean() == pytest.approx(case.cage_speed_rad_s, rel=4e-4)


def _centre_at(field, law, load_n, constant, angle_rad):
    distance = field.groove_radius_m - law.ball_radius_m + (load_n / constant) ** (2.0 / 3.0)
    return (field.groove_centre_radius_m + distance) * np.array([math.cos(angle_rad), math.sin(angle_rad), 0.0])


def test_cells_across_the_groove_agree_with_strips_where_notches_run_through(two_notch_law):
    """Cutting across too (h^0.5 per cell, which integrates to h per strip): exact Hertz on the
    nominal torus and within 2 % of the strips at a notch edge (measured 0.9 %)."""
    case, law = two_notch_law
    cells = dataclasses.replace(law, across_spacing_m=25e-6)
    load = static_equilibrium(case).max_ball_load_n
    for angle_deg, tolerance in ((90.0, 1e-9), (-0.3, 0.02)):
        centre = _centre_at(law.field, law, load, case.outer_constant_n_m15, math.radians(angle_deg))
        strips, across = single_ball_force_n(law, centre), single_ball_force_n(cells, centre)
        assert np.linalg.norm(across) == pytest.approx(np.linalg.norm(strips), rel=tolerance)
    assert np.linalg.norm(single_ball_force_n(cells, _centre_at(law.field, law, load, case.outer_constant_n_m15,
                                                                math.radians(90.0)))) == pytest.approx(load, rel=1e-9)


def test_a_notch_narrower_than_the_contact_is_cut_across(two_notch_law):
    """The notch at 0 deg kept only within |ψ| <= 6 rows (±0.1 mm of the 0.94 mm rigid-overlap
    width): the field is no longer uniform across, ``outer_contact_law`` cuts across, and a ball
    centred on the notch carries more than over the through-width notch and less than healthy."""
    from multibody.outer_contact import OuterContactLaw

    case, law = two_notch_law
    field = law.field
    grid, steps = field.grid_m.copy(), field.step_fraction.copy()
    near = np.abs(np.angle(np.exp(1j * field.around_rad))) < math.radians(1.0)
    outside = np.abs(np.arange(grid.shape[0]) - grid.shape[0] // 2) > 6
    grid[np.ix_(outside, near)] = 0.0
    steps[np.ix_(outside, near)] = np.nan
    partial = dataclasses.replace(field, grid_m=grid, step_fraction=steps)
    assert field.uniform_across() and not partial.uniform_across()
    load = static_equilibrium(case).max_ball_load_n
    centre = _centre_at(field, law, load, case.outer_constant_n_m15, 0.0)
    cut = OuterContactLaw(partial, law.ball_radius_m, law.outer_constant_n_m15, law.slice_spacing_m,
                          law.footprint_ratio, law.hunt_crossley_s_m, 25e-6)
    through = np.linalg.norm(single_ball_force_n(law, centre))
    narrow = np.linalg.norm(single_ball_force_n(cut, centre))
    assert 2.0 * through < narrow < 0.9 * load, (through, narrow, load)


def test_hertz_footprint_keeps_the_press_test_and_narrows_the_notch_response(two_notch_law):
    """``footprint = hertz`` (λ = b_Hertz / b_rigid): still exact Hertz on the nominal torus; over the
    notch the narrower footprint leaves the ball less support (the edges lie further out of it)."""
    case, law = two_notch_law
    settings = MultibodySettings(outer="mesh3d", footprint="hertz")
    hertz = outer_contact_law(case, settings)
    assert hertz.footprint_ratio == pytest.approx(hertz_footprint_ratio(case.geometry, 49.0))
    load = static_equilibrium(case).max_ball_load_n
    away = _centre_at(law.field, law, load, case.outer_constant_n_m15, math.radians(90.0))
    assert np.linalg.norm(single_ball_force_n(hertz, away)) == pytest.approx(load, rel=1e-9)
    centre = _centre_at(law.field, law, load, case.outer_constant_n_m15, 0.0)
    assert np.linalg.norm(single_ball_force_n(hertz, centre)) < np.linalg.norm(single_ball_force_n(law, centre))


def test_a_pit_unloads_a_ball_partly_and_is_cut_across():
    """A CWRU pit (0.18 mm, smaller than the 0.25 x 0.9 mm rigid-overlap footprint): the law cuts
    across the groove, a ball centred over the pit at its static deflection keeps part of its load
    (material on both sides of the pit across the groove), and the nominal torus is still exact."""
    case = builtin_case("cwru-or007-6")
    law = outer_contact_law(case, MultibodySettings(outer="mesh3d"))
    assert law.across_spacing_m == MultibodySettings().across_slice_m
    load = static_equilibrium(case).max_ball_load_n
    over = np.linalg.norm(single_ball_force_n(law, _centre_at(law.field, law, load, case.outer_constant_n_m15, 0.0)))
    away = np.linalg.norm(single_ball_force_n(law, _centre_at(law.field, law, load, case.outer_constant_n_m15, 1.0)))
    assert away == pytest.approx(load, rel=1e-9)
    assert 0.2 * load < over < 0.95 * load, (over, load)


def _rolling_force_n(law, load_n, constant, angle_rad, speed_m_s):
    """(radial inward, tangential along the rolling) force (N) on a ball at its static deflection at
    ``angle_rad`` moving along the groove at ``speed_m_s``: the steady rolling state."""
    centre = _centre_at(law.field, law, load_n, constant, angle_rad)
    radial = centre / np.linalg.norm(centre)
    tangent = np.array([-radial[1], radial[0], 0.0])
    force = single_ball_force_n(law, centre, speed_m_s * tangent)
    return np.array([-force @ radial, force @ tangent])


def _orbital_speed_m_s(case):
    return case.cage_speed_rad_s * (case.geometry.inner_raceway_radius_m + case.geometry.ball_radius_m)


def test_rolling_over_the_intact_ring_costs_no_drag(two_notch_law):
    """The slices move with the ball, so rolling over the unnotched torus changes no slice's overlap
    and the Hunt-Crossley damping adds nothing: at the orbital speed (1.47 m/s), 150 deg from the
    notches, the force is the static one. Measured: tangential 5.8e-12 N (1.2e-13 Q, the same round-off
    as at rest), radial unchanged to 1e-14 Q; the former law (the ball's absolute velocity along each
    slice normal) gave a 0.028 N drag (5.8e-4 Q). Tolerance 1e-9 Q: round-off with a 1e4 margin, 6e5
    below the former drag."""
    case, law = two_notch_law
    load = static_equilibrium(case).max_ball_load_n
    rolling = _rolling_force_n(law, load, case.outer_constant_n_m15, math.radians(150.0), _orbital_speed_m_s(case))
    at_rest = _rolling_force_n(law, load, case.outer_constant_n_m15, math.radians(150.0), 0.0)
    assert abs(rolling[1]) < 1e-9 * load, rolling
    assert rolling[0] == pytest.approx(at_rest[0], rel=1e-9)


def _overlap_moments(law, load_n, constant, angle_rad):
    """Independent quadrature (10 nm steps, no slices) of the rigid overlap f(s) = max(0, L(s) - d) along
    the rolling direction at ψ = 0 of a ball at its static deflection at ``angle_rad``: returns
    (∫ f²/2 u_r ds, ∫ f²/2 u_t ds) with u the unit vector from the ball centre to the torus point
    (components in the ball's radial/tangential frame, fixed as the ball rolls), and ∫ L₊ ds."""
    from meshes.heightfield_interp import deviation_many_m

    field = law.field
    arc = np.linspace(-200e-6, 200e-6, 40001)
    outer_radius = field.groove_centre_radius_m + field.groove_radius_m
    around = angle_rad + arc / outer_radius
    centre = _centre_at(field, law, load_n, constant, angle_rad)
    torus = outer_radius * np.stack([np.cos(around), np.sin(around), np.zeros_like(around)], axis=1) - centre
    distance = np.linalg.norm(torus, axis=1)
    level = law.ball_radius_m - distance
    deviation = deviation_many_m(field.grid_m, field.step_fraction, field.around_step_rad, field.across_first_rad,
                                 field.across_step_rad, around, np.zeros_like(around))
    energy = 0.5 * np.maximum(0.0, level - deviation) ** 2
    radial = np.array([math.cos(angle_rad), math.sin(angle_rad), 0.0])
    tangent = np.array([-radial[1], radial[0], 0.0])
    step = arc[1] - arc[0]
    return (np.array([np.sum(energy * (torus @ radial) / distance), np.sum(energy * (torus @ tangent) / distance)]) * step,
            np.sum(np.maximum(level, 0.0)) * step)


def test_damping_over_a_notch_is_the_rate_of_change_of_the_overlap(two_notch_law):
    """Rolling steadily across the through notch at 0 deg (at rest elsewhere): the damping part of the
    force, F(v) - F(0), against the pointwise Hunt-Crossley law f (1 + χ ∂f/∂t) integrated by
    independent quadrature: K_o δ^1.5 χ d/dt ∫ f²/2 u ds / ∫ L₊ ds (``_overlap_moments``, the rate by a
    central difference along the roll). Entering, the overlaps fall and the force drops; leaving,
    it rises by the same: the damping part is odd about the notch centre, the elastic part even.
    Measured: radial within 0.9 % (the sliced law's 10 um slices against 10 nm quadrature),
    tangential within 1.0e-3 N (the former law was 0.014-0.020 N off: its intact-slice drag); odd/even
    to 1e-12 Q. Tolerances: 2 % radial, 2.5e-3 N tangential (x 2.2 and x 2.5 the measured, 6 x
    below the former law's error), 1e-9 Q for the symmetry. The damping's size (README: "±1.7 % of Q
    at 1.47 m/s"): largest |radial damping| / Q over these angles measured 0.01726 (at -0.25 deg;
    0.01726 also on a 0.01 deg sweep of ±0.4 deg), held at 0.017 abs 1e-3 (the README's last digit,
    4 x the 2.6e-4 measured)."""
    case, law = two_notch_law
    load, constant = static_equilibrium(case).max_ball_load_n, case.outer_constant_n_m15
    speed = _orbital_speed_m_s(case)
    centre_distance = np.linalg.norm(_centre_at(law.field, law, load, constant, 0.0))
    scale = constant * ((load / constant) ** (2.0 / 3.0)) ** 1.5 * law.hunt_crossley_s_m * speed / centre_distance
    probe = 3e-6  # rad (0.06 um), 6 quadrature steps
    assert speed == pytest.approx(1.47, abs=5e-3)  # the README's speed; measured 1.4656 m/s
    largest = 0.0
    for angle_deg in (-0.32, -0.28, -0.25, -0.22, -0.1):
        angle = math.radians(angle_deg)
        damping = (_rolling_force_n(law, load, constant, angle, speed)
                   - _rolling_force_n(law, load, constant, angle, 0.0))
        mirrored = (_rolling_force_n(law, load, constant, -angle, speed)
                    - _rolling_force_n(law, load, constant, -angle, 0.0))
        moments = (_overlap_moments(law, load, constant, angle + probe)[0]
                   - _overlap_moments(law, load, constant, angle - probe)[0]) / (2.0 * probe)
        expected = scale * moments * np.array([1.0, -1.0]) / _overlap_moments(law, load, constant, angle)[1]
        largest = max(largest, abs(damping[0]) / load)
        assert damping[0] == pytest.approx(expected[0], rel=0.02), (angle_deg, damping, expected)
        assert abs(damping[1] - expected[1]) < 2.5e-3, (angle_deg, damping, expected)
        assert abs(damping[0] + mirrored[0]) < 1e-9 * load and abs(damping[1] - mirrored[1]) < 1e-9 * load
        elastic = _rolling_force_n(law, load, constant, angle, 0.0), _rolling_force_n(law, load, constant, -angle, 0.0)
        assert abs(elastic[0][0] - elastic[1][0]) < 1e-9 * load and abs(elastic[0][1] + elastic[1][1]) < 1e-9 * load
    assert largest == pytest.approx(0.017, abs=1e-3)
