"""The contact laws' verdicts against the FE walls' reference of single-defect's notch (issue 20), slow.

Every law (the four lumped deviation laws, the planar polyline, mesh3d with each footprint) and the
FE walls' sweep (``contact`` ``compliance="fe"``, the default ``FeSettings``, 512 x 32 cells, 100
positions, on the ring's height field) as ``bearing-xcheck contact single-defect`` computes them
(``comparisons.studies.contact_laws``): each law's ∫|ΔQ| ds as a percentage of the FE walls' load
loss and the peaks |ΔQ| the README prints, to its printed digits. 2.5 min on this machine (the laws'
own sweeps and both references; the FE model from its cache, built once in ~100 s of CPU otherwise),
so ``slow``.
(Named without the ``test_contact`` prefix: it imports ``comparisons``, tests/test_architecture.py.)
"""

from functools import cache

import pytest

from cases import builtin_case
from comparisons.studies.contact_laws import compare_contact_laws, sweep_defects
from contact.fe_walls import FeSettings

pytestmark = pytest.mark.slow

README_FE_PERCENT = {"multibody-planar": 35, "multibody-mesh3d-rigid": 37, "lumped-asymptotic": 40,
                     "lumped-rectangular": 46, "multibody-mesh3d-hertz": 46, "lumped-literal": 60,
                     "lumped-geometric": 61}
"""∫|ΔQ| ds as a percentage of the FE walls' load loss (README; measured 2026-12-18: 34.77, 37.22, 40.09,
45.76, 45.84, 60.44, 60.86 %)."""
README_FE_PEAK_N = {"multibody-planar": 9.51, "multibody-mesh3d-rigid": 10.1, "lumped-asymptotic": 17.5}
"""Peak |ΔQ| against the FE walls' curve (README, three significant digits; measured 9.5073, 10.0939,
17.4797 N)."""


@cache
def _comparison():
    case = builtin_case("single-defect")
    return compare_contact_laws(case, sweep_defects(case)[0], fe=FeSettings())


def test_fe_walls_verdicts_are_the_readme_figures():
    comparison = _comparison()
    walls = comparison.fe_walls
    assert walls is not None
    differences = {d.law: d for d in comparison.fe_differences}
    print(f"FE walls loss {walls.load_loss_integral_n_m * 1e3:.4f} N mm;",
          {law: f"{100 * d.integral_fraction:.2f} %, peak {d.peak_abs_difference_n:.4f} N" for law, d in differences.items()})
    # The reference these verdicts are against: the README's 7.1638 N mm (tests/test_contact_fe_slow.py
    # holds it on the exact notch shape; the ring's height field gives the same figure), at 1e-4.
    assert walls.load_loss_integral_n_m * 1e3 == pytest.approx(7.1638, rel=1e-4)
    assert set(differences) == set(README_FE_PERCENT)
    for law, percent in README_FE_PERCENT.items():  # to the printed digit: within 0.5 percentage points
        assert 100 * differences[law].integral_fraction == pytest.approx(percent, abs=0.5), law
    for law, peak in README_FE_PEAK_N.items():  # to the printed digit: half a unit of the last one
        digit = 0.05 if peak >= 10 else 0.005
        assert differences[law].peak_abs_difference_n == pytest.approx(peak, abs=digit), law
    # "the order changes": against the FE walls the planar polyline is the closest law, against the
    # half-space lumped-geometric.
    closest = min(differences, key=lambda law: differences[law].integral_abs_difference_n_m)
    assert closest == "multibody-planar"
    assert min(comparison.differences, key=lambda d: d.integral_abs_difference_n_m).law == "lumped-geometric"
