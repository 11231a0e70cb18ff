"""Defects on the inner race or a ball (issue 19) are refused by a direct lumped call, not run as outer-race ones."""

import pytest

from cases import CaseError, builtin_case
from lumped import simulate


@pytest.mark.parametrize("name", ["cwru-ir021", "cwru-b021"])
def test_a_defect_on_a_part_the_model_does_not_carry_is_refused(name):
    with pytest.raises(CaseError, match=r"^defects\[0\]\.part: '(inner|ball)' is outside the allowed values \['outer'\]"):
        simulate(builtin_case(name))
