"""Where the contact runs across the groove under the identified CWRU load state, and what mesh3d then sees.

The lumped 3-DOF model applies every defect on the ball path z = 0 whatever the contact angle; in
mesh3d the contact moves across the groove with it. On ``cwru-or007-6-axial`` (α ≈ 9.4 deg) the
centred 0.1778 mm pit lies outside the Hertz contact of every ball (geometry, CI, instant) and
mesh3d's lines are the healthy bearing's (three 0.3 s runs, 10-20 s each with their height fields).
"""

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.hertz import outer_contact_curvature
from cases.hertz_contact import hertz_contact
from cases.lines import line_amplitudes

CASE = "cwru-or007-6-axial"


def contact_span_m(case, load_n: float, angle_rad: float) -> tuple[float, float]:
    """The outer contact's extent across the groove (m, from the groove's centre plane): the Hertz
    semi-major axis a laid along the groove's arc of radius r_g about the contact angle α."""
    geometry = case.geometry
    at_angle = dataclasses.replace(geometry, contact_angle_rad=angle_rad, diametral_clearance_m=0.0)
    a_m = hertz_contact(outer_contact_curvature(at_angle), geometry.elastic_modulus_pa, geometry.poisson_ratio,
                        load_n).semi_major_m
    radius = geometry.outer_groove_radius_m
    return radius * math.sin(angle_rad - a_m / radius), radius * math.sin(angle_rad + a_m / radius)


def test_the_centred_pit_lies_outside_every_contact_under_the_identified_load_state():
    """Measured: contact centres 0.687-0.690 mm across, near edges 0.372-0.535 mm, the pit's edge at
    0.0889 mm: gaps 0.283-0.446 mm. Held: every gap above 0.25 mm, and above 0.1 mm at 3 x the
    largest ball load (0.143 mm measured; the largest dynamic load in mesh3d is 1.47 x static)."""
    case = builtin_case(CASE)
    state = case.load_state
    pit_edge_m = max(case.defects[0].axial_extent_m)
    assert pit_edge_m == pytest.approx(0.5 * 0.1778e-3, rel=1e-9)
    gaps = [contact_span_m(case, float(load), float(angle))[0] - pit_edge_m
            for load, angle in zip(state.ball_load_n, state.contact_angle_rad) if load > 0.0]
    assert len(gaps) == case.geometry.ball_count  # the axial load loads every ball
    assert min(gaps) > 0.25e-3, gaps
    largest = int(np.argmax(state.ball_load_n))
    near_edge_m, _ = contact_span_m(case, 3.0 * float(state.ball_load_n[largest]), float(state.contact_angle_rad[largest]))
    assert near_edge_m - pit_edge_m > 0.1e-3


def test_mesh3d_sees_no_centred_pit_under_the_identified_load_state():
    """0.3 s runs (0.1 s transient): the pit case's f_o..3f_o acceleration lines along x equal the healthy
    bearing's within 3e-6 m/s² (measured: 6.50e-6 / 7.2e-7 / 2.57e-6 against 6.37e-6 / 4.4e-7 / 1.56e-6),
    while the radial-only case's f_o line is 2.91e-3 m/s² (450 x larger)."""
    from multibody import MultibodySettings, simulate

    def lines(case):
        case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.3))
        response = simulate(case, MultibodySettings(outer="mesh3d", cage="kinematic"))
        return line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz, (1, 2, 3),
                               case.simulation.transient_s).amplitudes

    pitted = builtin_case(CASE)
    healthy = dataclasses.replace(pitted, name=f"{CASE}-healthy", defects=())
    pit_lines, healthy_lines = lines(pitted), lines(healthy)
    assert np.all(np.abs(pit_lines - healthy_lines) < 3e-6), (pit_lines, healthy_lines)
    assert lines(builtin_case("cwru-or007-6"))[0] > 100.0 * pit_lines[0]
