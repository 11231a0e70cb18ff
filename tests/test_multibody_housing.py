"""mesh3d with a housing (issue 18): the outer ring on the pedestal, its resonators, the sensor channel
(``multibody.housing``). References: the code before the housing (pinned lines), the fixed ring (stiff
pedestal), statics (the pedestal carries the bearing's load), the closed-form receptance of
``cases.housing.Housing.sensor_accelerance`` and the undamped housing's energy. The step gate on the
sensor's envelope is in tests/test_housing_steps.py (it needs the envelope of ``comparisons``).
Runs in about 25 s (CI): three 0.14 s bearing runs, two at a time, and three housing-only runs."""

from __future__ import annotations

import dataclasses
import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
from scipy.signal import find_peaks

from cases import builtin_case
from cases.housing import CWRU_RESONATORS, Resonator, cwru_housing
from cases.lines import line_amplitudes
from cases.response import SENSOR
from multibody import MultibodySettings, simulate
from multibody.engine import exudyn as exu
from multibody.engine import items
from multibody.housing import MountedRing
from multibody.model import periodic_time_step_s
from multibody.solver import RECOVERY_STEPS

ORDERS = (1, 2, 3, 4, 5)
DURATION_S, TRANSIENT_S = 0.14, 0.035
STIFF_N_M = 1e12
# The 2-defect case's shaft lines f_o..5f_o (m/s², 0.14 s, 0.035 s transient, mesh3d defaults) computed by the
# code of commit 18af9ed, the last one before the housing (copied from its output, on purpose: this pins the
# fixed-ring model as it was; a deliberate change to the field or the contact law moves them and is re-pinned
# from the code before it). The current code reproduces every bit of the run (measured: all arrays identical).
BEFORE_THE_HOUSING = {
    "x": [0.004285292827700202, 0.05854636457661804, 0.011698437681217606, 0.25851852331996783, 0.0375077056628704],
    "y": [0.01596298331721872, 0.020166950130870456, 0.03758207262936335, 0.06060536191383563, 0.09879597846972432],
}


def short(housing=None):
    case = builtin_case("two-defects-20deg")
    return dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=DURATION_S,
                                                                   transient_s=TRANSIENT_S), housing=housing)


def _run(housing):
    return simulate(short(housing), MultibodySettings(outer="mesh3d"))


STIFF = dataclasses.replace(cwru_housing(), stiffness_x_n_m=STIFF_N_M, stiffness_y_n_m=STIFF_N_M)


@pytest.fixture(scope="module")
def runs():
    housings = {"fixed": None, "stiff": STIFF, "cwru": cwru_housing()}
    with ProcessPoolExecutor(max_workers=2) as pool:
        return dict(zip(housings, pool.map(_run, housings.values())))


def lines(signal, case):
    """Lines f_o..5f_o of a mesh3d signal (sampled every step: 1 / dt)."""
    rate_hz = 1.0 / periodic_time_step_s(case, MultibodySettings().target_time_step_s)
    return line_amplitudes(signal, rate_hz, case.outer_race_frequency_hz, ORDERS, case.simulation.transient_s).amplitudes


def test_without_a_housing_mesh3d_is_the_model_as_before(runs):
    case, fixed = short(), runs["fixed"]
    for direction in ("x", "y"):
        # measured: 0 (bit for bit); 1e-12 leaves room for another compiler's rounding
        np.testing.assert_allclose(lines(fixed.acceleration_m_s2(direction), case), BEFORE_THE_HOUSING[direction],
                                   rtol=1e-12, atol=0.0)
    assert fixed.channel_names == ("shaft",)
    assert "housing_integrator" not in fixed.settings


def test_a_stiff_pedestal_reproduces_the_fixed_ring_lines(runs):
    """A 1e12 N/m pedestal (62 kHz with 6.6 kg) carrying the three CWRU resonators: the shaft's lines f_o..5f_o
    move by at most 3.7e-5 along x and 1.1e-4 along y (measured: the pedestal's compliance in series with the
    balls'). The issue asks 0.5 %; held at 3e-4 (2.7 x the measured)."""
    case = short()
    for direction in ("x", "y"):
        np.testing.assert_allclose(lines(runs["stiff"].acceleration_m_s2(direction), case),
                                   lines(runs["fixed"].acceleration_m_s2(direction), case), rtol=3e-4)


