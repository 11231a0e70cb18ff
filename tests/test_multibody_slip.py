"""Random slip in the multibody model (``multibody.slip``): the kinematic cage's pockets carry the
seeded offsets ε_j,n of ``cases.slip``, the same realisation the lumped model applies to θ_j.

References: the lumped model's own schedule (``lumped.simulate.ball_schedule``) for the slip sequence,
the periodic model for the jitter-0 runs (bit for bit), and Parseval (band power = line power
when slip only spreads a harmonic) as in tests/test_band_lines.py, with the lumped model's ratios
for the same case and seed beside the multibody ones.

CI runs are 0.105 s (sequence, bit identity, a CWRU pit, a Newton-limited run) and 0.3 s (band
power), two at a time (about 25 s wall on 2 idle cores; 200 s on the shared machine); the slow
tests repeat the band-power check over 1.1 s at 1 and 2 % and run the CWRU pits for 0.5 s.
"""

from __future__ import annotations

import dataclasses
import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from cases import CaseError, builtin_case
from cases.band_lines import band_amplitudes
from cases.lines import line_amplitudes
from lumped import simulate as lumped_simulate
from lumped.deviation import DEFAULT_LAW, deviation_shapes
from lumped.simulate import ball_schedule
from multibody import MultibodySettings, simulate
from multibody.model import build_planar_model
from multibody.slip import pocket_slip, slip_fingerprint
from multibody.solver import solve
from multibody.spatial import build_spatial_model

ARRAYS = ("t_s", "x_m", "y_m", "vx_m_s", "vy_m_s", "ax_m_s2", "ay_m_s2", "ball_force_n", "cage_speed_rad_s")
ORDERS = (1, 2, 3)


def slipped(name: str, jitter: float, seed: int = 0, duration_s: float = 0.105, transient_s: float = 0.01,
            correlation: float = 0.0):
    case = builtin_case(name)
    return dataclasses.replace(
        case, operating=dataclasses.replace(case.operating, slip_jitter=jitter, slip_correlation=correlation),
        simulation=dataclasses.replace(case.simulation, duration_s=duration_s, transient_s=transient_s, seed=seed))


def _simulate(job):
    case, settings = job
    return simulate(case, MultibodySettings(**settings))


def _newton_limited(job):
    """A run whose Newton iteration may take at most ``limit`` iterations per step (25 by default), so
    that the steps needing more fail and are retried (``multibody.solver``); in a pool worker, whose
    copy of the solver nothing else uses."""
    case, settings, limit = job
    from multibody import solver

    default = solver._simulation_settings

    def limited(model, steps):
        simulation = default(model, steps)
        simulation.timeIntegration.newton.maxIterations = limit
        return simulation

    solver._simulation_settings = limited
    return simulate(case, MultibodySettings(**settings))


def _ball_angles(job):
    """(t_s, every ball's angle from its nominal pocket θ_1 + 2π(j-1)/Z + ω_c t (rad)) of a run."""
    case, outer = job
    build = build_planar_model if outer == "planar" else build_spatial_model
    model = build(case, MultibodySettings(outer=outer))
    solution = solve(model)
    angles = np.arctan2(solution.ball_position_m[:, :, 1], solution.ball_position_m[:, :, 0])
    nominal = model.static.ball_angle_rad[None, :] + case.cage_speed_rad_s * solution.t_s[:, None]
    return solution.t_s, np.angle(np.exp(1j * (angles - nominal)))


