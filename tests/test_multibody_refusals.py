"""What the multibody model does not carry is refused, not run without it: a housing off mesh3d with the
kinematic cage (its outer ring is fixed there), a ball or an inner-race defect off mesh3d with the kinematic
cage (only mesh3d has the inner field contact, which has no friction for the free cage)."""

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


@pytest.mark.parametrize(("settings", "what"), [(MultibodySettings(outer="planar"), "outer 'planar'"),
                                                (MultibodySettings(cage="free"), "cage 'free'"),
                                                (MultibodySettings(outer="torus3d"), "outer 'torus3d'")])
def test_a_ball_defect_is_refused_off_mesh3d_with_the_kinematic_cage(settings, what):
    """Issue 19's ball defect: mesh3d with the kinematic cage carries it (tests/test_multibody_ball_defect.py);
    the free cage's friction would turn the balls, the other outers have no ball surface: refused naming the key."""
    with pytest.raises(CaseError, match=rf"^defects\[0\]\.part: 'ball' is outside the allowed values \['outer', "
                                        rf"'inner'\] of the multibody model with {what}.*use --outer mesh3d with the "
                                        rf"kinematic cage"):
        simulate(builtin_case("cwru-b007"), settings)


def test_a_second_pit_on_the_same_ball_is_refused():
    """One pit per ball (its depth map is one cap): a second one names its key."""
    case = builtin_case("cwru-b007")
    case = case.with_defects((case.defects[0], replace(case.defects[0], angle_rad=1.0)))
    with pytest.raises(CaseError, match=r"^defects\[1\]\.ball_index: 1 already carries a pit"):
        simulate(case, MultibodySettings())


@pytest.mark.parametrize(("settings", "what"), [(MultibodySettings(outer="planar"), "outer 'planar'"),
                                                (MultibodySettings(cage="free"), "cage 'free'"),
                                                (MultibodySettings(outer="torus3d"), "outer 'torus3d'")])
def test_an_inner_race_defect_is_refused_off_mesh3d_with_the_kinematic_cage(settings, what):
    """Refused before any model is built, naming the key, the setting and the remedy."""
    with pytest.raises(CaseError, match=rf"^defects\[0\]\.part: 'inner' is outside the allowed values \['outer'\] of "
                                        rf"the multibody model with {what}.*use --outer mesh3d with the kinematic cage"):
        simulate(builtin_case("cwru-ir007"), settings)
