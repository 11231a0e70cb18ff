"""Lines of a Response along x and y, and their machine-readable form (lines.json)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from cases.case import Case
from cases.lines import LineAmplitudes, dominant_order, line_amplitudes
from cases.response import SENSOR, SHAFT, Response

DEFAULT_ORDERS = (1, 2, 3, 4, 5)
DIRECTIONS = ("x", "y")


def response_lines(
    response: Response, case: Case, orders: Sequence[int] = DEFAULT_ORDERS
) -> dict[str, LineAmplitudes]:
    """Acceleration lines at n f_o along x and y, after the case's transient."""
    return {
        direction: line_amplitudes(
            response.acceleration_m_s2(direction),
            response.sampling_rate_hz,
            case.outer_race_frequency_hz,
            orders,
            case.simulation.transient_s,
        )
        for direction in DIRECTIONS
    }


def lines_document(response: Response, case: Case, lines: dict[str, LineAmplitudes]) -> dict[str, Any]:
    """The content of lines.json; the dominant order is the largest of orders 1-3. ``channel`` names the
    channel of ``amplitude_m_s2`` (the shaft's, along x and y); a case with a housing adds ``sensor``: the
    same lines of the housing's accelerometer (``cases.response.SENSOR``) along its angle."""
    first = next(iter(lines.values()))
    sensor = {}
    if SENSOR in response.channels:
        found = line_amplitudes(response.channels[SENSOR], response.sampling_rate_hz, case.outer_race_frequency_hz,
                                first.orders, case.simulation.transient_s)
        sensor = {SENSOR: {"angle_deg": response.channel_angles_deg[SENSOR],
                           "amplitude_m_s2": [float(a) for a in found.amplitudes],
                           "dominant_order": dominant_order(found, among=(1, 2, 3))}}
    return {
        "case": case.name,
        "model": response.model,
        "channel": SHAFT,
        "f_o_hz": case.outer_race_frequency_hz,
        "orders": list(first.orders),
        "amplitude_m_s2": {d: [float(a) for a in lines[d].amplitudes] for d in lines},
        "dominant_order": {d: dominant_order(lines[d], among=(1, 2, 3)) for d in lines},
        "window_s": first.window_s,
        "periods_used": first.periods_used,
        "settings": response.settings,
        "wall_time_s": response.wall_time_s,
        **sensor,
    }