def test_the_pedestal_carries_the_radial_load_and_the_sensor_channel_is_recorded(runs):
    """Statics, independent of the integrator: in steady state the balls pass the radial load F_r (+x) to the
    pedestal, so the shaft's mean x moves by F_r / k_x against the fixed ring (the resonators lie along x and
    add no static stiffness). Measured 6.6218 µm against 6.6225 µm (1.1e-4: the shaft's mean deflection
    relative to the ring changes a little with the dynamics); held at 5e-4. The sensor channel is the lumped
    model's (``cases.response.SENSOR`` at the housing's sensor angle) and sees the impacts (rms 8.5 m/s²
    measured, against 0.017 m/s² on the stiff pedestal, where the ring hardly moves)."""
    case, housing = short(), cwru_housing()
    fixed, housed = runs["fixed"], runs["cwru"]
    steady = fixed.t_s > TRANSIENT_S
    shift_x = np.mean(housed.x_m[steady]) - np.mean(fixed.x_m[steady])
    assert shift_x == pytest.approx(case.operating.radial_load_n / housing.stiffness_x_n_m, rel=5e-4)
    assert housed.channel_names == ("shaft", SENSOR)
    assert housed.channel_angles_deg[SENSOR] == pytest.approx(180.0)
    assert np.std(housed.channels[SENSOR][steady]) > 100.0 * np.std(runs["stiff"].channels[SENSOR][steady])


def housing_run(housing, duration_s, time_step_s, force_n, force_angle_rad, fail_at_s=None):
    """The housing alone in Exudyn through ``MountedRing`` (no balls), as in the model: the ring's massless node,
    generalized-alpha at the model's settings, the force ``force_n(t)`` (N) on the pedestal along
    ``force_angle_rad`` (a load on the ring's node, balanced with the housing's reaction like the balls'
    force; ``fail_at_s``: the first 40 evaluations at the step ending then add noise, so Newton fails there and
    the solver retries at half steps). Returns the housing's states (samples x 2n) at t = k h and the count of
    samples retried steps wrote between them."""
    container = exu.SystemContainer()
    mbs = container.AddSystem()
    ring = MountedRing(mbs, housing, 0)
    noise = {"left": 40 if fail_at_s is not None else 0, "random": np.random.default_rng(1)}

    def force(mbs_, t, item, q, q_t):
        forces = ring.forces(np.zeros(0), np.asarray(q))
        if noise["left"] > 0 and abs(t - fail_at_s) < 1e-9:
            noise["left"] -= 1
            forces += noise["random"].normal(size=2)
        return forces

    mbs.AddObject(items.ObjectGenericODE2(
        nodeNumbers=[ring.node], forceUserFunction=force,
        jacobianUserFunction=lambda mbs_, t, item, q, q_t, f, f_t: ring.jacobian(np.zeros((0, 0)), f)))
    direction = (math.cos(force_angle_rad), math.sin(force_angle_rad))
    for k in range(2):
        marker = mbs.AddMarker(items.MarkerNodeCoordinate(nodeNumber=ring.node, coordinate=k))
        mbs.AddLoad(items.LoadCoordinate(markerNumber=marker, load=0.0,
                                         loadUserFunction=lambda mbs_, t, load, k=k: direction[k] * force_n(t)))
    mbs.Assemble()
    ring.start(lambda: ring.forces(np.zeros(0), np.zeros(2)))
    ring.force_n = force_n(0.0) * np.array(direction)  # F_0: the load at t = 0 (the start sees no balls)

    def pre_step(mbs_, t):
        ring.begin_step(mbs_, t)
        return True

    mbs.SetPreStepUserFunction(pre_step)
    steps = round(duration_s / time_step_s)
    simulation = exu.SimulationSettings()
    integration = simulation.timeIntegration
    integration.numberOfSteps, integration.endTime, integration.verboseMode = steps, steps * time_step_s, 0
    integration.generalizedAlpha.spectralRadius = MultibodySettings().spectral_radius
    integration.generalizedAlpha.computeInitialAccelerations = False
    integration.newton.useModifiedNewton = True
    integration.adaptiveStep = True  # failed steps retried at half steps, Exudyn's stepping (multibody.solver: GridSteps)
    integration.adaptiveStepDecrease, integration.adaptiveStepIncrease = 0.5, 2.0
    integration.adaptiveStepRecoverySteps = RECOVERY_STEPS
    simulation.solution.file.write = False
    mbs.SolveDynamic(simulation, solverType=exu.DynamicSolverType.GeneralizedAlpha)
    ring.finish(mbs)
    states = ring.recorded(time_step_s, steps)
    assert states is not None
    return states, len(ring.records) - (steps + 1)


