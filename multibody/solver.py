"""Integrate a built model: implicit generalized-alpha at the periodic step, with a pre-step hook
that switches the outer-contact arcs, moves slipping pockets, reports progress and watches for divergence."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cases.errors import SolverError
from multibody.engine import exudyn as exu
from multibody.model import BearingModel
from multibody.settings import MODEL_NAME

REMEDY = "try a smaller target_time_step_s or a larger divergence_bound_m"
PROGRESS_INTERVAL_S = 0.5
"""Wall time between two progress reports."""
RECOVERY_STEPS = 16
"""A step whose Newton iteration fails is retried at half the step (again, down to MINIMUM_STEP_S), and
the step doubles back after this many steps, at a time that is a multiple of the doubled step
(``GridSteps``), so the steps land on t = k dt again."""
MINIMUM_STEP_S = 1e-8


@dataclass(frozen=True)
class Solution:
    """Sensor records on the uniform grid t = k dt, k = 0..steps (s, m, m/s, N, rad/s) and run statistics."""

    t_s: np.ndarray
    ring_position_m: np.ndarray  # (samples, 2)
    ring_velocity_m_s: np.ndarray  # (samples, 2)
    ball_force_n: np.ndarray  # (samples, balls)
    cage_speed_rad_s: np.ndarray
    wall_time_s: float
    newton_iterations: int
    ball_position_m: np.ndarray | None = None  # (samples, balls, 3) ball centres (z = 0 in the planar model)
    retried_step_samples: int = 0  # samples between grid points written by steps retried at a reduced size
    housing_state: np.ndarray | None = None  # (samples, 2n) the housing's y = (q, q̇) (multibody.housing), or None


def _simulation_settings(model: BearingModel, steps: int) -> exu.SimulationSettings:
    settings = model.settings
    simulation = exu.SimulationSettings()
    integration = simulation.timeIntegration
    integration.numberOfSteps = steps
    integration.endTime = steps * model.time_step_s  # endTime = N dt keeps the step exactly
    integration.verboseMode = 0
    # A ball rolling over a pit at some phases of the step grid makes the modified Newton iteration
    # stagnate (relative error 3e-5 to 2e-4 after 25 iterations; random slip visits every phase):
    # such a step is retried at half the step and the run returns to the grid (RECOVERY_STEPS).
    integration.adaptiveStep = True
    integration.adaptiveStepDecrease = 0.5
    integration.minimumStepSize = MINIMUM_STEP_S
    # Exudyn's own doubling counts steps from the last reduction wherever that lies: after a retry of a
    # half step it doubles at an odd multiple of the half step and the run leaves the grid for good (a
    # mesh3d run stopped at its end with 25201 records for 25017 grid times); GridSteps doubles instead
    integration.adaptiveStepRecoverySteps = 2**30
    integration.adaptiveStepRecoveryIterations = integration.newton.maxIterations  # any converged step may double
    integration.generalizedAlpha.spectralRadius = settings.spectral_radius
    if model.housing is not None:  # the ring's node is massless (multibody.housing): no initial accelerations
        integration.generalizedAlpha.computeInitialAccelerations = False
    integration.newton.useModifiedNewton = True  # the contact Jacobians are numerical: full Newton is 10 x slower
    integration.newton.relativeTolerance = settings.newton_relative_tolerance
    # Hertz contact makes the recommended discontinuous step collapse to 1e-8 s and abort
    integration.discontinuous.useRecommendedStepSize = False
    integration.discontinuous.ignoreMaxIterations = True
    integration.discontinuous.maxIterations = settings.discontinuous_iterations
    simulation.solution.file.write = False
    simulation.solution.file.writeInitialValues = True
    # a period < dt writes every step; == dt skips steps by round-off
    simulation.solution.sensors.writePeriod = 0.5 * model.time_step_s
    simulation.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    simulation.parallel.numberOfThreads = 1
    return simulation


class GridSteps:
    """The step times of a run on the grid t = k dt (Exudyn's ``UpdateCurrentTime`` user function): each
    step is the solver's current size h = dt / 2^m (a failed one is retried at half of it), made smaller
    while the start time is no multiple of it; after RECOVERY_STEPS converged steps the step doubles,
    up to dt, once the start time is a multiple of the doubled step (and the last step took at most
    ``adaptiveStepRecoveryIterations`` Newton and discontinuous iterations, Exudyn's own test), so every
    grid time is a step end.
    At the full step t advances as Exudyn's own update does (t + h): a run no step fails on is unchanged."""

    def __init__(self, time_step_s: float, end_time_s: float) -> None:
        self.time_step_s, self.end_time_s = time_step_s, end_time_s
        self.previous = (math.nan, math.nan)  # the last step's start and end times (s)
        self.converged = 0  # steps converged at the present size since it last changed

    @staticmethod
    def _multiple(t: float, step: float) -> bool:
        return abs(t / step - round(t / step)) < 1e-3  # t's round-off; a miss is >= half a step

    def __call__(self, solver: exu.MainSolverImplicitSecondOrder, mbs: exu.MainSystem,
                 settings: exu.SimulationSettings) -> None:
        it = solver.it
        start, step = it.currentTime, it.currentStepSize
        if start == self.previous[1]:  # the last step converged (a retry starts where it started)
            self.converged += 1
        else:
            self.converged = 0
        doubled = min(self.time_step_s, 2.0 * step)
        iterations = it.newtonSteps + it.discontinuousIteration  # the last step's, as Exudyn's own doubling tests
        if (step < self.time_step_s and self.converged >= RECOVERY_STEPS and self._multiple(start, doubled)
                and iterations <= settings.timeIntegration.adaptiveStepRecoveryIterations):
            step, self.converged = doubled, 0
        while step > MINIMUM_STEP_S and not self._multiple(start, step):
            step *= 0.5  # (only after the grid was left otherwise: the reduced steps keep their multiples)
        end = start + step
        if end > self.end_time_s:
            step, end = self.end_time_s - start, self.end_time_s
        it.lastStepSize = it.currentStepSize  # the step before this one, as Exudyn's own update leaves it
        it.currentStepSize, it.currentTime = step, end
        self.previous = (start, end)


def _on_grid(record: np.ndarray, time_step_s: float, steps: int) -> np.ndarray | None:
    """The rows of a sensor record at t = k dt, k = 0..steps (a retried step writes rows between
    them), or None if one is missing (the steps did not return to the grid)."""
    index = record[:, 0] / time_step_s
    rows = record[np.abs(index - np.round(index)) < 1e-3]
    if len(rows) != steps + 1 or np.any(np.round(rows[:, 0] / time_step_s) != np.arange(steps + 1)):
        return None
    return rows


def _ball_angles_rad(model: BearingModel, t: float) -> np.ndarray:
    if model.settings.cage == "kinematic":
        nominal = model.static.ball_angle_rad + model.case.cage_speed_rad_s * t
        return nominal if model.pockets is None else nominal + model.pockets.slip.offsets_at(t)
    positions = [model.mbs.GetNodeOutput(node, exu.OutputVariableType.Position) for node in model.ball_nodes]
    return np.array([math.atan2(p[1], p[0]) for p in positions])


def solve(model: BearingModel, progress: Callable[[float], None] | None = None,
          duration_s: float | None = None) -> Solution:
    """Integrate from 0 to ``duration_s`` (default: the case's duration); raise SolverError naming
    the case and time on divergence."""
    case, mbs = model.case, model.mbs
    steps = max(2, round((duration_s or case.simulation.duration_s) / model.time_step_s))
    bound = model.settings.divergence_bound_m
    state = {"t": 0.0, "reason": "", "reported": time.perf_counter()}

    def pre_step(mbs_: exu.MainSystem, t: float) -> bool:
        state["t"] = t
        position = mbs_.GetNodeOutput(model.ring_node, exu.OutputVariableType.Coordinates)
        distance_m = math.hypot(position[0], position[1])
        if not (distance_m <= bound and math.isfinite(position[2])):  # a NaN fails every comparison
            finite = math.isfinite(distance_m) and math.isfinite(position[2])
            state["reason"] = (f"shaft displacement {distance_m:.3g} m beyond {bound:g} m" if finite
                               else "non-finite shaft position")
            return False
        if model.slots is not None:
            model.slots.update(mbs_, _ball_angles_rad(model, t))
        if model.pockets is not None:  # t is the time the coming step solves for (its end: the ball
            model.pockets.update(mbs_, t)  # angles then match ε_j(t) to 1e-10 rad, tests/test_multibody_slip.py)
        if model.housing is not None:
            model.housing.begin_step(mbs_, t)
        if progress is not None and time.perf_counter() - state["reported"] > PROGRESS_INTERVAL_S:
            state["reported"] = time.perf_counter()
            progress(t)
        return True

    mbs.SetPreStepUserFunction(pre_step)
    started = time.perf_counter()
    exu.config.printToConsole = False  # Exudyn prints its own failure report; the SolverError below replaces it
    try:
        dynamic = exu.MainSolverImplicitSecondOrder()  # generalized-alpha (mbs.SolveDynamic's, with the step times)
        mbs.sys["dynamicSolver"] = dynamic
        dynamic.SetUserFunctionUpdateCurrentTime(mbs, GridSteps(model.time_step_s, steps * model.time_step_s))
        if not dynamic.SolveSystem(mbs, _simulation_settings(model, steps)):
            raise RuntimeError(dynamic.GetErrorString() or "the solver stopped")
    except Exception as error:  # Exudyn raises SolverError (and RuntimeError from user functions)
        state["reason"] = state["reason"] or f"{type(error).__name__}: {error}"
    finally:
        exu.config.printToConsole = True
    if model.housing is not None and not state["reason"]:
        model.housing.finish(mbs)
    wall = time.perf_counter() - started
    if model.final_check is not None and not state["reason"]:
        model.final_check()
    if model.refusal:  # a user function stopped the run on purpose: its own reason and remedy
        raise SolverError(case.name, MODEL_NAME, state["t"], model.refusal["reason"], model.refusal["remedy"])
    if state["reason"]:
        raise SolverError(case.name, MODEL_NAME, state["t"], f"diverged ({state['reason']})", REMEDY)
    recorded = mbs.GetSensorStoredData(model.sensors["ring_position"][0])
    t_s = np.arange(steps + 1) * model.time_step_s
    if _on_grid(recorded, model.time_step_s, steps) is None:
        raise SolverError(case.name, MODEL_NAME, state["t"], f"diverged (solver stopped after {len(recorded)} of "
                          f"{steps + 1} samples, or a retried step did not return to the grid t = k dt)", REMEDY)

    def grid(sensor: int) -> np.ndarray:
        return _on_grid(mbs.GetSensorStoredData(sensor), model.time_step_s, steps)

    ring_q, ring_v, cage_v = (grid(model.sensors[name][0]) for name in ("ring_position", "ring_velocity", "cage_velocity"))
    forces = [grid(sensor) for sensor in model.sensors["ball_force"]]  # each a force vector, or one: every ball's |Q|
    ball_force = (forces[0][:, 1:] if model.sensors.get("ball_force_magnitudes") else
                  np.column_stack([np.linalg.norm(f[:, 1:], axis=1) for f in forces]))
    housing_state = None if model.housing is None else model.housing.recorded(model.time_step_s, steps)
    if model.housing is not None and housing_state is None:
        raise SolverError(case.name, MODEL_NAME, state["t"], "the housing's record missed a grid time t = k dt", REMEDY)
    values = np.column_stack((ring_q[:, 1:3], ring_v[:, 1:3], *([] if housing_state is None else [housing_state])))
    if not np.all(np.isfinite(values)):
        bad = int(np.argmax(~np.all(np.isfinite(values), axis=1)))
        raise SolverError(case.name, MODEL_NAME, float(t_s[bad]), "diverged (non-finite state)", REMEDY)
    if progress is not None:
        progress(float(t_s[-1]))
    return Solution(
        t_s=t_s,
        ring_position_m=ring_q[:, 1:3],
        ring_velocity_m_s=ring_v[:, 1:3],
        ball_force_n=ball_force,
        cage_speed_rad_s=cage_v[:, 1 + model.rotation_coordinate],
        wall_time_s=wall,
        newton_iterations=int(mbs.sys["dynamicSolver"].it.newtonStepsCount),
        ball_position_m=np.stack([grid(sensor)[:, 1:4] for sensor in model.sensors["ball_position"]], axis=1),
        retried_step_samples=len(recorded) - (steps + 1),
        housing_state=housing_state,
    )
