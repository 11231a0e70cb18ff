"""What the multibody model does not carry is refused, not run without it: a housing off mesh3d with the
kinematic cage (its outer ring is fixed there) and defects on the inner race or a ball (issue 19: not yet)."""

from dataclasses import replace

import pytest

from cases import CaseError, builtin_case
from cases.housing import cwru_housing
from multibody import MultibodySettings, simulate


@pytest.mark.parametrize("outer, cage", [("planar", "kinematic"), ("torus3d", "kinematic"), ("mesh3d", "free")])
def test_a_case_with_a_housing_is_refused_off_mesh3d_naming_the_key(outer, cage):
    """mesh3d with the kinematic cage carries the housing (tests/test_multibody_housing.py); the rest refuse it."""
    case = replace(builtin_case("two-defects-20deg"), housing=cwru_housing())
    if outer == "torus3d":
        case = replace(case, defects=())
    with pytest.raises(CaseError, match=r"^housing: .* carries only with --outer mesh3d and the kinematic cage"):
        simulate(case, MultibodySettings(outer=outer, cage=cage))


def test_a_ball_defect_is_refused_in_a_direct_call():
    """Issue 19's ball defect: the registry refuses it before a run; a direct ``simulate`` call does too."""
    with pytest.raises(CaseError, match=r"^defects\[0\]\.part: 'ball' is outside the allowed values \['outer', 'inner'\]"):
        simulate(builtin_case("cwru-b007"), MultibodySettings())


@pytest.mark.parametrize(("settings", "what"), [(MultibodySettings(outer="planar"), "outer 'planar'"),
                                                (MultibodySettings(cage="free"), "cage 'free'"),
                                                (MultibodySettings(outer="torus3d"), "outer 'torus3d'")])
def test_an_inner_race_defect_is_refused_off_mesh3d_with_the_kinematic_cage(settings, what):
    """Refused before any model is built, naming the key, the setting and the remedy."""
    with pytest.raises(CaseError, match=rf"^defects\[0\]\.part: 'inner' is outside the allowed values \['outer'\] of "
                                        rf"the multibody model with {what}.*use --outer mesh3d with the kinematic cage"):
        simulate(builtin_case("cwru-ir007"), settings)