def gaussian_pulse(impulse_n_s, width_s, centre_s):
    """A force pulse of area ``impulse_n_s`` (N s), standard deviation ``width_s`` (s), and its transform's
    magnitude I exp(-(ω σ)² / 2) (N s)."""
    def force(t):
        return impulse_n_s / (width_s * math.sqrt(2 * math.pi)) * math.exp(-0.5 * ((t - centre_s) / width_s) ** 2)

    def transform(frequencies_hz):
        return impulse_n_s * np.exp(-0.5 * (2 * np.pi * frequencies_hz * width_s) ** 2)

    return force, transform


def highest_peaks(frequencies_hz, magnitude, count):
    """(frequencies, levels) of the ``count`` highest local maxima of ``magnitude``, in frequency order."""
    maxima, _ = find_peaks(magnitude)
    highest = np.sort(maxima[np.argsort(magnitude[maxima])[-count:]])
    return frequencies_hz[highest], magnitude[highest]


@pytest.mark.parametrize("oblique", [False, True])
def test_impulse_response_matches_the_closed_form_receptance(oblique):
    """The CWRU housing (pedestal 235 Hz, resonators 2.76 / 3.19 / 3.94 kHz along the sensor at 180 deg; oblique:
    the resonators turned to 150 / 180 / 220 deg and the force at 45 deg, so both pedestal directions and the
    sensor's cosines enter) hit on the pedestal by a Gaussian pulse (σ = 2e-5 s, the model's step) at the
    model's step, the sensor's velocity for 0.15 s (every mode decayed below e^-10) Fourier transformed
    (zero-padded to 0.1 Hz), against ``Housing.sensor_accelerance`` / iω times the pulse's transform.
    Measured: peak frequencies within 3.0e-5 (a bin), levels within 1.05e-3 (the hold's error at 4 kHz, as
    in the sine test below); the issue asks 1 % and 5 %, held at 1e-3 (the bin is 4.3e-4 of the pedestal's
    peak) and 3e-3 (3 x)."""
    housing = cwru_housing()
    angle = 0.0
    if oblique:
        turned = (math.radians(-30.0), 0.0, math.radians(40.0))
        housing = dataclasses.replace(housing, resonators=tuple(
            dataclasses.replace(r, angle_rad=r.angle_rad + turn) for r, turn in zip(housing.resonators, turned)))
        angle = math.radians(45.0)
    step, width = 2e-5, 2e-5
    force, transform = gaussian_pulse(1e-3, width, 8 * width)
    states, _ = housing_run(housing, 0.15, step, force, angle)
    n = housing.coordinate_count
    velocity = states[:, n:] @ housing.sensor_row()
    padded = 2**19
    spectrum = np.abs(np.fft.rfft(velocity, padded)) * step
    frequencies = np.fft.rfftfreq(padded, step)
    near = (frequencies > 100.0) & (frequencies < 6000.0)
    frequencies, spectrum = frequencies[near], spectrum[near]
    closed = np.abs(housing.sensor_accelerance(frequencies, angle) / (2j * np.pi * frequencies)) * transform(frequencies)
    run_f, run_level = highest_peaks(frequencies, spectrum, 4)  # the pedestal and the three resonators
    closed_f, closed_level = highest_peaks(frequencies, closed, 4)
    np.testing.assert_allclose(run_f, closed_f, rtol=1e-3)
    np.testing.assert_allclose(run_level, closed_level, rtol=3e-3)
    assert closed_f[0] < 300.0 < 2500.0 < closed_f[1]  # the pedestal's peak, then the resonators'


