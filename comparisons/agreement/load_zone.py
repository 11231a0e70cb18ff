"""The load zone's sidebands predicted by McFadden and Smith (1984), beside the recordings' (issue 19).

McFadden, P. D. and Smith, J. D., "Model for the vibration produced by a single point defect in a
rolling element bearing", J. Sound Vib. 96 (1984) 69-82: an inner-race defect strikes each ball
with a force proportional to the load that ball carries where it meets the defect, and the defect
turns through the load zone once per shaft turn. With Stribeck's load distribution

    q(θ) = q_0 [1 - (1 - cos θ) / (2 ε)]^n   where positive, else 0   (n = 3/2 for balls),

ε the load distribution factor (0.5: half the raceway loaded, no clearance), the impulse train at
BPFI is amplitude-modulated by q(θ(t)), θ = 2π f_r t, so each line m BPFI carries sidebands at
± k f_r in the ratio |Q_k| / Q_0 to it, Q_k the Fourier coefficients of q over one turn (the same
for every m). The transmission path's modulation of their model is left out: the sensor and the
load zone are on one line on the CWRU rig, and no path is known.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from cases.validation import require_range

BALL_LOAD_EXPONENT = 1.5  # Hertz point contact: Q ∝ δ^(3/2)
USUAL_EPSILON = 0.5  # the usual load distribution factor (a load zone of ± 90 deg, zero clearance)
_QUADRATURE_POINTS = 200_001  # the trapezoid rule on q (a (θ_max - θ)^1.5 end) errs below 1e-9 here


def load_distribution(angle_rad: np.ndarray, epsilon: float, exponent: float = BALL_LOAD_EXPONENT) -> np.ndarray:
    """q(θ) / q_0 of Stribeck's distribution at the angles (rad) from the load's centre."""
    inner = 1.0 - (1.0 - np.cos(angle_rad)) / (2.0 * epsilon)
    return np.where(inner > 0.0, np.abs(inner) ** exponent, 0.0)


def load_zone_sideband_ratios(epsilon: float = USUAL_EPSILON, sidebands: Sequence[int] = (1, 2),
                              exponent: float = BALL_LOAD_EXPONENT) -> dict[int, float]:
    """|Q_k| / Q_0 for each sideband k (the ratio of m BPFI ± k f_r to m BPFI; q is even, so ± k alike)."""
    require_range("epsilon", epsilon, low=0.0, low_inclusive=False)
    angles = np.linspace(-np.pi, np.pi, _QUADRATURE_POINTS)
    load = load_distribution(angles, epsilon, exponent)
    mean = np.trapezoid(load, angles)
    return {k: float(abs(np.trapezoid(load * np.cos(k * angles), angles)) / mean) for k in sidebands}
