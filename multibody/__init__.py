"""Exudyn multibody model of the bearing: individual balls, a cage and the notched outer raceway (mesh3d with
the kinematic cage also the notched inner raceway and pitted balls, ``multibody.inner_field``, ``ball_surface``).

Two body models: planar (``outer = planar | torus``, ``multibody.model``) and spatial 6-DOF
(``outer = mesh3d | torus3d``, ``multibody.spatial``, whose mesh3d contact reads the ring's height
field through ``multibody.outer_contact``).

Random slip (``[operating] slip_jitter``): the kinematic cage's pockets carry the offsets of
``cases.slip``, the realisation the lumped model applies to θ_j (``multibody.slip``).

Frame of ``cases`` (angles from +x = radial-load direction, positive in the direction of cage
rotation, z the bearing axis), SI units. The defect response comes from the notched geometry of
``meshes`` (never from the lumped model's deviation law). Imports only ``cases`` and ``meshes``.
The names below load on first use (``cases.lazy_exports``): importing ``multibody`` or its
registry entry loads no Exudyn, numba or meshes.
"""

from cases.lazy_exports import lazy_exports

__all__ = ["MODEL_NAME", "MultibodySettings", "PressTest", "press_test", "simulate"]

lazy_exports(__name__, {
    "MODEL_NAME": "multibody.settings",
    "MultibodySettings": "multibody.settings",
    "PressTest": "multibody.calibration",
    "press_test": "multibody.calibration",
    "simulate": "multibody.simulate",
})