@pytest.mark.parametrize("frequency_hz", [*(f for f, _ in CWRU_RESONATORS), 5000.0])
def test_a_force_at_a_resonance_reaches_the_sensor_as_the_closed_form_says(frequency_hz):
    """The step's accuracy where the envelope band is: a 1 N force at each CWRU resonator's frequency (and at 5
    kHz) on the pedestal at the model's step 2e-5 s, the sensor's steady amplitude (least squares over the last
    0.03 s of 0.06 s) against |accelerance| / ω. The parabola through three force values (the hold) is low by
    2.4e-4 / 4.3e-4 / 9.8e-4 at the three and 2.4e-3 at 5 kHz (measured; a line through two would be low by
    sinc²(f h): 2.1 % at 3.94 kHz). Held at 3 x the measured at 3.94 kHz (3e-3) and 6e-3 at 5 kHz."""
    housing, step = cwru_housing(), 2e-5
    states, _ = housing_run(housing, 0.06, step, lambda t: math.sin(2 * math.pi * frequency_hz * t), 0.0)
    n = housing.coordinate_count
    velocity = states[:, n:] @ housing.sensor_row()
    t = np.arange(len(velocity)) * step
    steady = t > 0.03
    basis = np.column_stack([np.sin(2 * np.pi * frequency_hz * t[steady]), np.cos(2 * np.pi * frequency_hz * t[steady])])
    amplitude = np.hypot(*np.linalg.lstsq(basis, velocity[steady], rcond=None)[0])
    closed = abs(housing.sensor_accelerance(np.array([frequency_hz]), 0.0)[0]) / (2 * np.pi * frequency_hz)
    assert amplitude == pytest.approx(closed, rel=6e-3 if frequency_hz > 4500.0 else 3e-3)


def test_without_damping_the_housing_conserves_its_energy():
    """Pedestal and resonators undamped (the three CWRU resonators and one at 30 deg), hit once by a Gaussian
    pulse, then free for 0.1 s (5000 steps of 2e-5 s through the Exudyn coupling): the energy ½ q̇ᵀMq̇ + ½ qᵀKq after the pulse
    changes by at most 1e-6 (the issue's gate; measured 1.7e-12, 5.4e-14 before the last sample: the free
    housing advances by e^{Ah}, whose modes turn by |e^{iωh}| = 1 to rounding, the massless ring's balance
    passes exactly no force after the pulse, and 2e-17 N on the last step, which the solver ends at its own
    end time). Held at 5e-12 (3 x the measured)."""
    base = cwru_housing()
    undamped = dataclasses.replace(base, damping_x_n_s_m=0.0, damping_y_n_s_m=0.0,
                                   resonators=(*(dataclasses.replace(r, damping_ratio=0.0) for r in base.resonators),
                                               Resonator(3_300.0, 0.0, 0.2, math.radians(30.0))))
    step, width = 2e-5, 2e-5
    force, _ = gaussian_pulse(1e-3, width, 8 * width)
    states, _ = housing_run(undamped, 0.1, step, force, math.radians(20.0))
    n = undamped.coordinate_count
    mass, _, stiffness = undamped.matrices()
    q, velocity = states[20:, :n], states[20:, n:]  # after the pulse (below 1e-17 of its peak from 20 h on)
    energy = 0.5 * np.einsum("ti,ij,tj->t", velocity, mass, velocity) + 0.5 * np.einsum("ti,ij,tj->t", q, stiffness, q)
    assert np.max(np.abs(energy / energy[0] - 1.0)) < 5e-12
    assert np.ptp(q[:, 0]) > 1e-8  # it did move


def test_a_retried_step_keeps_the_housing_on_its_course():
    """A step Newton fails on (noise on the ring's balance for its first 40 evaluations at t = 0.01 s) is
    retried at half steps (8 samples between the grid points) from the same start: ``MountedRing.begin_step``
    must drop the failed attempt and hold the parabola over unequal steps. A 1 N force at 3.94 kHz, 0.03 s at
    2e-5 s, against the same run at 2.5e-6 s: before the retry the runs with and without it are identical,
    after it the sensor's velocity is within 5.1e-3 of its peak of the fine run (measured; 4.7e-3 without the
    retry: the step changes add a little); held at 6e-3 (1.2 x). A failed attempt kept would put the noise into
    the housing."""
    housing, step = cwru_housing(), 2e-5

    def force(t):
        return math.sin(2 * math.pi * CWRU_RESONATORS[2][0] * t)

    def sensor(states, every=1):
        return (states[:, housing.coordinate_count:] @ housing.sensor_row())[::every]

    plain, plain_retried = housing_run(housing, 0.03, step, force, 0.0)
    retried, retried_samples = housing_run(housing, 0.03, step, force, 0.0, fail_at_s=0.01)
    fine = sensor(housing_run(housing, 0.03, step / 8, force, 0.0)[0], 8)
    assert plain_retried == 0 and retried_samples > 0
    before = int(round(0.0099 / step))
    np.testing.assert_array_equal(sensor(retried)[:before], sensor(plain)[:before])
    assert np.max(np.abs(sensor(retried) - fine)) < 6e-3 * np.max(np.abs(fine))
