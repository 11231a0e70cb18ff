"""lumped with a housing (issue 18): the paper's model without one, the stiff limit, the housing's frequency
response against its closed form, its energy without damping, the step. Runs in about 6 s (CI)."""

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.housing import Resonator, sawalhi_randall_housing
from cases.lines import line_amplitudes
from cases.response import SENSOR
from lumped import LumpedSettings, simulate
from lumped.housing import housing_modes
from lumped.kernel import DEFECT_COLUMNS, integrate, workspace
from lumped.simulate import kernel_parameters

ORDERS = (1, 2, 3, 4, 5)
# Lines of the two validation cases (0.25 s, 2-DOF and 3-DOF, x and y) computed by the code of commit
# 1cd89d0, the last one before the housing existed (copied from its output, on purpose: this pins the
# paper's model as it was). The current code reproduces every digit (measured: identical to the last bit).
BEFORE_THE_HOUSING = {
    ("two-defects-20deg", 2, "x"): [0.0036541168690216136, 0.035852228909394816, 0.003930323249544219,
                                    0.15314046083056457, 0.013774026468571928],
    ("two-defects-20deg", 2, "y"): [0.016362923754512888, 0.014548653338253462, 0.026888085475002602,
                                    0.039041957240545024, 0.05993523266252339],
    ("two-defects-20deg", 3, "x"): [0.003654116869021581, 0.03585222890939436, 0.003930323249544808,
                                    0.15314046083056412, 0.013774026468576188],
    ("three-defects-13.33deg", 2, "x"): [0.003881722236941112, 0.0032424724846750698, 0.1183566654156333,
                                         0.013588322290476424, 0.02042904823617233],
    ("three-defects-13.33deg", 2, "y"): [0.01498824704703318, 0.011544894514313479, 0.023188116167639213,
                                         0.046281454019636285, 0.07560129708538704],
}


def short(name: str, duration_s: float = 0.25, **changes):
    case = builtin_case(name)
    return dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=duration_s), **changes)


def lines(signal, case):
    return line_amplitudes(signal, case.simulation.sampling_rate_hz, case.outer_race_frequency_hz, ORDERS,
                           case.simulation.transient_s).amplitudes


@pytest.mark.parametrize("name, dof, direction", sorted(BEFORE_THE_HOUSING))
def test_without_a_housing_the_model_is_the_paper_model_as_before(name, dof, direction):
    case = short(name)
    response = simulate(case, LumpedSettings(degrees_of_freedom=dof))
    # the issue asks 1e-12; measured: 0 (bit for bit); 1e-12 leaves room for another compiler's rounding
    np.testing.assert_allclose(lines(response.acceleration_m_s2(direction), case),
                               BEFORE_THE_HOUSING[(name, dof, direction)], rtol=1e-12, atol=0.0)
    assert response.channel_names == ("shaft",)
    assert "housing" not in case.describe()  # today's cache keys are unchanged


def test_a_stiff_pedestal_reproduces_the_fixed_ring_lines():
    """Pedestal at 1e12 N/m (62 kHz with 6.6 kg) with the 15 kHz resonator on it: the shaft's lines f_o..5f_o of
    the 2-defect case move by at most 3.0e-5 along x and 1.6e-4 along y (measured; 1.6e-3 at 1e11 N/m and 1.5e-5
    at 1e13: the pedestal's compliance in series with the balls', shrinking as 1/k). The issue asks 0.5 %; held
    at 5e-4 (3 x the measured)."""
    case = short("two-defects-20deg")
    stiff = dataclasses.replace(sawalhi_randall_housing(), stiffness_x_n_m=1e12, stiffness_y_n_m=1e12)
    fixed = simulate(case)
    housed = simulate(dataclasses.replace(case, housing=stiff))
    for direction in ("x", "y"):
        reference = lines(fixed.acceleration_m_s2(direction), case)
        np.testing.assert_allclose(lines(housed.acceleration_m_s2(direction), case), reference, rtol=5e-4)
    assert housed.channel_names == ("shaft", SENSOR)


