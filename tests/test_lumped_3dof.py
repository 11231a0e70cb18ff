"""The lumped model's 3-DOF variant (``degrees_of_freedom = 3``: the inner ring's axial z free).

CI, 0.3-0.4 s cases; about 2 s together once the kernel is compiled (measured 1.4 s).
"""

import dataclasses
import math

import numpy as np
import pytest

from cases import CaseError, builtin_case
from cases.defects import Notch, Pit
from cases.lines import line_amplitudes
from cases.static import combined_equilibrium
from lumped import LumpedSettings, deviation_shapes, simulate

THREE = LumpedSettings(degrees_of_freedom=3)


def with_loads(case, axial_load_n, clearance_m=0.0):
    geometry = dataclasses.replace(case.geometry, diametral_clearance_m=clearance_m)
    return dataclasses.replace(case, geometry=geometry,
                               operating=dataclasses.replace(case.operating, axial_load_n=axial_load_n))


@pytest.mark.parametrize("name", ["two-defects-20deg", "three-defects-13.33deg"])
def test_without_axial_load_and_clearance_it_is_the_papers_2dof_model(name):
    """z stays 0 and every signal equals the 2-DOF run to 5e-13 of its largest value. Measured worst
    1.08e-13 (a_y on two-defects-20deg, 9.6e-14 on three-defects; 4e-15 on x), 1.4e-13 in an earlier
    run: δ = s - (A + λ) rounds at 1 ulp of A (5e-20 m) where the 2-DOF model subtracts nothing; 5e-13
    is 3.6-4.6 x that (the issue's bound was 1e-12). The f_o..3f_o acceleration lines (what
    ``assumptions``' "3-DOF, no axial load" row reports) move by at most 6.0e-12 % (measured, a_x
    3f_o on two-defects-20deg; 5.5e-12 % on three-defects): held at 2e-11 % (3.3 x; the assumptions rows,
    computed on the variants' cases, measure 2.3e-11 %: tests/test_cwru_load_state.py)."""
    case = builtin_case(name)
    planar, spatial = simulate(case), simulate(case, THREE)
    assert spatial.settings["axial_displacement_mean_m"] == 0.0
    for signal in ("x_m", "y_m", "vx_m_s", "vy_m_s", "ax_m_s2", "ay_m_s2"):
        reference = getattr(planar, signal)
        assert np.max(np.abs(getattr(spatial, signal) - reference)) <= 5e-13 * np.max(np.abs(reference)), signal
    for signal in ("ax_m_s2", "ay_m_s2"):
        planar_lines, spatial_lines = (
            line_amplitudes(getattr(r, signal), case.simulation.sampling_rate_hz, case.outer_race_frequency_hz,
                            (1, 2, 3), case.simulation.transient_s).amplitudes for r in (planar, spatial))
        assert np.max(np.abs(100.0 * (spatial_lines / planar_lines - 1.0))) < 2e-11, signal


def test_the_2dof_model_refuses_an_axial_load():
    case = with_loads(builtin_case("single-defect"), 20.0)
    with pytest.raises(CaseError, match=r"operating\.axial_load_n: 20 is outside the allowed range \[0, 0\] of the "
                                        r"2-DOF lumped model .* use --degrees-of-freedom 3"):
        simulate(case)
    for wrong in (4, True, 2.0):
        with pytest.raises(CaseError, match=r"lumped\.degrees_of_freedom: .* is not one of \[2, 3\]"):
            LumpedSettings(degrees_of_freedom=wrong)


def test_healthy_bearing_settles_at_the_combined_equilibrium():
    """F_r = 100 N, F_a = 50 N, weight: the mean of x, y, z after the transient is ``cases.static``'s
    combined equilibrium (a different solver, Newton on the force balance). Measured: x 9e-9, y 7e-8
    (y is 3 % of x), z 2.3e-10 relative; the healthy ring's varying compliance ripples x by 1.9e-8 of it
    and the axial start-up decays as exp(-c t / 2m) (e^-30 by the transient's end)."""
    case = with_loads(builtin_case("healthy"), 50.0)
    response = simulate(case, THREE)
    rest = combined_equilibrium(case)
    after = response.t_s >= case.simulation.transient_s
    assert np.mean(response.x_m[after]) == pytest.approx(rest.x_m, rel=5e-8)
    assert np.mean(response.y_m[after]) == pytest.approx(rest.y_m, rel=3e-7)
    assert response.settings["axial_displacement_mean_m"] == pytest.approx(rest.z_m, rel=1e-9)


def test_an_axial_load_makes_a_notch_outside_the_radial_load_zone_visible():
    """A notch at 90 deg (3 o'clock) meets only unloaded balls under a radial load: its lines are the
    healthy bearing's (measured 7.5e-11 apart: the RK4 steps between its edges differ). 50 N axial loads
    every ball (the healthy lines drop to 4e-9 m/s² and below: the load is shared evenly) and the notch
    gives lines of 1.2e-4 to 1.9e-3 m/s² (measured), over 4e5 times the healthy ones."""
    single = builtin_case("single-defect")
    at_90 = single.with_defects((dataclasses.replace(single.defects[0], angle_rad=math.pi / 2),), name="notch-90")
    healthy = single.with_defects((), name="healthy-single")

    def lines(case, settings):
        response = simulate(case, settings)
        return line_amplitudes(response.ax_m_s2, case.simulation.sampling_rate_hz, case.outer_race_frequency_hz,
                               (1, 2, 3), case.simulation.transient_s).amplitudes

    radial_notch, radial_healthy = lines(at_90, LumpedSettings()), lines(healthy, LumpedSettings())
    assert np.max(np.abs(radial_notch - radial_healthy)) <= 1e-9 * np.max(radial_healthy)
    axial_notch, axial_healthy = lines(with_loads(at_90, 50.0), THREE), lines(with_loads(healthy, 50.0), THREE)
    assert np.max(axial_notch) > 1e5 * np.max(axial_healthy)


