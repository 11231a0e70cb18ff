"""Defects on the inner race or a ball (issue 19) that the lumped model cannot see are refused, naming the key."""

import dataclasses
import math

import pytest

from cases import CaseError, builtin_case
from cases.defects import Pit
from cases.registry import model_entry
from lumped import simulate

CASE = builtin_case("cwru-ir021")
PIT_M, DEPTH_M = 0.5334e-3, 0.2794e-3


def test_an_inner_race_defect_off_the_ball_path_is_refused():
    off_path = CASE.with_defects((Pit(0.0, PIT_M, DEPTH_M, axial_offset_m=0.5e-3, part="inner"),))
    with pytest.raises(CaseError, match=r"^defects\[0\]\.axial_offset_mm: 0\.5 puts the defect off the ball path"):
        simulate(off_path)


def test_a_ball_defect_off_the_equator_is_refused_with_the_range():
    # a pit of radius a reaches the equator while |r cos φ| < a: φ in (acos(a/r), 180 deg - acos(a/r))
    reach = math.degrees(math.acos(0.5 * PIT_M / CASE.geometry.ball_radius_m))
    off = CASE.with_defects((Pit(0.0, PIT_M, DEPTH_M, part="ball", ball_index=1, polar_angle_rad=math.radians(60)),))
    with pytest.raises(CaseError, match=rf"^defects\[0\]\.polar_angle_deg: 60 is outside the allowed range "
                                        rf"\({reach:.4g}, {180 - reach:.4g}\)"):
        simulate(off)


@pytest.mark.parametrize("name", ["cwru-ir021", "cwru-b021"])
def test_the_registry_runs_inner_race_and_ball_cases(name):
    """``ModelEntry.run`` refuses parts outside ``supported_parts``; the lumped model lists all three (0.12 s run)."""
    case = builtin_case(name)
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.12, transient_s=0.01))
    response = model_entry("lumped").run(case)
    assert response.model == "lumped" and len(response.t_s) == 11521
