"""The paper's lumped 2-DOF asymptotic model (Li et al. 2022, eqs 1-19) and its 3-DOF variant, with defects on
the outer race, the inner race and the balls (``lumped.part_deviation``).

Imports only ``cases``; never ``multibody`` (the two fidelities stay independent). The names
below load on first use (``cases.lazy_exports``): importing ``lumped`` or its registry entry
compiles and imports no numba.
"""

from cases.lazy_exports import lazy_exports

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

lazy_exports(__name__, {
    "DEFAULT_LAW": "lumped.deviation",
    "DEVIATION_LAWS": "lumped.deviation",
    "DeviationShape": "lumped.deviation",
    "deviation_shapes": "lumped.deviation",
    "deviation_at": "lumped.deviation_at",
    "LumpedSettings": "lumped.settings",
    "MODEL_NAME": "lumped.settings",
    "simulate": "lumped.simulate",
    "simulate_many": "lumped.simulate",
})
