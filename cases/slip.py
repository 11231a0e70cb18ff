"""Random slip of the rolling elements: one seeded realisation that every fidelity applies alike.

Real balls do not keep their nominal spacing: each one lags or leads its nominal angle by a small
random amount that changes from one revolution to the next (Randall and Antoni 2011, MSSP 25,
485-520: about 1-2 % of the ball-pass interval), which smears the n-th harmonic over a band
proportional to n. Here a ball's angle is θ_j = ω_c t + 2π(j-1)/Z + θ_1 + ε_j,n during its
n-th pass, a pass being one revolution of the ball counted from where its nominal angle crosses
θ = π (the top of the bearing, opposite the radial load, where a ball carries no load, so a new
offset takes effect where it changes no contact force). Pass 0 runs from t = 0 to the first
crossing.

ε_j,n is a stationary Gaussian AR(1) sequence per ball: standard deviation σ = jitter · 2π/Z
(``jitter`` the fraction of the ball spacing, the case's ``[operating] slip_jitter``),
correlation ``correlation`` between consecutive passes (0: independent passes, the default),
drawn from ``numpy.random.default_rng(seed)`` in one fixed order (pass-major, ball-minor), so a
seed gives the same sequence in every model and on every platform numpy supports.
"""

from __future__ import annotations

import math

import numpy as np

from cases.conditions import MAX_SLIP_JITTER
from cases.errors import CaseError
from cases.validation import require_int, require_range


def ball_slip_offsets_rad(
    jitter_fraction: float, seed: int, ball_count: int, pass_count: int, correlation: float = 0.0
) -> np.ndarray:
    """ε[n, j], the angular offset of ball j during its n-th pass (rad), shape (pass_count, ball_count).

    All zeros when ``jitter_fraction`` is 0 (no random numbers drawn).
    """
    require_range("operating.slip_jitter", jitter_fraction, low=0.0, high=MAX_SLIP_JITTER)
    require_int("simulation.seed", seed, low=0, high=2**63 - 1)
    require_int("ball_count", ball_count, low=1, high=10_000)
    require_int("pass_count", pass_count, low=0, high=10**9)
    require_range("slip correlation", correlation, low=0.0, high=1.0, high_inclusive=False)
    offsets = np.zeros((pass_count, ball_count))
    if jitter_fraction == 0.0 or pass_count == 0:
        return offsets
    sigma_rad = jitter_fraction * 2.0 * math.pi / ball_count
    innovations = np.random.default_rng(seed).standard_normal((pass_count, ball_count))
    offsets[0] = sigma_rad * innovations[0]
    scale = sigma_rad * math.sqrt(1.0 - correlation**2)
    for n in range(1, pass_count):
        offsets[n] = correlation * offsets[n - 1] + scale * innovations[n]
    return offsets


def pass_start_times_s(
    ball_count: int, cage_speed_rad_s: float, first_ball_angle_rad: float, duration_s: float
) -> list[np.ndarray]:
    """For each ball j, the times in (0, duration_s) at which its nominal angle crosses θ = π
    (the starts of passes 1, 2, ...), ascending."""
    if cage_speed_rad_s <= 0.0:
        raise CaseError(f"cage_speed_rad_s: {cage_speed_rad_s:g} is outside the allowed range (0, inf)")
    period_s = 2.0 * math.pi / cage_speed_rad_s
    starts = []
    for j in range(ball_count):
        angle = first_ball_angle_rad + 2.0 * math.pi * j / ball_count
        first_s = ((math.pi - angle) % (2.0 * math.pi)) / cage_speed_rad_s
        if first_s == 0.0:
            first_s = period_s
        starts.append(np.arange(first_s, duration_s, period_s))
    return starts


def passes_needed(cage_speed_rad_s: float, duration_s: float) -> int:
    """Passes per ball that cover ``duration_s`` (pass 0 plus one per cage revolution)."""
    return int(math.floor(duration_s * cage_speed_rad_s / (2.0 * math.pi))) + 2