def free_housing_run(housing, initial_state, duration_s, rate_hz, forms):
    """The kernel with the housing alone: no load, no gravity and 0.1 mm clearance keep every ball off
    (the pedestal moves < 1 µm), so only the housing moves, from ``initial_state``; returns the forms."""
    case = builtin_case("healthy")
    params = kernel_parameters(case, LumpedSettings())._replace(radial_load_n=0.0, gravity_m_s2=0.0,
                                                                radial_clearance_m=1e-4)
    times = np.arange(int(round(duration_s * rate_hz)) + 1) / rate_hz
    modes = housing_modes(housing, len(times), initial_state, forms)
    states = np.zeros((4, len(times)))
    written = integrate(times, np.empty(0), 1.0 / rate_hz, params, np.zeros((0, DEFECT_COLUMNS)), workspace(9),
                        np.zeros(4), 1.0, states, np.zeros((0, 9)), np.zeros((0, 9)), modes)
    assert written == len(times)
    assert np.all(states == 0.0)  # the shaft never moved: no ball touched
    return times, modes.observed


def two_mass_mobility(frequencies_hz, mass, k1, c1, resonator):
    """Closed form: pedestal M on k1, c1 in x, resonator m on k2, c2 on it along x, force F on the pedestal:
    (k1 + k2 - ω²M + iω(c1 + c2)) P - (k2 + iωc2) S = F, -(k2 + iωc2) P + (k2 - ω²m + iωc2) S = 0, so
    S / F = (k2 + iωc2) / D; the sensor on the resonator moves with iω S."""
    omega = 2 * np.pi * frequencies_hz
    coupling = resonator.stiffness_n_m + 1j * omega * resonator.damping_n_s_m
    determinant = ((k1 + coupling - omega**2 * mass + 1j * omega * c1)
                   * (coupling - omega**2 * resonator.mass_kg) - coupling**2)
    return 1j * omega * coupling / determinant


def peaks(frequencies_hz, magnitude, bands):
    """(frequency, level) of the largest value in each band."""
    found = []
    for low, high in bands:
        inside = np.flatnonzero((frequencies_hz > low) & (frequencies_hz < high))
        best = inside[np.argmax(magnitude[inside])]
        found.append((frequencies_hz[best], magnitude[best]))
    return found


@pytest.mark.parametrize("oblique", [False, True])
def test_impulse_response_matches_the_closed_form_receptance(oblique):
    """An impulse I on the pedestal along x (initial velocity I / M), the sensor's velocity sampled at 200 kHz
    for 0.15 s (every mode decayed below e^-20) and Fourier transformed (zero-padded to 0.1 Hz), against the
    closed form: the 2-mass formula above (resonator and sensor along x), and for a resonator at 30 deg with the
    sensor at 180 deg ``Housing.sensor_accelerance`` / iω (which equals the 2-mass formula to 2e-15 in the first
    configuration). Measured: peak frequencies within 4.5e-5, levels within 2.5e-4 (the sampled transform's
    aliasing: 1.2e-5 and 6.0e-5 at 400 kHz); the issue asks 1 % and 5 %, held at 1.5e-4 and 1e-3."""
    base = sawalhi_randall_housing()
    angle = math.radians(30.0) if oblique else 0.0
    resonator = dataclasses.replace(base.resonators[0], angle_rad=angle)
    housing = dataclasses.replace(base, resonators=(resonator,), sensor_angle_rad=math.pi if oblique else 0.0)
    impulse_n_s = 1e-3
    n = housing.coordinate_count
    start = np.zeros(2 * n)
    start[n] = impulse_n_s / housing.pedestal_mass_kg
    forms = np.zeros((1, 2 * n))
    forms[0, n:] = housing.sensor_row()
    rate = 200_000.0
    _, observed = free_housing_run(housing, start, 0.15, rate, forms)
    padded = 2**21
    velocity = observed[0].copy()
    velocity[0] *= 0.5  # the trapezoidal rule: the oblique sensor sees the pedestal's velocity jump at t = 0
    spectrum = np.abs(np.fft.rfft(velocity, padded)) / rate / impulse_n_s  # (m/s) / (N s) = (m/s)/N per Hz
    frequencies = np.fft.rfftfreq(padded, 1 / rate)
    bands = [(100.0, 1000.0), (10_000.0, 30_000.0)]
    near = np.flatnonzero((frequencies > 100.0) & (frequencies < 1000.0) | (frequencies > 15_000.0) & (frequencies < 17_000.0))
    frequencies, spectrum = frequencies[near], spectrum[near]
    if oblique:
        closed = np.abs(housing.sensor_accelerance(frequencies, 0.0) / (2j * np.pi * frequencies))
    else:
        closed = np.abs(two_mass_mobility(frequencies, base.pedestal_mass_kg, base.stiffness_x_n_m,
                                          base.damping_x_n_s_m, resonator))
    for (f_run, level_run), (f_closed, level_closed) in zip(peaks(frequencies, spectrum, bands),
                                                             peaks(frequencies, closed, bands)):
        assert f_run == pytest.approx(f_closed, rel=1.5e-4)
        assert level_run == pytest.approx(level_closed, rel=1e-3)


