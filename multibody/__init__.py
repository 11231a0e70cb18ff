"""Exudyn multibody model of the bearing: individual balls, a cage and the notched outer raceway.

Two body models: planar (``outer = planar | torus``, ``multibody.model``) and spatial 6-DOF
(``outer = mesh3d | torus3d``, ``multibody.spatial``, whose mesh3d contact reads the ring's height
field through ``multibody.outer_contact``).

Random slip (``[operating] slip_jitter``): the kinematic cage's pockets carry the offsets of
``cases.slip``, the realisation the lumped model applies to θ_j (``multibody.slip``).

Frame of ``cases`` (angles from +x = radial-load direction, positive in the direction of cage
rotation, z the bearing axis), SI units. The defect response comes from the notched geometry of
``meshes`` (never from the lumped model's deviation law). Imports only ``cases`` and ``meshes``.
"""

from multibody.calibration import PressTest, press_test
from multibody.settings import MultibodySettings
from multibody.simulate import simulate

__all__ = ["MultibodySettings", "PressTest", "press_test", "simulate"]