SLIP = slipped("single-defect", 0.02, seed=3)
RESPONSES = {
    "mesh3d-0": (slipped("two-defects-20deg", 0.0), {}),
    "mesh3d-0-other-seed": (slipped("two-defects-20deg", 0.0, seed=7, correlation=0.5), {}),
    "mesh3d-tiny": (slipped("two-defects-20deg", 1e-300, seed=3), {}),
    "planar-0": (slipped("two-defects-20deg", 0.0), {"outer": "planar"}),
    "planar-tiny": (slipped("two-defects-20deg", 1e-300, seed=3), {"outer": "planar"}),
    "planar-slip": (SLIP, {"outer": "planar"}),
}
ANGLES = {"mesh3d": (SLIP, "mesh3d"), "planar": (SLIP, "planar")}
# cwru-or007-12 (pit at the unloaded top) with per-ball σ = 1 % of the spacing (slip_jitter √2 %), seed 1:
# before the retried step, Newton stagnated at t = 0.0604416 s (relative error 1.5e-4 after 25
# iterations, ball index 7 at 0.2 deg from the pit centre, no ramp running) at the default step
RETRY_CASE = slipped("cwru-or007-12", 0.01 * math.sqrt(2.0), seed=1)
RESPONSES["cwru-retry"] = (RETRY_CASE, {})
NEWTON_LIMIT = 9
"""Newton iterations allowed per step in the retry test: the planar single-defect run with slip needs
up to 10, so some steps fail (8 also works; at 7 the retries overlap, and since `multibody.solver.GridSteps` the run still ends
on the grid: 1285 samples retried, within 2.5 % of the unlimited run's peak-to-peak x and 4.7 % of its largest
acceleration)."""
BAND_DURATION_S, BAND_TRANSIENT_S = 0.3, 0.05
BAND = {"periodic": slipped("single-defect", 0.0, 0, BAND_DURATION_S, BAND_TRANSIENT_S),
        "slip": slipped("single-defect", 0.01, 1, BAND_DURATION_S, BAND_TRANSIENT_S)}


@pytest.fixture(scope="module")
def runs():
    with ProcessPoolExecutor(max_workers=2) as pool:
        responses = pool.map(_simulate, RESPONSES.values())
        angles = pool.map(_ball_angles, ANGLES.values())
        band = pool.map(_simulate, [(case, {}) for case in BAND.values()])
        limited = next(pool.map(_newton_limited, [(SLIP, {"outer": "planar"}, NEWTON_LIMIT)]))
        return dict(zip(RESPONSES, responses)), dict(zip(ANGLES, angles)), dict(zip(BAND, band)), limited


def test_without_jitter_the_seed_and_correlation_change_nothing(runs):
    responses = runs[0]
    for name in ARRAYS:
        assert np.array_equal(getattr(responses["mesh3d-0"], name), getattr(responses["mesh3d-0-other-seed"], name)), name
    assert pocket_slip(RESPONSES["mesh3d-0"][0], "kinematic") is None
    assert "slip_offsets_sha256" not in responses["mesh3d-0"].settings


@pytest.mark.parametrize("outer", ["mesh3d", "planar"])
def test_the_slip_machinery_with_offsets_below_round_off_is_bit_identical_to_the_periodic_model(runs, outer):
    """Jitter 1e-300: offsets of ~1e-301 rad, below the angles' round-off, so every pocket is built and
    moved (at each pass start) through the slip path to exactly the periodic angles: every array
    must equal the jitter-0 run bit for bit (any side effect of moving pockets would show here)."""
    responses = runs[0]
    assert "slip_offsets_sha256" in responses[f"{outer}-tiny"].settings  # the slip path ran
    for name in ARRAYS:
        assert np.array_equal(getattr(responses[f"{outer}-0"], name), getattr(responses[f"{outer}-tiny"], name)), name


def test_the_run_records_the_offsets_the_lumped_model_uses(runs):
    """The run's fingerprint of ε[n, j] is that of ``cases.slip`` for the case, and the lumped model's
    schedule puts every ball at 2π(j-1)/Z + ε[n, j] of the same array in each pass n."""
    response = runs[0]["planar-slip"]
    breakpoints, angles = ball_schedule(SLIP, deviation_shapes(SLIP, DEFAULT_LAW))
    slip = pocket_slip(SLIP, "kinematic")
    offsets = slip.offsets_rad
    assert response.settings["slip_offsets_sha256"] == slip_fingerprint(offsets)
    assert response.settings["slip_passes"] == len(offsets)
    # σ = 0.02 x 40 deg / √2 = 0.0099 rad; 3 x 9 draws: the rms of 27 draws scatters by 14 %, held to 3 x that
    assert response.settings["slip_offsets_rms_rad"] == pytest.approx(0.02 * 2.0 * math.pi / 9 / math.sqrt(2.0), rel=0.4)
    middles = 0.5 * (np.concatenate(([0.0], breakpoints)) + np.concatenate((breakpoints, [SLIP.simulation.duration_s])))
    for j in range(SLIP.geometry.ball_count):
        passes = np.searchsorted(slip.pass_starts_s[j], middles, side="right")
        np.testing.assert_allclose(angles[:, j] - 2.0 * math.pi * j / SLIP.geometry.ball_count, offsets[passes, j],
                                   rtol=0.0, atol=1e-15)
    assert response.settings["seed"] == 3 and response.settings["slip_jitter"] == 0.02


