"""The paper's lumped 2-DOF asymptotic model (Li et al. 2022, eqs 1-19).

Imports only ``cases``; never ``multibody`` (the two fidelities stay independent).
"""

from lumped.deviation import DEFAULT_LAW, DEVIATION_LAWS, DeviationShape, deviation_shapes
from lumped.deviation_at import deviation_at
from lumped.simulate import MODEL_NAME, LumpedSettings, simulate, simulate_many

__all__ = [
    "DEFAULT_LAW",
    "DEVIATION_LAWS",
    "DeviationShape",
    "LumpedSettings",
    "MODEL_NAME",
    "deviation_at",
    "deviation_shapes",
    "simulate",
    "simulate_many",
]
