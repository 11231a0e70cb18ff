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

These cases are listed (``bearing-xcheck cases``) and run by ``run --cwru``'s part report
(``comparisons.studies.cwru_parts``), as built and under the identified load state.

Where the pits lie across the groove under the identified load state (``load_state_part_case``): an unknown,
as for the outer-race pits (``cases.builtin.CwruIdentifiedState``), placed by this evidence (numbers from
``cases.load_state`` and ``cases.hertz_contact`` on ``cwru-ir007-axial``, tests/test_cwru_parts.py):

- Inner race. Under the OR007 files' axial load (α_j 9.40-9.43 deg) every ball's inner contact runs at
  z = -r_i sin α = -0.675 mm in the inner ring's frame (r_i = f_i D_b = 4.129 mm; the inner ring's flank
  opposite the outer contact's +r_o sin α: ``lumped.part_deviation.inner_track_z_m``), its Hertz semi-major
  axis across the groove 0.190-0.386 mm (ball loads 3.0-25.0 N). A centred IR007 pit (edge at 0.089 mm)
  lies 0.20 mm or more outside every contact: the most loaded ball's contact would reach it only below
  α = 6.6 deg, or at 87 N (3.5 x its static load) at 9.4 deg. Both fidelities then give no BPFI line
  (mesh3d 2.8e-4 of its as-built line, lumped none), while the recordings show BPFI at 220 x (IR007) and
  183 x (IR021) their local median, the largest line of the family. The recordings' own BPFI put α at
  11.0 and 8.8 deg (tests/test_cwru_parts.py), tracks at -0.79 and -0.63 mm: further still from a centred
  pit (IR021's 0.267 mm radius is reached by the most loaded contact at 29.6 N, 1.19 x static, a load the
  dynamic passes reach, but not by the lumped track). So the pits lie on the loaded inner track: taken at
  the OR007 files' common α, the outer pits' (z_o = r_o sin α = 0.6878 mm), z_p = -(r_i / r_o) z_o =
  -0.6748 mm for both inner-race files (one position: a pit is machined before the bearing is mounted).
  Its side follows from the outer pits' (+z, a choice) and the axial load's sign; the radial-only cases
  keep it centred, where every contact runs without an axial load.
- Ball. The two contacts are antipodal on the ball, on the equator about its spin axis (perpendicular to
  the line of contact: ``lumped.part_deviation``) at every α, so the pit stays at polar 90 deg.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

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


def load_state_part_case(spec: CwruPartRecording, loaded_outer_case: Case, depth_m: float) -> Case:
    """``loaded_outer_case`` (a CWRU outer-race case under the identified load state, its pit on the loaded outer
    track at z_o = r_o sin α) with the recording's pit instead, an inner-race one on the loaded inner track at
    z_p = -(r_i / r_o) z_o = -r_i sin α (module docstring), a ball one on its equator."""
    pit = cwru_part_pit(spec, depth_m)
    if spec.part == "inner":
        geometry = loaded_outer_case.geometry
        outer_offset_m = loaded_outer_case.defects[0].axial_offset_m
        pit = replace(pit, axial_offset_m=-outer_offset_m * geometry.inner_groove_radius_m / geometry.outer_groove_radius_m)
    return loaded_outer_case.with_defects((pit,))


def part_claim(spec: CwruPartRecording) -> str:
    """What the recording shows (data README, issue 19), for the case listing."""
    where = "inner race" if spec.part == "inner" else "ball 1"
    lines = ("envelope lines at m BPFI + k f_r, BPFI the largest" if spec.part == "inner"
             else "2 x BSF only weakly (2-5 x the local median)")
    return f"CWRU {spec.recording}: {spec.diameter_in:.3f} in pit on the {where}; {lines}"
