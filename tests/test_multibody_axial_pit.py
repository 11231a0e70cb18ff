"""Where the contact runs across the groove under the identified CWRU load state, and what both fidelities see.

Both fidelities meet a defect where the outer contact runs: mesh3d's contact moves across the groove with
the contact angle, the lumped 3-DOF model's track is r_o sin α (``lumped.deviation.contact_track_z_m``). On
``cwru-or007-6-axial`` (α ≈ 9.4 deg) a centred 0.1778 mm pit lies outside the Hertz contact of every ball
(geometry, CI, instant) and neither fidelity gives a line; the built-in pit, on the loaded track
(``cases.builtin.CwruIdentifiedState``), gives one in both, and mesh3d's f_o line sits at the loaded contact
angle's f_o. CI: three mesh3d runs of 0.17 s (0.05 s transient: the runs start from the load state and the
shaft's decay time 2 m / c is 3.3 ms; 4-7 s each once their height fields are cached, measured 16 s in all, 100 s
on a loaded machine with the fields built) and three lumped ones.
"""

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.hertz import outer_contact_curvature
from cases.hertz_contact import hertz_contact
from cases.kinematics import outer_race_frequency_hz
from cases.lines import line_amplitudes

CASE = "cwru-or007-6-axial"
SHORT_S = 0.17
TRANSIENT_S = 0.05
ORDERS = (1, 2, 3)


def contact_span_m(case, load_n: float, angle_rad: float) -> tuple[float, float]:
    """The outer contact's extent across the groove (m, from the groove's centre plane): the Hertz
    semi-major axis a laid along the groove's arc of radius r_g about the contact angle α."""
    geometry = case.geometry
    at_angle = dataclasses.replace(geometry, contact_angle_rad=angle_rad, diametral_clearance_m=0.0)
    a_m = hertz_contact(outer_contact_curvature(at_angle), geometry.elastic_modulus_pa, geometry.poisson_ratio,
                        load_n).semi_major_m
    radius = geometry.outer_groove_radius_m
    return radius * math.sin(angle_rad - a_m / radius), radius * math.sin(angle_rad + a_m / radius)


def centred(case):
    """The case with its pit moved to the groove's centre plane (the data set's pit position if it were centred)."""
    return case.with_defects((dataclasses.replace(case.defects[0], axial_offset_m=0.0),), name=f"{case.name}-centred")


def test_a_centred_pit_lies_outside_every_contact_and_the_built_in_pit_under_every_one():
    """Measured: contact centres 0.687-0.690 mm across, near edges 0.372-0.535 mm, a centred pit's edge at
    0.0889 mm: gaps 0.283-0.446 mm. Held: every gap above 0.25 mm, and above 0.1 mm at 3 x the largest
    ball load (0.143 mm measured; the largest dynamic load in mesh3d is 1.47 x static). The built-in pit
    (z_p 0.6878 mm, radius 0.0889 mm) holds every ball's contact centre (0.0008-0.0020 mm from its own)."""
    case = builtin_case(CASE)
    state = case.load_state
    pit = case.defects[0]
    assert centred(case).defects[0].axial_extent_m[1] == pytest.approx(0.5 * 0.1778e-3, rel=1e-9)
    loaded = [(float(q), float(a)) for q, a in zip(state.ball_load_n, state.contact_angle_rad) if q > 0.0]
    assert len(loaded) == case.geometry.ball_count  # the axial load loads every ball
    gaps = [contact_span_m(case, q, a)[0] - pit.radius_m for q, a in loaded]
    assert min(gaps) > 0.25e-3, gaps
    largest = int(np.argmax(state.ball_load_n))
    near_edge_m, _ = contact_span_m(case, 3.0 * float(state.ball_load_n[largest]), float(state.contact_angle_rad[largest]))
    assert near_edge_m - pit.radius_m > 0.1e-3
    centres = [case.geometry.outer_groove_radius_m * math.sin(a) for _, a in loaded]
    assert all(abs(z - pit.axial_offset_m) < 0.05 * pit.radius_m for z in centres), centres


