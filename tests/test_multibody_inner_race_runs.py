"""mesh3d runs with an inner-race defect (issue 19): the new inner contact's healthy limit against today's
(Exudyn's sphere-torus contact), the pit met at the kinematic instants in the rotating frame, and (slow) the
envelope lines at m BPFI + k f_r, step and grid halving. CI part about 30 s on an idle machine (two
4.5-period runs, two 0.05 s runs, numba's compilation and the coarse fields)."""

import dataclasses
import math

import numpy as np
import pytest
from scipy.signal import butter, hilbert, sosfiltfilt

import multibody.assembly
import multibody.spatial
from cases import builtin_case
from cases.kinematics import line_family_hz
from meshes.heightfield import HeightFieldSettings, ring_height_field
from multibody import MultibodySettings, simulate
from multibody.inner_raceway import inner_contact_law
from multibody.solver import solve
from multibody.spatial import build_spatial_model

CASE = builtin_case("cwru-ir007")  # the 0.1778 mm pit at 0 deg of the inner ring at t = 0, ball 0 there too
COARSE = {"height_field_step_m": 1e-5}  # CI: 10 µm around keeps the fields' builds to seconds
SETTINGS = MultibodySettings(**COARSE)


def _ring_x_m(case, monkeypatch=None, field_case=None) -> tuple[np.ndarray, int]:
    """The ring's x (m) over 4.5 ball-pass periods and the steps per period; with ``monkeypatch`` the new inner
    contact carries the intact ring (its ray-cast field, of ``field_case``) instead of Exudyn's sphere-torus."""
    if monkeypatch is not None:
        field = ring_height_field(field_case, HeightFieldSettings(around_step_m=1e-5), part="inner")
        law = inner_contact_law(case, SETTINGS.inner_damping_n_s_m, field, SETTINGS.slice_spacing_m, SETTINGS.across_slice_m)
        for module in (multibody.assembly, multibody.spatial):
            monkeypatch.setattr(module, "has_inner_defects", lambda case_: True)
        monkeypatch.setattr(multibody.spatial, "inner_ring_law", lambda case_, settings_: law)
    model = build_spatial_model(case, SETTINGS)
    period_steps = round(1.0 / (case.outer_race_frequency_hz * model.time_step_s))
    solution = solve(model, duration_s=4.5 * period_steps * model.time_step_s)
    return solution.ring_position_m[:, 0], period_steps


def test_the_new_inner_contact_on_an_intact_ring_is_todays(monkeypatch):
    """The CWRU case without its pit, today's inner contact (Exudyn's ObjectContactSphereTorus, exact in the
    groove plane) against the new one reading the intact ring's ray-cast field (zero: the exact torus law).
    Rest deflection (ring x at the ends of periods 3 and 4) within 2e-6 (measured 4.4e-7 and 7.4e-7); after
    the start (periods 2-4.5) the ring's x within 5e-5 of its rest deflection (measured 1.3e-5); the f_o line
    of x over periods 2-4 within 2e-4 (measured 6.1e-5, 4.392 nm). During the first two periods the start
    transient differs by up to 2.8 % of the rest deflection: the two contacts damp the start's settling
    differently (the same d_c; the new one's grows over the first 10 nm of penetration, Exudyn's iterates on
    its contact state); its lines are not the bearing's."""
    healthy = dataclasses.replace(CASE, defects=(), name="intact")
    today, period_steps = _ring_x_m(healthy)
    new, _ = _ring_x_m(healthy, monkeypatch, healthy)
    ends = np.arange(3, 5) * period_steps
    np.testing.assert_allclose(new[ends], today[ends], rtol=2e-6)
    after = slice(2 * period_steps, None)
    assert np.max(np.abs(new[after] - today[after])) < 5e-5 * abs(today[ends[-1]])  # measured 1.3e-5
    whole = np.arange(2 * period_steps, 4 * period_steps)
    phase = np.exp(-2j * np.pi * np.arange(whole.size) / period_steps)
    lines = [abs(np.mean((x[whole] - x[whole].mean()) * phase)) for x in (today, new)]
    assert lines[1] == pytest.approx(lines[0], rel=2e-4)