@pytest.mark.parametrize("outer", ["mesh3d", "planar"])
def test_the_balls_sit_at_the_lumped_models_slipped_angles(runs, outer):
    """The simulated ball centres, from their nominal pocket angle, equal the lumped model's
    ε_j,n outside the 10 deg ramps after each pass start (6e-10 rad: measured 1.27e-10 planar,
    1.19e-10 mesh3d, the joint held to the Newton tolerance; 4.7 x margin), and follow the ramp ε_j(t)
    of ``multibody.slip`` inside them."""
    t_s, measured = runs[1][outer]
    breakpoints, angles = ball_schedule(SLIP, deviation_shapes(SLIP, DEFAULT_LAW))
    lumped = angles[np.searchsorted(breakpoints, t_s, side="right")] - 2.0 * math.pi * np.arange(9) / 9
    slip = pocket_slip(SLIP, "kinematic")
    ramping = np.zeros(measured.shape, bool)
    for j, starts in enumerate(slip.pass_starts_s):
        for start in starts:
            ramping[(t_s >= start) & (t_s < start + slip.ramp_s), j] = True
    assert ramping.any() and (~ramping).any()
    assert np.max(np.abs(measured - lumped)[~ramping]) < 6e-10
    ramp = np.array([slip.offsets_at(t) for t in t_s])
    assert np.max(np.abs(measured - ramp)) < 6e-10
    assert np.max(np.abs(measured - lumped)[ramping]) > 1e-3  # the ramps are where the two differ


def test_the_free_cage_refuses_slip_naming_the_key():
    with pytest.raises(CaseError, match=r"^operating\.slip_jitter: 0\.01 needs cage 'kinematic'"):
        simulate(slipped("single-defect", 0.01), MultibodySettings(cage="free"))


def band_ratios(periodic, slip, case) -> np.ndarray:
    """(band power with slip) / (exact line power without) at f_o..3f_o along x."""
    f_o, transient = case.outer_race_frequency_hz, case.simulation.transient_s
    lines = line_amplitudes(periodic.ax_m_s2, periodic.sampling_rate_hz, f_o, ORDERS, transient).amplitudes
    bands = band_amplitudes(slip.ax_m_s2, slip.sampling_rate_hz, f_o, ORDERS, transient,
                            case.operating.slip_jitter).amplitudes
    return (bands / lines) ** 2


def lumped_band_ratios(periodic_case, slip_case) -> np.ndarray:
    return band_ratios(lumped_simulate(periodic_case), lumped_simulate(slip_case), slip_case)


def test_mesh3d_keeps_the_single_defects_band_power_under_slip(runs):
    """1 % slip over 0.3 s: mesh3d's band powers at f_o..3f_o stay within 5 % of its periodic line
    powers (the lumped gate) and within 3 % of the lumped model's ratios for the same seed (both
    see the same slip; lumped over six seeds: -0.1 to -2.5 %)."""
    band = runs[2]
    ratios = band_ratios(band["periodic"], band["slip"], BAND["slip"])
    np.testing.assert_allclose(ratios, 1.0, atol=0.05)
    np.testing.assert_allclose(ratios, lumped_band_ratios(BAND["periodic"], BAND["slip"]), atol=0.03)


def _long_band(jitter: float):
    return _simulate((slipped("single-defect", jitter, 1, 1.1, 0.1), {}))


