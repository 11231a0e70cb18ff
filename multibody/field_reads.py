"""A contact strip's read of a ring's height field, skipping the field where it is zero under the strip (numba).

Both ``mesh3d`` field contacts (``multibody.outer_contact``, ``multibody.inner_raceway``) cut a contact near a
defect, or under a ball's pit, into strips or cells and read each one's mean overlap from the field
(``meshes.heightfield_interp.mean_overlap_m``). Where the field is the nominal torus under the strip (d = 0 at
every row over its θ range, ``is_nominal``, O(1) from the field's running count of rough cells) that mean is
max(0, level) to round-off (a few ulp: the field's pieces summed and divided by the strip's width), and this
returns it without walking the field. The contacts skip only for a ball whose pit is within the contact's reach
(``skip``): the cells of a ball pit's contact on an intact ring then cost no field reads (the ball-pit case's
cost, ``benchmarks/multibody_speed.py``), while every contact without a pit keeps its results to the last bit
(``tests/test_multibody_housing.py`` pins the notched outer ring's; a notched inner ring's contact gained nothing
from the skip in the same benchmark).
"""

from __future__ import annotations

import numba

from meshes.heightfield_interp import is_nominal, mean_overlap_m


@numba.njit(cache=False)
def strip_overlap_m(grid_m, step_fraction, rough_prefix, around_step_rad, across_first_rad, across_step_rad,
                    around_low_rad, around_high_rad, across_rad, level_m, exponent, skip) -> float:
    """``mean_overlap_m`` of the strip over θ in [low, high] (rad, the field's frame) at ψ = ``across_rad``, or, with
    ``skip``, max(0, ``level_m``) (m) where the field is zero over that θ range (``rough_prefix``: ``rough_cell_prefix``)."""
    if skip and is_nominal(rough_prefix, around_step_rad, around_low_rad, around_high_rad):
        return max(0.0, level_m)
    return mean_overlap_m(grid_m, step_fraction, around_step_rad, across_first_rad, across_step_rad, around_low_rad,
                          around_high_rad, across_rad, level_m, exponent)
