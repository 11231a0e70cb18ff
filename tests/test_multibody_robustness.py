"""mesh3d runs that meet hard steps: retried steps end on the output grid (``multibody.solver.GridSteps``)
and a contact sinking into a pit stays on the height field (``meshes.heightfield``).

The step test runs a one-coordinate Exudyn system (a linear spring) whose force turns to noise on chosen
steps while they are taken at more than a chosen size, so Newton fails there and the step is retried at
half size, and again: a fast, exact stand-in for a ball over a pit at an unlucky phase of the step grid
(about 2 s in CI)."""

from __future__ import annotations

import numpy as np
import pytest

from multibody.engine import exudyn as exu
from multibody.solver import MINIMUM_STEP_S, RECOVERY_STEPS, GridSteps, _on_grid

TIME_STEP_S = 2e-5
STEPS = 3000
STIFFNESS_N_M = 1e4  # 1 kg: 16 Hz, many steps per period, so the noise alone makes Newton fail


def _retried_run(failing: tuple[int, ...], largest_failing_fraction: float, grid_steps: bool) -> np.ndarray:
    """The coordinate's record (t, q) of a run on which the steps ending at ``failing`` x dt fail while
    they are longer than ``largest_failing_fraction`` x dt; with ``grid_steps`` the step times are
    GridSteps', else Exudyn's own recovery (its doubling after RECOVERY_STEPS steps)."""
    import exudyn.itemInterface as items

    container = exu.SystemContainer()
    mbs = container.AddSystem()
    node = mbs.AddNode(items.NodeGenericODE2(referenceCoordinates=[0.0], initialCoordinates=[1e-3],
                                             initialCoordinates_t=[0.0], numberOfODE2Coordinates=1))
    solver = exu.MainSolverImplicitSecondOrder()
    noise = np.random.default_rng(1)

    def force(mbs_, t, item, q, q_t):
        at_failing = any(abs(t - k * TIME_STEP_S) < 0.3 * TIME_STEP_S for k in failing)
        if at_failing and solver.it.currentStepSize > largest_failing_fraction * TIME_STEP_S:
            return np.array([1e6 * noise.standard_normal()])
        return np.array([-STIFFNESS_N_M * q[0]])

    mbs.AddObject(items.ObjectGenericODE2(nodeNumbers=[node], massMatrix=np.eye(1), forceUserFunction=force))
    sensor = mbs.AddSensor(items.SensorNode(nodeNumber=node, storeInternal=True,
                                            outputVariableType=exu.OutputVariableType.Coordinates))
    mbs.Assemble()
    simulation = exu.SimulationSettings()
    integration = simulation.timeIntegration
    integration.numberOfSteps, integration.endTime, integration.verboseMode = STEPS, STEPS * TIME_STEP_S, 0
    integration.adaptiveStep, integration.adaptiveStepDecrease = True, 0.5
    integration.minimumStepSize = MINIMUM_STEP_S
    integration.adaptiveStepIncrease = 2.0
    integration.adaptiveStepRecoverySteps = 2**30 if grid_steps else RECOVERY_STEPS
    integration.adaptiveStepRecoveryIterations = integration.newton.maxIterations  # as multibody.solver
    integration.newton.useModifiedNewton = True
    simulation.solution.file.write = False
    simulation.solution.file.writeInitialValues = True
    simulation.solution.sensors.writePeriod = 0.5 * TIME_STEP_S  # as multibody.solver
    if grid_steps:
        solver.SetUserFunctionUpdateCurrentTime(mbs, GridSteps(TIME_STEP_S, STEPS * TIME_STEP_S))
    exu.config.printToConsole = False
    try:
        assert solver.SolveSystem(mbs, simulation)
    finally:
        exu.config.printToConsole = True
    return mbs.GetSensorStoredData(sensor)


# nested retries (a half step failing too) at three places, one of them the run's last step
NESTED = ((500, 1500, STEPS - 1, STEPS), 0.1)


def test_steps_retried_at_half_and_quarter_size_end_on_every_grid_time():
    """Retried steps at 1/2, 1/4 and 1/8 dt: every grid time t = k dt, k = 0..STEPS, is a step end, once
    (``_on_grid`` finds exactly STEPS + 1 rows in order), the rows between them are the retried steps',
    and the run ends at STEPS dt; Exudyn's own recovery on the same run leaves the grid (measured: 504 of
    3001 grid times kept), so the test can fail."""
    record = _retried_run(*NESTED, grid_steps=True)
    rows = _on_grid(record, TIME_STEP_S, STEPS)
    assert rows is not None
    assert len(record) > STEPS + 1 + 3  # some steps were retried (measured 37 extra rows)
    assert record[-1, 0] == pytest.approx(STEPS * TIME_STEP_S, rel=1e-12)  # round-off of t + h over 3000 steps
    assert _on_grid(_retried_run(*NESTED, grid_steps=False), TIME_STEP_S, STEPS) is None


def test_grid_steps_change_nothing_on_a_run_no_step_fails_on():
    """Without a failing step the step times and the record are bit for bit those of Exudyn's own stepping."""
    assert np.array_equal(_retried_run((), 0.0, grid_steps=True), _retried_run((), 0.0, grid_steps=False))


def test_a_retried_run_stays_close_to_the_unretried_one():
    """The retried steps are shorter (more accurate), so the coordinate at the grid times stays close to
    the run that was never retried: measured 8.2e-8 m on the 1 mm amplitude (8.2e-5 of it, the numerical
    damping of generalized alpha over the shorter steps), held at 3e-4 of it."""
    retried = _on_grid(_retried_run(*NESTED, grid_steps=True), TIME_STEP_S, STEPS)
    plain = _retried_run((), 0.0, grid_steps=True)
    assert np.max(np.abs(retried[:, 1] - plain[:, 1])) < 3e-4 * 1e-3


