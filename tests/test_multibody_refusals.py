"""What the multibody model does not carry is refused, not run without it: a housing (its outer ring is
fixed) and defects on the inner race or a ball (issue 19: not yet)."""

from dataclasses import replace

import pytest

from cases import CaseError, builtin_case
from cases.housing import cwru_housing
from multibody import MultibodySettings, simulate


@pytest.mark.parametrize("outer", ["mesh3d", "planar"])
def test_a_case_with_a_housing_is_refused_naming_the_key(outer):
    case = replace(builtin_case("two-defects-20deg"), housing=cwru_housing())
    with pytest.raises(CaseError, match=r"^housing: .* does not carry \(its outer ring is fixed\); run the lumped model"):
        simulate(case, MultibodySettings(outer=outer))


@pytest.mark.parametrize("name", ["cwru-ir007", "cwru-b007"])
def test_a_defect_on_a_part_the_model_does_not_carry_is_refused_in_a_direct_call(name):
    """Issue 19's parts: the registry refuses them before a run; a direct ``simulate`` call does too."""
    with pytest.raises(CaseError, match=r"^defects\[0\]\.part: '(inner|ball)' is outside the allowed values \['outer'\]"):
        simulate(builtin_case(name), MultibodySettings())
