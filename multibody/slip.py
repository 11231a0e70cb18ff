"""Random slip in the multibody model: the pockets of the kinematic cage carry the case's slip realisation.

Ball j's pocket sits at the angle φ_c(t) + 2π(j-1)/Z + θ_1 + ε_j(t) (φ_c = ω_c t, eq. 3), with ε_j
the offsets of ``cases.slip`` (the same seeded sequence the lumped model applies to θ_j). The
lumped model switches ε_j,n-1 to ε_j,n at the pass start, where the ball's nominal angle crosses
θ = π (the unloaded top). A prescribed jump of a pocket would throw the ball tangentially (an
impulse in the joint), so here the change is ramped over the first ``RAMP_ANGLE_RAD`` of cage
rotation after the pass start (π to π + 10 deg, ``cases.slip.PASS_START_WINDOW_RAD``, which a
case must leave unloaded: ``cases.slip.check_slip``) by the quintic smoothstep
s(u) = 10u³ - 15u⁴ + 6u⁵, whose velocity and acceleration are zero at both ends. Outside the
ramps ε_j(t) equals the lumped model's ε_j,n exactly. Angles in rad, times in s, frame of ``cases``.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from cases import Case, CaseError
from cases.slip import PASS_START_WINDOW_RAD, ball_slip_offsets_rad, pass_start_times_s, passes_needed

RAMP_ANGLE_RAD = PASS_START_WINDOW_RAD
"""Cage rotation over which a pocket moves from one pass's offset to the next (from θ = π on)."""


@dataclass(frozen=True)
class PocketSlip:
    """ε[n, j] (``cases.slip.ball_slip_offsets_rad``), each ball's pass starts (s) and the ramp time (s)."""

    offsets_rad: np.ndarray  # (passes, balls)
    pass_starts_s: tuple[np.ndarray, ...]
    ramp_s: float

    def offsets_at(self, time_s: float) -> np.ndarray:
        """ε_j(t) of every ball (rad): ε_j,n in pass n, ramped from ε_j,n-1 after each pass start."""
        result = np.empty(self.offsets_rad.shape[1])
        for ball, starts in enumerate(self.pass_starts_s):
            n = int(np.searchsorted(starts, time_s, side="right"))
            result[ball] = self.offsets_rad[n, ball]
            if n > 0 and time_s - starts[n - 1] < self.ramp_s:
                u = (time_s - starts[n - 1]) / self.ramp_s
                blend = u * u * u * (10.0 + u * (-15.0 + 6.0 * u))
                previous = self.offsets_rad[n - 1, ball]
                result[ball] = previous + (result[ball] - previous) * blend
        return result


def slip_fingerprint(offsets_rad: np.ndarray) -> str:
    """SHA-256 of ε[n, j] (float64, C order): a run's record of the exact sequence it applied."""
    return hashlib.sha256(np.ascontiguousarray(offsets_rad, dtype=np.float64).tobytes()).hexdigest()


def pocket_slip(case: Case, cage: str) -> PocketSlip | None:
    """The case's slip realisation for the pockets, or None without slip (``slip_jitter`` = 0).

    The free cage is refused: its passes would start where its own (not the nominal) angle puts a
    ball at θ = π, so it could not replay the lumped model's sequence at the same times.
    """
    operating, simulation = case.operating, case.simulation
    if operating.slip_jitter == 0.0:
        return None
    if cage != "kinematic":
        raise CaseError(f"operating.slip_jitter: {operating.slip_jitter:g} needs cage 'kinematic' (got {cage!r}): "
                        "the free cage's pass starts follow its own speed, not the shared slip schedule")
    ball_count, cage_speed = case.geometry.ball_count, case.cage_speed_rad_s
    offsets = ball_slip_offsets_rad(operating.slip_jitter, simulation.seed, ball_count,
                                    passes_needed(cage_speed, simulation.duration_s), operating.slip_correlation)
    starts = pass_start_times_s(ball_count, cage_speed, simulation.first_ball_angle_rad, simulation.duration_s)
    return PocketSlip(offsets, tuple(starts), RAMP_ANGLE_RAD / cage_speed)


@dataclass
class SlippingPockets:
    """Moves the pockets of a built model to their slipped angles before every step.

    ``place(mbs, ball, angle_rad)`` sets ball ``ball``'s pocket (in the cage's frame) at
    ``angle_rad`` = θ_1 + 2π(j-1)/Z + ε_j; ``nominal_angle_rad`` holds θ_1 + 2π(j-1)/Z.
    """

    slip: PocketSlip
    nominal_angle_rad: np.ndarray
    place: Callable[[Any, int, float], None]
    applied_rad: np.ndarray | None = None

    def update(self, mbs: Any, time_s: float) -> None:
        """Put every pocket whose offset changed at its ε_j(``time_s``)."""
        offsets = self.slip.offsets_at(time_s)
        changed = range(len(offsets)) if self.applied_rad is None else np.flatnonzero(offsets != self.applied_rad)
        for ball in changed:
            self.place(mbs, int(ball), float(self.nominal_angle_rad[ball] + offsets[ball]))
        self.applied_rad = offsets
