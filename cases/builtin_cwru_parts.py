"""Built-in cases of the CWRU inner-race and ball recordings (issue 19): the same rig and operating
point as the outer-race cases (``cases.builtin.cwru_case``: the file's speed, 50 N radial load,
no gravity, 96 kHz, 0.5 s), one 0.2794 mm deep pit on the inner raceway or on one ball.

Sources: ``../shared/data/cwru/README`` (files, 0 hp, 12 kHz, speeds; 0.007 and 0.021 in
diameters; 0.011 in depth from the data set's fault table); the speeds are the files' own
``X<nnn>RPM`` (``tests/test_defect_parts.py`` reads them back). Placement, not published and
only a phase of the lines: the inner pit at 0 deg of the inner ring's frame at t = 0 (in the load
zone's centre then), the ball pit on ball 1 (at θ_1 = 0 deg) at azimuth 0 deg (facing the outer race at t = 0)
on the equator (polar 90 deg, the circle that meets both races). Both the pit of 0.5334 mm on
a ball and on the inner raceway fit (below D_b, inside the inner groove, 6.51 mm wide at its lands).

These cases are listed (``bearing-xcheck cases``) but are not in ``run --cwru``'s set
(``cases.builtin.CWRU_RECORDINGS``) while the models refuse defects off the outer race
(``ModelEntry.supported_parts``).
"""

from __future__ import annotations

from dataclasses import dataclass

from cases.case import Case
from cases.defects import Pit


@dataclass(frozen=True)
class CwruPartRecording:
    """One CWRU inner-race or ball recording: case name, file, part, pit diameter (in), file speed (rpm)."""

    name: str
    recording: str
    part: str
    diameter_in: float
    file_speed_rpm: float


CWRU_PART_RECORDINGS = (
    CwruPartRecording("cwru-ir007", "12k_Drive_End_IR007_0_105.mat", "inner", 0.007, 1797.0),
    CwruPartRecording("cwru-ir021", "12k_Drive_End_IR021_0_209.mat", "inner", 0.021, 1797.0),
    CwruPartRecording("cwru-b007", "12k_Drive_End_B007_0_118.mat", "ball", 0.007, 1796.0),
    CwruPartRecording("cwru-b021", "12k_Drive_End_B021_0_222.mat", "ball", 0.021, 1796.0),
)
CWRU_PART_CASES = tuple(spec.name for spec in CWRU_PART_RECORDINGS)


def cwru_part_pit(spec: CwruPartRecording, depth_m: float) -> Pit:
    """The recording's pit on its part, placed as the module docstring states."""
    ball = {"ball_index": 1} if spec.part == "ball" else {}
    return Pit(0.0, spec.diameter_in * 25.4e-3, depth_m, part=spec.part, **ball)


def cwru_part_case(spec: CwruPartRecording, outer_race_case: Case, depth_m: float) -> Case:
    """``outer_race_case`` (a CWRU outer-race case at this file's speed) with the recording's pit instead."""
    return outer_race_case.with_defects((cwru_part_pit(spec, depth_m),), name=spec.name)


def part_claim(spec: CwruPartRecording) -> str:
    """What the recording shows (data README, issue 19), for the case listing."""
    where = "inner race" if spec.part == "inner" else "ball 1"
    lines = ("envelope lines at m BPFI + k f_r, BPFI the largest" if spec.part == "inner"
             else "2 x BSF only weakly (2-5 x the local median)")
    return f"CWRU {spec.recording}: {spec.diameter_in:.3f} in pit on the {where}; {lines}"
