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
