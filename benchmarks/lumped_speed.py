"""Speed and accuracy of the lumped integrator (issue: foundation), printed as a table.

    .venv/bin/python benchmarks/lumped_speed.py [--repeats 7]

One simulated second of the 2-defect validation case on one core: median wall time of the
default settings, the line error against a converged reference (the step halved until the
lines change by < 1e-7), a cheaper 50 kHz output, and scipy's solve_ivp (RK45, rtol 1e-6) on the same case with the
same compiled right-hand side, which does not know the defect edges.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import statistics
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from numba import njit  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from cases import builtin_case  # noqa: E402
from cases.response import interval_mean_acceleration_m_s2  # noqa: E402
from cases.lines import line_amplitudes  # noqa: E402
from lumped import LumpedSettings, deviation_shapes, simulate  # noqa: E402
from lumped.kernel import _accelerations, _active_defects, defect_table  # noqa: E402
from lumped.simulate import _parameters, output_times_s  # noqa: E402

ORDERS = (1, 2, 3)


def one_second_case():
    case = builtin_case("two-defects-20deg")
    return dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=1.1))


def lines_of(acceleration: np.ndarray, rate_hz: float, case) -> np.ndarray:
    return line_amplitudes(acceleration, rate_hz, case.outer_race_frequency_hz, ORDERS, case.simulation.transient_s).amplitudes


def median_wall_s(function, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        function()
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def timed_row(label: str, case, settings: LumpedSettings, reference: np.ndarray, repeats: int):
    """(label, step, median wall s, largest relative line error against ``reference``)."""
    wall = median_wall_s(lambda: simulate(case, settings), repeats)
    lines = lines_of(simulate(case, settings).ax_m_s2, case.simulation.sampling_rate_hz, case)
    return label, settings.max_step_s, wall, float(np.max(np.abs(lines - reference) / reference))


def converged_reference(case) -> tuple[np.ndarray, float]:
    step = LumpedSettings().max_step_s
    previous = lines_of(simulate(case, LumpedSettings(max_step_s=step)).ax_m_s2, case.simulation.sampling_rate_hz, case)
    while True:
        step /= 2
        current = lines_of(simulate(case, LumpedSettings(max_step_s=step)).ax_m_s2, case.simulation.sampling_rate_hz, case)
        if np.max(np.abs(current - previous)) / np.max(current) < 1e-7:
            return current, step
        previous = current


def solve_ivp_run(case):
    shapes = deviation_shapes(case)
    params = _parameters(case)
    defects = defect_table(shapes)
    centres = defects[:, 0].copy()
    half_spans = defects[:, 1].copy()
    ball_count = case.geometry.ball_count
    cos0 = np.cos(2 * math.pi * np.arange(ball_count) / ball_count)
    sin0 = np.sin(2 * math.pi * np.arange(ball_count) / ball_count)

    @njit(cache=False)
    def rhs(t, state):
        active = np.empty(ball_count, dtype=np.int64)
        forces = np.empty(ball_count)
        _active_defects(t, params[0], params[1], ball_count, centres, half_spans, active)
        angle = params[0] * t + params[1]
        ax, ay = _accelerations(t, math.cos(angle), math.sin(angle), state[0], state[1], state[2], state[3],
                                active, params, cos0, sin0, defects, forces)
        return np.array([state[2], state[3], ax, ay])

    rhs(0.0, np.zeros(4))
    times = output_times_s(case)

    def run():
        return solve_ivp(rhs, (0.0, times[-1]), np.zeros(4), method="RK45", rtol=1e-6, atol=1e-12, t_eval=times)

    return run


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    arguments = parser.parse_args()
    case = one_second_case()
    simulated_s = case.simulation.duration_s
    rate = case.simulation.sampling_rate_hz
    simulate(case)  # compile / load the numba cache
    reference, reference_step = converged_reference(case)

    rows = [timed_row("default: 100 kHz out, RK4 edge-landing", case, LumpedSettings(), reference, arguments.repeats)]
    slower = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, sampling_rate_hz=50_000.0))
    slower_reference, _ = converged_reference(slower)
    fast = LumpedSettings(max_step_s=2e-5)
    rows.append(timed_row("50 kHz out, step 2e-5 (own ref.)", slower, fast, slower_reference, arguments.repeats))
    rows.append(timed_row("50 kHz out, step 2e-5 (100 kHz ref.)", slower, fast, reference, arguments.repeats))

    run_ivp = solve_ivp_run(case)
    ivp_wall = median_wall_s(run_ivp, max(1, arguments.repeats // 3))
    solution = run_ivp()
    ivp_lines = lines_of(interval_mean_acceleration_m_s2(solution.y[2], rate), rate, case)
    rows.append(("solve_ivp RK45 rtol 1e-6, 100 kHz out", float("nan"), ivp_wall,
                 float(np.max(np.abs(ivp_lines - reference) / reference))))

    print(f"case two-defects-20deg, {simulated_s:g} s simulated, output {rate:g} Hz, one core")
    print(f"converged reference: step {reference_step:.3g} s")
    print(f"{'method':40s} {'step (s)':>10s} {'wall per sim. s (ms)':>22s} {'max line error (rel)':>22s}")
    for label, step, wall, error in rows:
        print(f"{label:40s} {step:10.3g} {1e3 * wall / simulated_s:22.2f} {error:22.2e}")
    print(f"speed-up of the default over solve_ivp: {ivp_wall / rows[0][2]:.0f} x (ratio of medians)")


if __name__ == "__main__":
    main()
