"""Rolling-bearing kinematics under pure rolling with a fixed outer ring.

Closed forms from Harris & Kotzalas, *Rolling Bearing Analysis* (5th ed., 2007), ch. 8;
eq. (3) of Li et al. (2022) for the cage. All speeds in rad/s or Hz as named. Every function
takes the contact angle α (rad) it is evaluated at: by default the geometry's own
(``contact_angle_rad``); a ``Case`` passes its loaded one (``Case.contact_angle_rad``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from cases.geometry import BearingGeometry


def _diameter_ratio(geometry: BearingGeometry, contact_angle_rad: float | None) -> float:
    """γ = D_b cos α / D_m."""
    angle = geometry.contact_angle_rad if contact_angle_rad is None else contact_angle_rad
    return geometry.ball_diameter_m * math.cos(angle) / geometry.pitch_diameter_m


def cage_speed_rad_s(geometry: BearingGeometry, shaft_speed_rad_s: float, contact_angle_rad: float | None = None) -> float:
    """ω_c = ω_i (1 - γ) / 2, Li et al. eq. (3): the cage's angular velocity (not an acceleration)."""
    return 0.5 * shaft_speed_rad_s * (1.0 - _diameter_ratio(geometry, contact_angle_rad))


def cage_frequency_hz(geometry: BearingGeometry, shaft_speed_hz: float, contact_angle_rad: float | None = None) -> float:
    """Fundamental train frequency FTF = f_s (1 - γ) / 2."""
    return 0.5 * shaft_speed_hz * (1.0 - _diameter_ratio(geometry, contact_angle_rad))


def outer_race_frequency_hz(geometry: BearingGeometry, shaft_speed_hz: float,
                            contact_angle_rad: float | None = None) -> float:
    """Ball-pass frequency of the outer race, BPFO = Z f_s (1 - γ) / 2 (the paper's f_o)."""
    return geometry.ball_count * cage_frequency_hz(geometry, shaft_speed_hz, contact_angle_rad)


def inner_race_frequency_hz(geometry: BearingGeometry, shaft_speed_hz: float,
                            contact_angle_rad: float | None = None) -> float:
    """Ball-pass frequency of the inner race, BPFI = Z f_s (1 + γ) / 2."""
    return 0.5 * geometry.ball_count * shaft_speed_hz * (1.0 + _diameter_ratio(geometry, contact_angle_rad))


def ball_spin_frequency_hz(geometry: BearingGeometry, shaft_speed_hz: float,
                           contact_angle_rad: float | None = None) -> float:
    """Ball spin frequency BSF = f_s D_m / (2 D_b) (1 - γ^2).

    Data sets such as CWRU quote the ball *defect* frequency 2 x BSF (a ball defect strikes
    both races once per spin revolution).
    """
    gamma = _diameter_ratio(geometry, contact_angle_rad)
    return 0.5 * shaft_speed_hz * geometry.pitch_diameter_m / geometry.ball_diameter_m * (1 - gamma**2)


def line_family_hz(part: str, geometry: BearingGeometry, shaft_speed_hz: float, orders: Sequence[int] = (1, 2, 3),
                   sidebands: Sequence[int] = (0,), contact_angle_rad: float | None = None) -> dict[tuple[int, int], float]:
    """The lines (Hz) a defect on ``part`` puts in the spectrum, by (order, sideband) (issue 19):

    - outer: n f_o (a fixed defect: no modulation, so ``sidebands`` must be (0,));
    - inner: m BPFI + k f_r (the defect turns with the shaft through the load zone once per turn);
    - ball:  2 n BSF + k FTF (a ball defect meets both races once per spin revolution; the ball
      carries it through the load zone once per cage revolution).

    ``orders`` are n (or m) >= 1, ``sidebands`` the k (negative below the carrier).
    """
    shaft_hz = shaft_speed_hz
    carrier_hz, modulation_hz = {
        "outer": (outer_race_frequency_hz(geometry, shaft_hz, contact_angle_rad), 0.0),
        "inner": (inner_race_frequency_hz(geometry, shaft_hz, contact_angle_rad), shaft_hz),
        "ball": (2.0 * ball_spin_frequency_hz(geometry, shaft_hz, contact_angle_rad),
                 cage_frequency_hz(geometry, shaft_hz, contact_angle_rad)),
    }[part]
    if part == "outer" and any(k != 0 for k in sidebands):
        raise ValueError(f"an outer-race defect has no sidebands, got {list(sidebands)}")
    if any(n < 1 for n in orders):
        raise ValueError(f"orders start at 1, got {list(orders)}")
    return {(n, k): n * carrier_hz + k * modulation_hz for n in orders for k in sidebands}