# A ball sinking into the 0.5334 mm pit of cwru-or021-6-axial (0.6878 mm across, on the loaded track):
# on a field sized at the largest static contact angle (7.10 deg; |z| <= 1.1035 mm) its contact left the
# field at 0.00872 s (ball 8 on the pit: centred at 8.03 deg, 1.91 um into the nominal groove at 19.5 N).
AXIAL_PIT_CASE = "cwru-or021-6-axial"
EXIT_CONTACT_DEG, EXIT_OVERLAP_M = 8.03, 1.91e-6  # measured at the exit (ball centre and overlap, see above)
FIRST_PIT_ENTRY_S = 0.00872


def _cells_reach_rad(case, overlap_m: float) -> float:
    """How far across the mesh3d law cuts a contact's cells (multibody.outer_contact): REACH_MARGIN x the
    rigid-overlap half-width sqrt(2 δ / (1/r - 1/r_g)), as an angle on the groove."""
    from meshes.heightfield import REACH_MARGIN

    geometry = case.geometry
    conformity = 1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_groove_radius_m
    return REACH_MARGIN * np.sqrt(2.0 * overlap_m / conformity) / geometry.outer_groove_radius_m


def test_the_field_covers_a_contact_centred_on_an_off_centre_pit_sunk_to_its_rims():
    """The field of cwru-or021-6-axial reaches beyond the contact centred on the pit (9.40 deg across) at 3 x
    the largest static ball load with the overlap the ball adds sinking onto the pit's rims across the
    groove, r_p² (1/r - 1/r_g) / 2 (0.507 um, computed here from the geometry), and so beyond the contact
    that left the old field (its reach measured above); a centred pit under a radial load keeps its field
    (the radial sizing, ±0.5727 mm at CWRU's 50 N). Milliseconds."""
    import math

    from cases.builtin import builtin_case
    from cases.hertz import hertz_deflection_m
    from cases.static import combined_equilibrium
    from meshes.heightfield import defect_sinking_m, field_half_width_m

    case = builtin_case(AXIAL_PIT_CASE)
    geometry, (pit,) = case.geometry, case.defects
    groove_m = geometry.outer_groove_radius_m
    sinking_m = 0.5 * (0.5 * pit.diameter_m) ** 2 * (1.0 / geometry.ball_radius_m - 1.0 / groove_m)
    assert defect_sinking_m(case) == pytest.approx((pit.axial_offset_m, sinking_m), rel=1e-12)
    margin_overlap_m = hertz_deflection_m(3.0 * combined_equilibrium(case).max_ball_load_n, case.outer_constant_n_m15)
    needed_rad = math.asin(pit.axial_offset_m / groove_m) + _cells_reach_rad(case, margin_overlap_m + sinking_m)
    limit_rad = math.asin(field_half_width_m(case) / groove_m)
    assert limit_rad == pytest.approx(needed_rad, rel=1e-12)  # the sizing is exactly this contact
    exit_rad = math.radians(EXIT_CONTACT_DEG) + _cells_reach_rad(case, EXIT_OVERLAP_M)
    assert exit_rad < 0.85 * limit_rad  # measured 0.2655 rad against 0.3220: 18 % to spare
    radial = builtin_case("cwru-or021-6")  # the same pit centred, radial load: the radial field as before
    assert field_half_width_m(radial) == pytest.approx(0.5727e-3, abs=1e-7)


@pytest.mark.parametrize("duration_s", [0.0095, pytest.param(0.03, marks=pytest.mark.slow)])
def test_mesh3d_runs_past_a_ball_sinking_into_the_off_centre_pit(duration_s):
    """mesh3d on cwru-or021-6-axial runs past the first pit entry at 0.00872 s (CI: to 0.0095 s; slow: 0.03 s,
    two more ball passes over the pit) on the uniform grid, and a loaded ball's contact went beyond the old
    field's |z| <= 1.1035 mm there (so the run meets what stopped it). CI 10.6 s measured with the field cached
    on the shared machine, mostly the model build (12.3 s for 0.03 s; building the field adds 30-40 s)."""
    import math

    from cases.builtin import builtin_case
    from meshes.layout import bearing_layout
    from multibody import MultibodySettings
    from multibody.solver import solve
    from multibody.spatial import build_spatial_model

    case = builtin_case(AXIAL_PIT_CASE)
    model = build_spatial_model(case, MultibodySettings())
    solution = solve(model, duration_s=duration_s)
    np.testing.assert_allclose(np.diff(solution.t_s), model.time_step_s, rtol=1e-9)
    centre = solution.ball_position_m
    ring = bearing_layout(case.geometry).outer
    radial = np.hypot(centre[..., 0], centre[..., 1]) - ring.groove_centre_radius_m
    overlap = np.hypot(radial, centre[..., 2]) + case.geometry.ball_radius_m - ring.groove_radius_m
    reach = np.where(overlap > 0.0, np.abs(np.arctan2(centre[..., 2], radial))
                     + _cells_reach_rad(case, np.maximum(overlap, 0.0)), 0.0)
    old_limit = math.asin(1.1035e-3 / ring.groove_radius_m)
    beyond = solution.t_s[np.argmax(reach.max(axis=1) > old_limit)]
    assert beyond == pytest.approx(FIRST_PIT_ENTRY_S, abs=2e-4)  # measured 0.008721 s: a ball on the pit