def test_without_damping_the_housing_conserves_its_energy():
    """Pedestal and resonator undamped, started displaced and moving, 0.1 s (1e4 steps of 1e-5 s): the energy
    ½ q̇ᵀMq̇ + ½ qᵀKq changes by at most 1e-6 (the issue's gate; measured 1.9e-13: each mode turns by
    |e^{iωh}| = 1 to rounding). Held at 1e-12 (5 x the measured, rounding over 1e4 steps)."""
    base = sawalhi_randall_housing()
    undamped = dataclasses.replace(base, damping_x_n_s_m=0.0, damping_y_n_s_m=0.0,
                                   resonators=(dataclasses.replace(base.resonators[0], damping_ratio=0.0),
                                               Resonator(3_300.0, 0.0, 0.2, math.radians(60.0))))
    n = undamped.coordinate_count
    start = np.array([2e-7, -1e-7, 1e-7, 3e-8, 1e-4, 2e-4, -3e-4, 5e-4, 1e-4])[: 2 * n]
    mass, _, stiffness = undamped.matrices()
    _, observed = free_housing_run(undamped, start, 0.1, 1e5, np.eye(2 * n))
    q, velocity = observed[:n], observed[n:]
    energy = 0.5 * np.einsum("it,ij,jt->t", velocity, mass, velocity) + 0.5 * np.einsum("it,ij,jt->t", q, stiffness, q)
    assert np.max(np.abs(energy / energy[0] - 1.0)) < 1e-12
    assert np.ptp(q[0]) > 1e-7  # it did move


def test_step_halving_moves_the_sensor_lines_little():
    """The 2-defect case with the anchor housing (15 kHz resonator) at max_step 1e-5 and 5e-6 s: the
    sensor's lines f_o..5f_o move by at most 1.9e-6 (measured); held at 1e-5 (5 x). The envelope gate of
    the issue is in tests/test_housing_steps.py (it needs the envelope of ``comparisons``)."""
    case = short("two-defects-20deg", housing=sawalhi_randall_housing())
    coarse = simulate(case)
    fine = simulate(case, LumpedSettings(max_step_s=5e-6))
    np.testing.assert_allclose(lines(coarse.channels[SENSOR], case), lines(fine.channels[SENSOR], case), rtol=1e-5)


def test_the_pedestal_carries_the_shaft_load():
    """Statics, independent of the integrator: in steady state the balls pass the shaft's mean load (F_r along
    +x, the shaft's weight m g along -y) to the pedestal, so the shaft's mean position moves by F_r / k_x and
    -m g / k_y against the fixed ring (the housing's own weight is left out: it only shifts it). Measured
    6.6210 µm against 6.6225 µm (2.3e-4) and -0.21371 µm against -0.21439 µm (3.2e-3; the shaft's mean
    deflection relative to the ring changes a little with the dynamics); held at 1e-3 and 1e-2."""
    case = short("two-defects-20deg")
    housing = dataclasses.replace(sawalhi_randall_housing(), resonators=())
    fixed = simulate(case)
    housed = simulate(dataclasses.replace(case, housing=housing))
    steady = fixed.t_s > case.simulation.transient_s
    shift_x = np.mean(housed.x_m[steady]) - np.mean(fixed.x_m[steady])
    shift_y = np.mean(housed.y_m[steady]) - np.mean(fixed.y_m[steady])
    assert shift_x == pytest.approx(case.operating.radial_load_n / housing.stiffness_x_n_m, rel=1e-3)
    weight_n = case.operating.mass_kg * case.operating.gravity_m_s2
    assert shift_y == pytest.approx(-weight_n / housing.stiffness_y_n_m, rel=1e-2)