def _pure_axial(axial_load_n: float, clearance_m: float):
    """The healthy 6205 under an axial load alone (no radial load, no weight)."""
    case = with_loads(builtin_case("healthy"), axial_load_n, clearance_m)
    return dataclasses.replace(case, operating=dataclasses.replace(case.operating, radial_load_n=0.0, gravity_m_s2=0.0))


def test_the_contact_track_runs_at_r_o_sin_alpha_on_the_side_the_axial_load_pushes_to():
    """Pure axial load (50 N on P_d = 10 µm): every ball at one contact angle, solved here from the closed form
    F_a / (Z K A^1.5) = sin α (cos α_0 / cos α - 1)^1.5 (brentq, independent of ``cases.load_state``); the
    track of a defect at any azimuth is r_o sin α (the outer contact on the line of centres, r_o from the
    outer groove's curvature centre), on +z for F_a on +z. Measured agreement 1e-15 relative (the two roots'
    tolerances), held to 1e-9. Without an axial load the track is exactly 0, whatever the clearance."""
    from scipy.optimize import brentq

    from lumped.deviation import contact_track_z_m

    case = _pure_axial(50.0, 10e-6)
    g = case.geometry
    distance_m = g.curvature_centre_distance_m
    free = g.free_contact_angle_rad
    load_ratio = 50.0 / (g.ball_count * case.combined_constant_n_m15 * distance_m**1.5)
    alpha = brentq(lambda a: math.sin(a) * (math.cos(free) / math.cos(a) - 1.0) ** 1.5 - load_ratio, free + 1e-9, 1.2,
                   xtol=1e-15)
    expected_m = g.outer_groove_radius_m * math.sin(alpha)
    for azimuth_deg in (0.0, 90.0, 200.0):
        pit = Pit(angle_rad=math.radians(azimuth_deg), diameter_m=0.2e-3, depth_m=0.1e-3)
        assert contact_track_z_m(case, pit) == pytest.approx(expected_m, rel=1e-9)
    assert expected_m > 0.0
    radial = with_loads(builtin_case("single-defect"), 0.0, 10e-6)
    assert contact_track_z_m(radial, radial.defects[0]) == 0.0


def test_an_off_centre_pit_and_a_partial_notch_are_seen_where_the_track_crosses_them():
    """cwru-or007-6-axial (α 9.40 deg at the pit, track 0.6871 mm): a pit 0.05 mm off the track spans its
    chord there, sqrt(r² - 0.05²) (to 1e-12); a partial notch 0.4 mm across centred on the groove's centre
    plane lies outside the track (zero span, λ_max 0) and gives the healthy bearing's lines (measured:
    equal to 4e-16 m/s²; held 1e-9 of the notch-on-the-track lines), the same notch on the track spans its
    whole width and gives lines (measured f_o 3.3e-3 m/s², 5e3 x the healthy bearing's 6.4e-7, held 100 x).
    About 1 s."""
    from lumped.deviation import contact_track_z_m

    case = builtin_case("cwru-or007-6-axial")
    pit = case.defects[0]
    track_m = contact_track_z_m(case, pit)
    assert track_m == pytest.approx(0.6871e-3, abs=1e-7)  # r_o sin α at the pit: the closed form is tested above
    radius_m = case.geometry.outer_raceway_radius_m
    off = case.with_defects((dataclasses.replace(pit, axial_offset_m=track_m + 0.05e-3),), name="pit-off-track")
    chord_half_m = math.sqrt(pit.radius_m**2 - 0.05e-3**2)
    assert deviation_shapes(off)[0].half_span_rad == pytest.approx(math.asin(chord_half_m / radius_m), rel=1e-12)

    def notch(offset_m):
        return Notch(angle_rad=pit.angle_rad, width_m=0.2e-3, depth_m=0.1e-3, axial_width_m=0.4e-3,
                     axial_offset_m=offset_m)

    centred = case.with_defects((notch(0.0),), name="notch-centred")
    on_track = case.with_defects((notch(track_m),), name="notch-on-track")
    assert deviation_shapes(centred)[0].half_span_rad == 0.0 and deviation_shapes(centred)[0].max_deviation_m == 0.0
    assert deviation_shapes(on_track)[0].half_span_rad == pytest.approx(math.asin(0.1e-3 / radius_m), rel=1e-12)

    def lines(c):
        c = dataclasses.replace(c, simulation=dataclasses.replace(c.simulation, duration_s=0.3))
        response = simulate(c, THREE)
        return line_amplitudes(response.ax_m_s2, c.simulation.sampling_rate_hz, c.outer_race_frequency_hz, (1, 2, 3),
                               c.simulation.transient_s).amplitudes

    healthy, seen, missed = lines(case.with_defects((), name="healthy-axial")), lines(on_track), lines(centred)
    assert np.max(np.abs(missed - healthy)) <= 1e-9 * np.max(seen)
    assert seen[0] > 100.0 * healthy[0]
