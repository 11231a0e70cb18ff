"""Random slip of the rolling elements: one seeded realisation that every fidelity applies alike.

Real balls do not keep their nominal spacing: each one lags or leads its nominal angle by a small
random amount that changes from one revolution to the next, so the interval between two impacts
at a point of the outer race varies (Randall and Antoni 2011, MSSP 25, 485-520: by about 1-2 % of
its mean), which smears the n-th harmonic over a band proportional to n. Here a ball's angle is
θ_j = ω_c t + 2π(j-1)/Z + θ_1 + ε_j,n during its n-th pass, a pass being one revolution of the
ball counted from where its nominal angle crosses θ = π (the top of the bearing, opposite the
radial load, where a ball carries no load, so a new offset takes effect where it changes no
contact force; ``check_slip`` refuses a case whose top is loaded). Pass 0 runs from t = 0 to the
first crossing.

``jitter`` (the case's ``[operating] slip_jitter``) is the literature's number: the standard
deviation of the ball-pass interval over its mean T_o = (2π/Z) / ω_c. Two consecutive impacts
come from neighbouring balls j + 1 and j, so the interval is T_o + (ε_j+1 - ε_j) / ω_c and, the
balls' sequences being independent, its variance is 2 σ² / ω_c²: the per-ball offset has
σ = jitter · (2π/Z) / √2 (``offset_sigma_rad``), whatever the correlation. ε_j,n is a stationary
Gaussian AR(1) sequence per ball with correlation ρ = ``correlation`` between its consecutive
passes (0: independent passes, the default), so one ball's own revolution interval has the
standard deviation σ √(2 (1 - ρ)) / ω_c. Each ε is clipped at ±``SLIP_CLIP_SIGMAS`` σ (4 σ: 6.3e-5
of the draws are moved, the standard deviation falls by 6e-5 of itself), so two neighbours'
offsets differ by at most 8 σ = 4√2 jitter ball spacings and can never swap order below
``MAX_SLIP_JITTER``. The draws come from ``numpy.random.default_rng(seed)`` in one fixed order
(pass-major, ball-minor), so a seed gives the same sequence in every model and on every platform
numpy supports.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cases.conditions import MAX_SLIP_JITTER, SLIP_CLIP_SIGMAS
from cases.errors import CaseError
from cases.load_state import ball_contacts, solve_load_state
from cases.validation import require_int, require_range

if TYPE_CHECKING:  # Case imports this module (its check): only its types here
    from cases.case import Case
    from cases.geometry import BearingGeometry

PASS_START_WINDOW_RAD = math.radians(10.0)
"""Cage rotation after a pass start over which a ball's offset may change: the lumped model switches
it at the start, the multibody model ramps it over this window (``multibody.slip``)."""
ECCENTRIC_DIRECTIONS = 36
"""Directions of the turning eccentric load at which the pass start is checked (every 10 deg)."""


def offset_sigma_rad(jitter_fraction: float, ball_count: int) -> float:
    """σ of each ball's offset ε (rad) that makes the ball-pass interval's std ``jitter_fraction`` of
    its mean: σ = jitter (2π/Z) / √2 (module docstring)."""
    return jitter_fraction * (2.0 * math.pi / ball_count) / math.sqrt(2.0)


def ball_slip_offsets_rad(
    jitter_fraction: float, seed: int, ball_count: int, pass_count: int, correlation: float = 0.0
) -> np.ndarray:
    """ε[n, j], the angular offset of ball j during its n-th pass (rad), shape (pass_count, ball_count).

    AR(1) with std σ = ``offset_sigma_rad`` and lag-1 correlation ``correlation``, each value clipped
    at ±``SLIP_CLIP_SIGMAS`` σ (the recursion runs on the unclipped values). All zeros when
    ``jitter_fraction`` is 0 (no random numbers drawn).
    """
    require_range("operating.slip_jitter", jitter_fraction, low=0.0, high=MAX_SLIP_JITTER)
    require_int("simulation.seed", seed, low=0, high=2**63 - 1)
    require_int("ball_count", ball_count, low=1, high=10_000)
    require_int("pass_count", pass_count, low=0, high=10**9)
    require_range("slip correlation", correlation, low=0.0, high=1.0, high_inclusive=False)
    offsets = np.zeros((pass_count, ball_count))
    if jitter_fraction == 0.0 or pass_count == 0:
        return offsets
    sigma_rad = offset_sigma_rad(jitter_fraction, ball_count)
    innovations = np.random.default_rng(seed).standard_normal((pass_count, ball_count))
    offsets[0] = sigma_rad * innovations[0]
    scale = sigma_rad * math.sqrt(1.0 - correlation**2)
    for n in range(1, pass_count):
        offsets[n] = correlation * offsets[n - 1] + scale * innovations[n]
    bound = SLIP_CLIP_SIGMAS * sigma_rad
    return np.clip(offsets, -bound, bound)


def contact_free_jitter(geometry: BearingGeometry) -> float:
    """The largest jitter at which two neighbouring balls cannot touch: their clipped offsets differ
    by at most 2 ``SLIP_CLIP_SIGMAS`` σ = 4√2 jitter ball spacings, and two balls on the pitch
    circle touch at 2 asin(D_b / D_p) apart (0.073 for the 6205: 23.5 of its 40 deg spacing)."""
    spacing = 2.0 * math.pi / geometry.ball_count
    touching = 2.0 * math.asin(min(1.0, geometry.ball_diameter_m / geometry.pitch_diameter_m))
    return max(0.0, 1.0 - touching / spacing) / (2.0 * SLIP_CLIP_SIGMAS / math.sqrt(2.0))


def _most_loaded_angle_rad(x_m: float, y_m: float, low_rad: float, high_rad: float) -> float:
    """The θ in [low, high] where u = x cos θ + y sin θ is largest: the sinusoid's peak atan2(y, x)
    if it lies inside, else an end (δ grows with u, ``cases.load_state``)."""
    past_low = (math.atan2(y_m, x_m) - low_rad) % (2.0 * math.pi)
    if past_low <= high_rad - low_rad:
        return low_rad + past_low
    return max((low_rad, high_rad), key=lambda angle: x_m * math.cos(angle) + y_m * math.sin(angle))


def pass_start_deflection_m(case: Case) -> float:
    """The largest ball approach δ (m, > 0: loaded) anywhere a pass's offset may change: θ from
    π - 4σ to π + ``PASS_START_WINDOW_RAD`` + 4σ (the clipped offsets widen it), at the case's
    rest state (``Case.load_state``: radial load, weight, axial load, clearance) and, with an
    eccentric load, quasi-statically with that load turned to each of ``ECCENTRIC_DIRECTIONS``."""
    geometry, operating = case.geometry, case.operating
    reach = SLIP_CLIP_SIGMAS * offset_sigma_rad(operating.slip_jitter, geometry.ball_count)
    low, high = math.pi - reach, math.pi + PASS_START_WINDOW_RAD + reach
    states = [case.load_state]
    if operating.eccentric_load_n > 0.0:
        weight = -operating.mass_kg * operating.gravity_m_s2
        for angle in 2.0 * math.pi * np.arange(ECCENTRIC_DIRECTIONS) / ECCENTRIC_DIRECTIONS:
            loads = (operating.radial_load_n + operating.eccentric_load_n * math.cos(angle),
                     weight + operating.eccentric_load_n * math.sin(angle), operating.axial_load_n)
            states.append(solve_load_state(geometry.curvature_centre_distance_m, case.radial_clearance_m,
                                           case.combined_constant_n_m15, loads, case.load_state.ball_angle_rad))
    worst = -math.inf
    for state in states:
        angle = _most_loaded_angle_rad(state.x_m, state.y_m, low, high)
        deflection = ball_contacts(geometry.curvature_centre_distance_m, case.radial_clearance_m, state.x_m,
                                   state.y_m, state.z_m, np.array([angle]))[0]
        worst = max(worst, float(deflection[0]))
    return worst


def check_slip(case: Case) -> None:
    """Refuse random slip the realisation cannot honour: neighbouring balls that could touch
    (``contact_free_jitter``), or a loaded pass start (``pass_start_deflection_m`` > 0: a preload,
    an axial load, or a load turned towards the top), where a changed offset would move a loaded ball."""
    operating = case.operating
    jitter = operating.slip_jitter
    if jitter == 0.0:
        return
    limit = contact_free_jitter(case.geometry)
    if jitter > limit:
        raise CaseError(
            f"operating.slip_jitter: {jitter:g} is outside the allowed range [0, {limit:.3g}] for this bearing "
            f"(offsets clipped at ±{SLIP_CLIP_SIGMAS:g} σ would let two neighbouring balls touch)")
    deflection_m = pass_start_deflection_m(case)
    if deflection_m > 0.0:
        raise CaseError(
            f"operating.slip_jitter: {jitter:g} needs unloaded balls where a pass starts (θ = 180 to "
            f"{180.0 + math.degrees(PASS_START_WINDOW_RAD):g} deg, where the offsets change), but they are pressed in "
            f"by {deflection_m * 1e6:.3g} µm there "
            f"(operating.eccentricity_mm = {operating.eccentricity_m * 1e3:g}, geometry.diametral_clearance_mm = "
            f"{case.geometry.diametral_clearance_m * 1e3:g}, operating.axial_load_n = {operating.axial_load_n:g}, "
            f"operating.eccentric_load_n = {operating.eccentric_load_n:g}, operating.radial_load_n = "
            f"{operating.radial_load_n:g}, operating.gravity_m_s2 = {operating.gravity_m_s2:g}): "
            f"set slip_jitter = 0 or loads that leave the top unloaded")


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
