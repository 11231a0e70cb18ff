"""`bearing-xcheck contact single-defect` states the README's contact-law figures (issue 16).

The whole command on its default grids (the notch swept on 512 x 32 cells, 100 positions, every
law; 3-4 min on this machine, so ``slow``). CI holds the parts that do not need the full grid:
each law's own load loss and the footprint decision (tests/test_laws_vs_half_space.py), the
half-space's entry-edge and healthy loads against the outside check (tests/test_contact_sweep.py).
(Named without the ``test_contact`` prefix: it imports ``comparisons``, tests/test_architecture.py.)
"""

import json

import pytest
from test_contact_sweep import PINNED_HEALTHY_LOAD_N, PINNED_LOSS_N_MM
from test_laws_vs_half_space import README_FRACTION_PERCENT, README_LAW_LOSS_N_MM, README_PEAK_N, README_ROUNDING_N_MM

from comparisons.cli import main


@pytest.mark.slow
def test_contact_command_states_the_readme_figures(tmp_path):
    assert main(["contact", "single-defect", "--out", str(tmp_path)]) == 0
    edge = json.loads((tmp_path / "contact.json").read_text())["edge"]
    reference = edge["half_space"]
    # The half-space on the ring's height field: the outside check's figures (test_contact_sweep.OUTSIDE_CHECK,
    # ContactMechanics 1.8.3 and tamaas 2.9.0 to 7 digits) at 1e-6; README: 4.98 N mm, 41.7 N.
    assert reference["grid_cells"] == [512, 32]
    assert reference["load_loss_integral_n_m"] * 1e3 == pytest.approx(PINNED_LOSS_N_MM, rel=1e-6)
    assert reference["healthy_load_n"] == pytest.approx(PINNED_HEALTHY_LOAD_N, rel=1e-6)
    assert reference["entry_edge_load_n"] == pytest.approx(41.675790, rel=1e-6)
    assert round(reference["load_loss_integral_n_m"] * 1e3, 2) == 4.98 and round(reference["entry_edge_load_n"], 1) == 41.7
    # Every other law: its load loss, ∫|ΔQ| as a percentage of the reference's loss, to the README's
    # printed digits (README_ROUNDING_N_MM; percentages to the nearest 1, the peaks to 0.1 N).
    differences = {d["law"]: d for d in edge["differences"]}
    assert set(differences) == set(README_LAW_LOSS_N_MM)
    for law, figure in README_LAW_LOSS_N_MM.items():
        assert differences[law]["load_loss_integral_n_m"] * 1e3 == pytest.approx(figure, abs=README_ROUNDING_N_MM), law
        percent = 100 * differences[law]["integral_fraction_of_reference_loss"]
        assert percent == pytest.approx(README_FRACTION_PERCENT[law], abs=0.5), law
    for law, peak in README_PEAK_N.items():
        assert differences[law]["peak_abs_difference_n"] == pytest.approx(peak, abs=0.05), law
    # "geometric 2.80 (closest ...)": the smallest ∫|ΔQ| of all laws; the rigid footprint supported.
    assert min(differences, key=lambda law: differences[law]["integral_abs_difference_n_m"]) == "lumped-geometric"
    decision = edge["footprint_decision"]
    assert decision["supported"] == "rigid" and decision["decided_by"] == "peak_abs_difference_n"