@pytest.mark.parametrize(("axial_load_n", "dip"), [(0.0, 0.9), (50.0, 0.99)])
def test_each_ball_meets_the_pit_when_the_kinematics_says(axial_load_n, dip):
    """Ball j (at 2πj/Z at t = 0, the pit then under ball 0) meets the pit, turning with the shaft, at
    t_j = j / BPFI (kinematic cage, BPFI at the case's contact angle): its inner contact force is least there.
    The balls that meet it within 60 deg of the load's direction (balls 5 and 6 in 0.045 s) have their least
    force within 2 steps of t_j (measured: 0 steps radial, 1 and 0 under F_a = F_r = 50 N), and it is below
    ``dip`` of the mean of their forces 40 steps (0.8 ms, 1.4 mm of rolling) before and after: 0.9 radial
    (measured 0.851 and 0.837); 0.99 under the axial load (measured 0.965 and 0.972: the contacts sit
    r_gi sin α across the groove, the centred pit under their edge). 0.05 s each, coarse fields."""
    case = dataclasses.replace(CASE, operating=dataclasses.replace(CASE.operating, axial_load_n=axial_load_n))
    model = build_spatial_model(case, SETTINGS)
    solution = solve(model, duration_s=0.05)
    bpfi = line_family_hz("inner", case.geometry, case.operating.shaft_speed_hz,
                          contact_angle_rad=case.contact_angle_rad)[(1, 0)]
    balls = CASE.geometry.ball_count
    checked = 0
    for ball in range(1, balls):
        meet = ball / bpfi
        angle = math.remainder(2.0 * math.pi * ball / balls + CASE.cage_speed_rad_s * meet, 2.0 * math.pi)
        if abs(angle) > math.radians(60.0) or meet > 0.045:
            continue
        step = round(meet / model.time_step_s)
        window = slice(step - 40, step + 41)
        least = int(np.argmin(solution.ball_force_n[window, ball])) + step - 40
        assert abs(least - step) <= 2, (ball, least - step)
        around = 0.5 * (solution.ball_force_n[step - 40, ball] + solution.ball_force_n[step + 40, ball])
        assert solution.ball_force_n[least, ball] < dip * around
        checked += 1
    assert checked >= 2


def envelope_lines(case: "object", settings: MultibodySettings, family: dict) -> dict:
    """{key: (frequency (Hz), amplitude (m/s²))} of the 2-5 kHz envelope of the x acceleration after the transient
    at each line of ``family`` ({key: Hz}): Hann window, the largest magnitude of its Fourier sum on a 2 mHz grid
    within ±1 Hz of the line, refined by a parabola through the log magnitudes (shared with
    tests/test_multibody_ball_defect.py)."""
    response = simulate(case, settings)
    rate = 1.0 / response.settings["time_step_s"]
    band = butter(4, [2000.0, 5000.0], btype="band", fs=rate, output="sos")
    envelope = np.abs(hilbert(sosfiltfilt(band, response.ax_m_s2)))[response.t_s >= case.simulation.transient_s]
    window = np.hanning(envelope.size)
    envelope = (envelope - envelope.mean()) * window
    times = np.arange(envelope.size) / rate
    found = {}
    for key, line_hz in family.items():
        grid = line_hz + np.linspace(-1.0, 1.0, 1001)
        magnitude = np.abs(np.exp(-2j * np.pi * np.outer(grid, times)) @ envelope)
        top = int(np.clip(np.argmax(magnitude), 1, grid.size - 2))
        low, mid, high = np.log(magnitude[top - 1:top + 2])
        found[key] = (grid[top] + 0.5 * (low - high) / (low - 2 * mid + high) * (grid[1] - grid[0]),
                      2.0 * magnitude[top] / window.sum())  # the line's amplitude (m/s²), whatever the step
    return found


@pytest.mark.slow
def test_the_envelope_lines_sit_at_m_bpfi_plus_k_fr_and_hold_under_step_and_grid_halving():
    """The built-in cwru-ir007 (0.5 s, 0.4 s after the transient; default field): the envelope's lines at
    m BPFI + k f_r, m = 1..3, k = -2..2, within 5e-4 of ``cases.kinematics.line_family_hz`` (the issue's
    0.05 %; measured at most 3.2e-5). The carrier BPFI and its ±f_r, ±2 f_r sidebands, and the sidebands'
    ratios to it: halving the time step (1e-5 s) raises all five amplitudes alike by 3.3-3.7 % (held 8 %) and
    moves the ratios by < 0.3 % (held 1 %); the height field's grid twice as fine across (193 rows) with cells
    half as large (7.5 µm) and twice as fine around (1 µm; alone it moves the acceleration by 2e-7) lowers
    them by 0.9-1.0 % (held 3 %), the ratios again < 0.3 % (held 1 %). Three runs, 205 s in all on the
    loaded shared machine."""
    family = line_family_hz("inner", CASE.geometry, CASE.operating.shaft_speed_hz, (1, 2, 3), (-2, -1, 0, 1, 2),
                            CASE.contact_angle_rad)
    default = envelope_lines(CASE, MultibodySettings(), family)
    for key, line_hz in family.items():
        assert default[key][0] == pytest.approx(line_hz, rel=5e-4), key
    carrier = default[(1, 0)][1]
    for variant, tolerance in ((MultibodySettings(target_time_step_s=1e-5), 0.08),
                               (MultibodySettings(height_field_step_m=1e-6, height_field_across_points=193,
                                                  across_slice_m=7.5e-6), 0.03)):
        lines = envelope_lines(CASE, variant, family)
        for k in (-2, -1, 0, 1, 2):
            assert lines[(1, k)][1] == pytest.approx(default[(1, k)][1], rel=tolerance), (variant, k)
            ratio = lines[(1, k)][1] / lines[(1, 0)][1]
            assert ratio == pytest.approx(default[(1, k)][1] / carrier, rel=1e-2), (variant, k)