@pytest.mark.slow
def test_mesh3d_band_power_over_a_longer_run_at_one_and_two_percent():
    """1.1 s (about 107 ball passes): 1 % within 5 % of the periodic line powers, 2 % within 12 %
    (the band's half-width 3 n f_o jitter holds less of a 2 %-spread harmonic: lumped over six
    seeds -1 to -11 % at 3 f_o); both within 3 % of the lumped model's ratios for the same seed."""
    with ProcessPoolExecutor(max_workers=2) as pool:
        periodic, one, two = pool.map(_long_band, (0.0, 0.01, 0.02))
    for response, jitter, tolerance in ((one, 0.01, 0.05), (two, 0.02, 0.12)):
        periodic_case, case = slipped("single-defect", 0.0, 0, 1.1, 0.1), slipped("single-defect", jitter, 1, 1.1, 0.1)
        ratios = band_ratios(periodic, response, case)
        np.testing.assert_allclose(ratios, 1.0, atol=tolerance)
        np.testing.assert_allclose(ratios, lumped_band_ratios(periodic_case, case), atol=0.03)


def test_a_step_newton_fails_on_is_retried_at_half_steps_and_the_run_keeps_its_grid(runs):
    """With at most NEWTON_LIMIT iterations per step, the steps needing more fail; each is retried at
    half steps (measured: 448 samples between grid points) and the run ends on the uniform grid
    t = k dt, within 0.34 % of the shaft's peak-to-peak x and 0.66 % of its largest acceleration of
    the unlimited run (the retried half steps are the more accurate ones; halving every step moves
    the lines by < 0.6 %): held to 1 % and 2 %."""
    limited, full = runs[3], runs[0]["planar-slip"]
    assert 400 <= limited.settings["retried_step_samples"] <= 500  # measured 448 (deterministic on one machine)
    assert full.settings["retried_step_samples"] == 0
    assert np.array_equal(limited.t_s, full.t_s)
    steady = full.t_s >= SLIP.simulation.transient_s
    assert np.max(np.abs(limited.x_m - full.x_m)) < 0.01 * np.ptp(full.x_m[steady])
    assert np.max(np.abs(limited.ax_m_s2 - full.ax_m_s2)) < 0.02 * np.max(np.abs(full.ax_m_s2[steady]))


def test_mesh3d_runs_a_cwru_pit_under_slip_at_the_default_step(runs):
    """RETRY_CASE stopped at 0.0604 s at the default step with the contact law and height field of
    commit 725ea7f (a ball over the pit at a phase of the step grid the periodic run never visits);
    with the retried step it ran to the end (8 samples between grid points); on the height field
    of 2026-12-18 15:50 it converges without a retry. It must end at 0.105 s on the uniform grid."""
    response = runs[0]["cwru-retry"]
    assert response.settings["retried_step_samples"] == 0  # today's contact law converges without a retry
    np.testing.assert_allclose(np.diff(response.t_s), response.settings["time_step_s"], rtol=1e-9)
    assert response.t_s[-1] == pytest.approx(RETRY_CASE.simulation.duration_s, abs=response.settings["time_step_s"])
    assert np.all(np.isfinite(response.ax_m_s2))


@pytest.mark.slow
@pytest.mark.parametrize("name, jitter", [("cwru-or007-3", 0.02), ("cwru-or007-6", 0.02), ("cwru-or021-6", 0.02),
                                          ("cwru-or007-12", 0.02), ("cwru-or007-12", 0.005 * math.sqrt(2.0)),
                                          ("cwru-or007-12", 0.02 * math.sqrt(2.0))])
def test_mesh3d_runs_the_cwru_pits_with_slip_at_the_default_step(name, jitter):
    """The whole 0.5 s CWRU runs at the defaults with slip (seed 1). Before the retried step, mesh3d
    stopped (Newton, default step) on cwru-or007-12 at σ = 0.5 % and 2 % of the spacing (0.088 s and
    0.415 s), and on cwru-or021-6 and cwru-or007-3 with the earlier contact rate (0.354 s, 0.459 s)."""
    case = slipped(name, jitter, seed=1, duration_s=0.5, transient_s=0.1)
    response = simulate(case)
    np.testing.assert_allclose(np.diff(response.t_s), response.settings["time_step_s"], rtol=1e-9)
    assert np.all(np.isfinite(response.ax_m_s2))
