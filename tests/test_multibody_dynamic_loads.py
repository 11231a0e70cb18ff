"""The largest dynamic ball load over the CWRU pits, against the static one: why the height field covers
the contact at 3 x the largest static ball load (``height_field_load_margin``, README Multibody model)."""

import numpy as np
import pytest

from cases import builtin_case
from cases.static import static_equilibrium


@pytest.mark.slow
@pytest.mark.parametrize(("name", "measured_ratio"), [("cwru-or007-6", 1.07), ("cwru-or021-6", 1.47)])
def test_the_largest_dynamic_ball_load_stays_well_inside_the_fields_margin(name, measured_ratio):
    """Whole 0.5 s mesh3d runs (0.1 s start-up excluded): the largest ball force over the static
    equilibrium's largest ball load, measured 1.07 (OR007@6) and 1.47 (OR021@6), held to ±0.05 (the
    README's two digits plus the step's sampling of the peak) and below the field's margin of 3."""
    from multibody import MultibodySettings, simulate

    case = builtin_case(name)
    response = simulate(case, MultibodySettings(outer="mesh3d"))
    steady = response.t_s >= case.simulation.transient_s
    ratio = float(np.max(response.ball_force_n[steady])) / static_equilibrium(case).max_ball_load_n
    assert ratio == pytest.approx(measured_ratio, abs=0.05)
    assert ratio < MultibodySettings().height_field_load_margin