@pytest.fixture(scope="module")
def runs():
    """x-acceleration lines f_o..3f_o of both fidelities (mesh3d, lumped 3-DOF) on the built-in pit, the centred
    pit and the healthy bearing (SHORT_S, TRANSIENT_S); and every response."""
    from lumped import LumpedSettings
    from lumped import simulate as lumped_simulate
    from multibody import MultibodySettings
    from multibody import simulate as multibody_simulate

    models = {"mesh3d": lambda c: multibody_simulate(c, MultibodySettings(outer="mesh3d", cage="kinematic")),
              "lumped-3": lambda c: lumped_simulate(c, LumpedSettings(degrees_of_freedom=3))}
    on_track = builtin_case(CASE)
    on_track = dataclasses.replace(on_track, simulation=dataclasses.replace(on_track.simulation, duration_s=SHORT_S,
                                                                            transient_s=TRANSIENT_S))
    cases = {"on track": on_track, "centred": centred(on_track),
             "healthy": on_track.with_defects((), name=f"{CASE}-healthy")}
    lines, responses = {}, {}
    for model, run in models.items():
        for key, case in cases.items():
            response = run(case)
            responses[model, key] = response
            lines[model, key] = line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz,
                                                ORDERS, case.simulation.transient_s).amplitudes
    return on_track, lines, responses


@pytest.mark.parametrize("model", ["mesh3d", "lumped-3"])
def test_both_fidelities_agree_on_line_or_no_line_for_a_centred_pit_and_one_on_the_track(runs, model):
    """x-acceleration lines f_o, 2f_o, 3f_o (m/s²). A centred pit gives the healthy bearing's lines: mesh3d
    within 3e-6 (measured 6.72e-6 / 3.9e-7 / 3.31e-6 against 6.58e-6 / 5.2e-7 / 2.03e-6: 1.3e-6 apart, the
    contact cells' rounding, 2.3 x margin), lumped within 1e-9 of its pit lines (the
    RK4 steps differ at the zero-span edges; measured 1e-15). The pit on the track: lines over 100 x the healthy ones in
    both (largest line measured mesh3d 5.58e-3 against 6.58e-6, 850 x; lumped 1.65e-2 against 6.4e-7,
    2.6e4 x). The f_o line alone is the weakest (mesh3d 6.7e-4, 100 x): the pit at 6 o'clock rings at 3 f_o."""
    _, lines, _ = runs
    healthy, missed, seen = (lines[model, key] for key in ("healthy", "centred", "on track"))
    tolerance = 3e-6 if model == "mesh3d" else 1e-9 * np.max(seen)
    assert np.all(np.abs(missed - healthy) < tolerance), (missed, healthy)
    assert np.max(seen) > 100.0 * np.max(healthy), (seen, healthy)


def test_mesh3d_puts_the_f_o_line_at_the_loaded_contact_angles_f_o(runs):
    """The f_o whose lines n f (n = 1..10, x acceleration of the pit on the track) carry the most power, on a
    grid of 0.005 % over ± 1 % of the case's f_o: within 0.05 % (the issue's gate) of the case's f_o at the
    loaded contact angle (9.41 deg, 107.67 Hz at 1796 rpm), while the f_o at α = 0 lies 0.34 % below it
    (held > 0.25 %), so the gate tells the two apart. Measured: -0.005 % (one grid step; 0.000 % on 0.3 s runs):
    the kinematic cage turns at eq. 3 at that α, so the steady state is periodic at that f_o."""
    case, _, responses = runs
    response = responses["mesh3d", "on track"]
    nominal_hz = case.outer_race_frequency_hz
    grid_hz = nominal_hz * (1.0 + np.linspace(-0.01, 0.01, 401))
    power = [np.sum(line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, f, range(1, 11),
                                    TRANSIENT_S).amplitudes ** 2) for f in grid_hz]
    found_hz = float(grid_hz[int(np.argmax(power))])
    assert abs(found_hz / nominal_hz - 1.0) <= 5e-4, (found_hz, nominal_hz)
    unloaded_hz = outer_race_frequency_hz(case.geometry, case.operating.shaft_speed_hz, 0.0)
    assert 1.0 - unloaded_hz / nominal_hz > 2.5e-3
