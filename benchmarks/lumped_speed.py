"""Speed and accuracy of the lumped integrator against scipy's solve_ivp, in one run, as a table.

    .venv/bin/python benchmarks/lumped_speed.py [--repeats 7] [--rate-hz 51200] [--smoke]

One simulated second (1.1 s, 0.1 s transient) of the 2-defect validation case on one core.
Rows: the lumped model at the case's default output rate (100 kHz) and at ``--rate-hz`` (default
51.2 kHz), each with the default step and with twice it. The lines at n f_o, n <= 5, need
20 x 5 f_o = 10.75 kHz and the 2-5 kHz envelope band >= 12.8 kHz, but the ±1-sample mean that
anti-aliases the acceleration is a weak filter: measured against 100 kHz, the lines of the
validation cases move by up to 364 % at 12.8 kHz (189 % on the 2-defect case run here), 7 % at
25.6 kHz (0.64 %) and 0.31 % at 51.2 kHz (0.06 %; the mean still passes 94 % at 5 kHz; held by
tests/test_lumped.py and tests/test_lines.py); at 51.2 kHz a step of 2e-5 is one step per sample;
and solve_ivp (RK45, rtol 1e-6, the same compiled right-hand side, which does not know the
defect edges) at ``--rate-hz``. Each row: median wall time per simulated second, right-hand side
evaluations per simulated second, the largest relative error of the lines f_o..5 f_o against a
converged reference at the same output rate (RK4 step halved until the lines change by < 1e-8),
the same against the converged 100 kHz reference (integrator and output-rate difference together),
and the speed-up over solve_ivp (ratio of medians measured in this run). Two more rows run the 3-DOF
variant (``degrees_of_freedom = 3``, the inner ring's axial z free) on the same case and on it with
50 N axial load (every ball loaded, so every ball's contact is evaluated), and the last line gives
their cost over the 2-DOF row's (ratio of medians, same run; the issue's target: at most 1.3). The last row runs
the same case with the CWRU housing (``cases.housing.cwru_housing``: pedestal and three resonators, issue 18) at
the default step, which its sensor needs (halving it moves the sensor's envelope lines by 1.9e-5); its cost over
the 2-DOF row is printed last (issue 18's target: at most 1.5). An inner-race row runs the same case with its two
notches on the inner race (issue 19: the defects turn with the shaft; its line errors at n BPFI) and its cost over
the 2-DOF row is printed too (the outer-race rows' cost must not change with it). Times are the process's
CPU time (the machine is shared: time spent waiting for a core is not the method's), the runs of
all rows interleaved so that every row sees the same load.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import statistics
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # idle BLAS threads spin on the benchmark's core

import numpy as np  # noqa: E402
from numba import njit  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from cases import builtin_case  # noqa: E402
from cases.housing import cwru_housing  # noqa: E402
from cases.kinematics import inner_race_frequency_hz  # noqa: E402
from cases.lines import line_amplitudes  # noqa: E402
from cases.response import interval_mean_acceleration_m_s2  # noqa: E402
from lumped import LumpedSettings, simulate  # noqa: E402
from lumped.kernel import Workspace, _accelerations, _find_active_defects, defect_table, workspace  # noqa: E402
from lumped.part_deviation import model_shapes  # noqa: E402
from lumped.schedule import edge_crossing_times_s  # noqa: E402
from lumped.simulate import kernel_parameters, output_times_s  # noqa: E402

ORDERS = (1, 2, 3, 4, 5)
DEFAULT_STEP_S = LumpedSettings().max_step_s
AXIAL_LOAD_N = 50.0
SMOKE_DURATION_S = 0.25  # --smoke: the CI smoke test (the script runs to its end), one repeat


def one_second_case(rate_hz: float | None = None, axial_load_n: float = 0.0, duration_s: float = 1.1):
    case = builtin_case("two-defects-20deg")
    simulation = dataclasses.replace(case.simulation, duration_s=duration_s)
    if rate_hz is not None:
        simulation = dataclasses.replace(simulation, sampling_rate_hz=rate_hz)
    operating = dataclasses.replace(case.operating, axial_load_n=axial_load_n)
    return dataclasses.replace(case, simulation=simulation, operating=operating)


def on_the_inner_race(case):
    """The same case with its notches on the inner race (in the inner ring's frame at t = 0)."""
    return case.with_defects(tuple(dataclasses.replace(defect, part="inner") for defect in case.defects))


def lines_of(acceleration: np.ndarray, case) -> np.ndarray:
    """Lines at n f_o, or at n BPFI for an inner-race case."""
    inner = case.defects[0].part == "inner"
    carrier_hz = inner_race_frequency_hz(case.geometry, case.operating.shaft_speed_hz) if inner else (
        case.outer_race_frequency_hz)
    return line_amplitudes(acceleration, case.simulation.sampling_rate_hz, carrier_hz, ORDERS,
                           case.simulation.transient_s).amplitudes


def cpu_s(function) -> float:
    started = time.process_time()
    function()
    return time.process_time() - started


def interleaved_medians_s(runs: list, repeats: list[int]) -> list[float]:
    """Median CPU time of each run, run ``repeats[i]`` times, the runs interleaved round-robin."""
    times: list[list[float]] = [[] for _ in runs]
    for round_index in range(max(repeats)):
        for index, (run, count) in enumerate(zip(runs, repeats)):
            if round_index * count // max(repeats) != (round_index + 1) * count // max(repeats):
                times[index].append(cpu_s(run))
    return [statistics.median(t) for t in times]


def rk4_evaluations(case, max_step_s: float) -> int:
    """Right-hand side evaluations of the lumped RK4: 4 per step, steps between all stops."""
    shapes = model_shapes(case, "asymptotic")
    edges = edge_crossing_times_s(shapes, case.geometry.ball_count, case.cage_speed_rad_s,
                                  case.simulation.first_ball_angle_rad, case.simulation.duration_s)
    stops = np.union1d(output_times_s(case), edges)
    return int(4 * np.sum(np.maximum(1, np.ceil(np.diff(stops) / max_step_s - 1e-9))))


def converged_reference(case, degrees_of_freedom: int = 2) -> tuple[np.ndarray, float]:
    """Lines with the step halved from the default until they change by < 1e-8 (relative)."""
    step = DEFAULT_STEP_S

    def lines_at(step_s: float) -> np.ndarray:
        settings = LumpedSettings(max_step_s=step_s, degrees_of_freedom=degrees_of_freedom)
        return lines_of(simulate(case, settings).ax_m_s2, case)

    previous = lines_at(step)
    while True:
        step /= 2
        current = lines_at(step)
        if np.max(np.abs(current - previous) / current) < 1e-8:
            return current, step
        previous = current


def solve_ivp_run(case):
    """A solve_ivp run on the same compiled right-hand side (β_jk evaluated at every call)."""
    params = kernel_parameters(case, LumpedSettings())
    defects = defect_table(model_shapes(case, "asymptotic"))
    balls = workspace(case.geometry.ball_count)
    angle0, cos0, sin0 = balls.angle0_rad, balls.cos0, balls.sin0
    ball_count = case.geometry.ball_count
    contacts_shape = balls.contacts.shape

    @njit(cache=False)
    def rhs(t, state):
        own = Workspace(angle0, cos0, sin0, np.empty(ball_count, dtype=np.int64), np.empty(ball_count, dtype=np.int64),
                        np.empty(ball_count), np.empty(ball_count), np.empty(contacts_shape))
        active = _find_active_defects(t, params, defects, own)
        angle = params.cage_speed_rad_s * t + params.first_ball_angle_rad
        ax, ay, _, _, _ = _accelerations(t, math.cos(angle), math.sin(angle), state[0], state[1], 0.0, state[2], state[3],
                                   0.0, params, defects, own, active)
        return np.array([state[2], state[3], ax, ay])

    rhs(0.0, np.zeros(4))
    times = output_times_s(case)

    def run():
        return solve_ivp(rhs, (0.0, times[-1]), np.zeros(4), method="RK45", rtol=1e-6, atol=1e-12, t_eval=times)

    return run


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--rate-hz", type=float, default=51_200.0, help="output rate of the chosen rows and solve_ivp")
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    duration_s = SMOKE_DURATION_S if arguments.smoke else 1.1
    if arguments.smoke:
        arguments.repeats = 1
    default_case = one_second_case(duration_s=duration_s)
    chosen_case = one_second_case(arguments.rate_hz, duration_s=duration_s)
    axial_case = one_second_case(axial_load_n=AXIAL_LOAD_N, duration_s=duration_s)
    housed_case = dataclasses.replace(default_case, housing=cwru_housing())
    inner_case = on_the_inner_race(default_case)
    simulated_s = default_case.simulation.duration_s
    simulate(default_case)  # compile / load the numba cache
    references = {(id(case), dof): converged_reference(case, dof)
                  for case, dof in ((default_case, 2), (chosen_case, 2), (axial_case, 3), (housed_case, 2),
                                    (inner_case, 2))}

    run_ivp = solve_ivp_run(chosen_case)
    solution = run_ivp()
    ivp_lines = lines_of(interval_mean_acceleration_m_s2(solution.y[2], arguments.rate_hz), chosen_case)
    ivp_repeats = max(1, arguments.repeats // 3)

    # (case, step, degrees of freedom); the 3-DOF run without axial load is held to the 2-DOF references
    configurations = [
        (default_case, DEFAULT_STEP_S, 2),
        (chosen_case, DEFAULT_STEP_S, 2),
        (chosen_case, 2 * DEFAULT_STEP_S, 2),
        (default_case, DEFAULT_STEP_S, 3),
        (axial_case, DEFAULT_STEP_S, 3),
        (housed_case, DEFAULT_STEP_S, 2),
        (inner_case, DEFAULT_STEP_S, 2),
    ]
    settings = [LumpedSettings(max_step_s=step, degrees_of_freedom=dof) for _, step, dof in configurations]
    runs = [lambda c=case, s=setting: simulate(c, s) for (case, *_), setting in zip(configurations, settings)]
    *walls, ivp_wall = interleaved_medians_s([*runs, run_ivp], [arguments.repeats] * len(runs) + [ivp_repeats])
    rows = []

    def errors(lines, reference, base):
        return (float(np.max(np.abs(lines - reference) / reference)), float(np.max(np.abs(lines - base) / base)))

    for (case, step, dof), setting, wall in zip(configurations, settings, walls):
        own = (id(case), 3) if case is axial_case else (id(case), 2)
        base = own if case in (axial_case, housed_case, inner_case) else (id(default_case), 2)  # 100 kHz reference, same case
        lines = lines_of(simulate(case, setting).ax_m_s2, case)
        variant = ("" if dof == 2 else f" 3-DOF F_a {case.operating.axial_load_n:g} N") + (
            " + CWRU housing" if case.housing is not None else "") + (
            " inner race" if case is inner_case else "")
        rows.append((f"lumped RK4{variant}, {case.simulation.sampling_rate_hz / 1e3:g} kHz out", step, wall,
                     rk4_evaluations(case, step), *errors(lines, references[own][0], references[base][0])))
    chosen_reference, _ = references[(id(chosen_case), 2)]
    rows.append((f"solve_ivp RK45 rtol 1e-6, {arguments.rate_hz / 1e3:g} kHz out", float("nan"), ivp_wall,
                 solution.nfev, *errors(ivp_lines, chosen_reference, references[(id(default_case), 2)][0])))

    print(f"case two-defects-20deg, {simulated_s:g} s simulated, one core, median CPU time of {arguments.repeats} "
          f"runs (solve_ivp: {ivp_repeats}), interleaved")
    print("converged references: step " + ", ".join(
        f"{step:.3g} s at {case.simulation.sampling_rate_hz / 1e3:g} kHz ({dof}-DOF, F_a {case.operating.axial_load_n:g} N)"
        for (case, dof), (_, step) in zip(((default_case, 2), (chosen_case, 2), (axial_case, 3), (housed_case, 2),
                                           (inner_case, 2)), references.values())))
    print(f"{'method':52s} {'step (s)':>9s} {'ms per sim. s':>14s} {'RHS per sim. s':>15s} {'line error':>11s} "
          f"{'vs 100 kHz':>11s} {'x solve_ivp':>12s}")
    for label, step, wall, evaluations, error, error_100k in rows:
        print(f"{label:52s} {step:9.3g} {1e3 * wall / simulated_s:14.2f} {evaluations / simulated_s:15.3g} "
              f"{error:11.2e} {error_100k:11.2e} {ivp_wall / wall:12.0f}")
    print(f"3-DOF over 2-DOF, 100 kHz, default step (ratio of medians): same case {walls[3] / walls[0]:.2f}, "
          f"with {AXIAL_LOAD_N:g} N axial load {walls[4] / walls[0]:.2f} (target <= 1.3)")
    print(f"CWRU housing over the plain 2-DOF model, 100 kHz, default step (ratio of medians): {walls[5] / walls[0]:.2f} "
          f"(target <= 1.5)")
    print(f"inner-race notches over the outer-race ones, 100 kHz, default step (ratio of medians): "
          f"{walls[6] / walls[0]:.2f}")


if __name__ == "__main__":
    main()
