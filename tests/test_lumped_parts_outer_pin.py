"""lumped (issue 19): outer-race cases give the responses they gave before inner-race and ball defects existed.

``tests/data/lumped_outer_before_parts.npz`` holds x and y (every 50th sample) of each configuration below,
computed by the code of commit 8c98540 (the last one before the lumped model carried other parts), on purpose
copied from its output: it pins the outer-race model as it was. Regenerate only on purpose, with
``.venv/bin/python tests/test_lumped_parts_outer_pin.py`` at such a commit. Runs in about 2 s (CI).
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from cases import builtin_case
from cases.housing import cwru_housing
from lumped import LumpedSettings, simulate

GOLDEN = Path(__file__).parent / "data" / "lumped_outer_before_parts.npz"
DECIMATION = 50
DURATION_S = 0.2

# name -> (case, settings, case changes): every law, both variants, random slip and the housing
CONFIGURATIONS = {
    "two-asymptotic": ("two-defects-20deg", {}, {}),
    "two-literal": ("two-defects-20deg", {"deviation_law": "literal"}, {}),
    "two-rectangular": ("two-defects-20deg", {"deviation_law": "rectangular"}, {}),
    "two-geometric": ("two-defects-20deg", {"deviation_law": "geometric"}, {}),
    "three-asymptotic": ("three-defects-13.33deg", {}, {}),
    "two-3dof": ("two-defects-20deg", {"degrees_of_freedom": 3}, {}),
    "two-slip": ("two-defects-20deg", {}, {"slip_jitter": 0.02}),
    "two-housing": ("two-defects-20deg", {}, {"housing": True}),
}


def run(key: str) -> np.ndarray:
    """x and y (m) of configuration ``key``, every ``DECIMATION``-th sample, as rows."""
    name, settings, changes = CONFIGURATIONS[key]
    case = builtin_case(name)
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=DURATION_S))
    if "slip_jitter" in changes:
        case = dataclasses.replace(case, operating=dataclasses.replace(case.operating, slip_jitter=changes["slip_jitter"]))
    if changes.get("housing"):
        case = dataclasses.replace(case, housing=cwru_housing())
    response = simulate(case, LumpedSettings(**settings))
    return np.vstack([response.x_m[::DECIMATION], response.y_m[::DECIMATION]])


@pytest.mark.parametrize("key", sorted(CONFIGURATIONS))
def test_outer_race_responses_are_those_before_the_parts(key):
    expected = np.load(GOLDEN)[key]
    # the issue asks 1e-12 of the largest value; measured: 0 (bit for bit); 1e-12 leaves room for another
    # compiler's rounding
    np.testing.assert_allclose(run(key), expected, rtol=0.0, atol=1e-12 * np.max(np.abs(expected)))


if __name__ == "__main__":
    GOLDEN.parent.mkdir(exist_ok=True)
    np.savez_compressed(GOLDEN, **{key: run(key) for key in CONFIGURATIONS})
