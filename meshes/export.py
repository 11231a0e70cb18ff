"""Files of one case: STL per part, a GLB of the assembly, pictures, the measured defects.

Everything is built and rendered in memory first and only then written, each file atomically
(``cases.atomic_io``): bad input or a failed build leaves nothing behind.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import trimesh

from cases import Case
from cases.atomic_io import write_bytes_atomic
from cases.defects import DefectShape
from meshes.measure import (
    MeasuredDefect,
    MeasuredSection,
    measure_defect,
    measure_part_defect,
    part_defect_section,
    part_section_frame,
)
from meshes.profile import outer_raceway_profile
from meshes.render import PART_COLOURS, assembly_picture, defect_picture, part_defect_picture
from meshes.sections import raceway_loop
from meshes.solids import BearingSolids, build_ball, build_bearing

STL_SCALE_TO_MM = 1e3


def reference_angle_rad(case: Case) -> float:
    """A defect-free meridian of the outer ring: the middle of the widest gap between its defects' angles."""
    angles = np.sort(np.remainder([d.angle_rad for d in case.defects_on("outer")], 2.0 * math.pi))
    if not angles.size:
        return 0.0
    gaps = np.diff(np.append(angles, angles[0] + 2.0 * math.pi))
    widest = int(np.argmax(gaps))
    return float(angles[widest] + 0.5 * gaps[widest])


def _measured(case: Case, solids: BearingSolids) -> list[MeasuredDefect | MeasuredSection]:
    """Each defect measured back from its part, in the case's order (a missing one: MeshError)."""
    reference = reference_angle_rad(case)
    return [measure_defect(solids.outer_ring, defect, reference, index) if defect.part == "outer"
            else measure_part_defect(_part_mesh(case, solids, defect), defect, case.geometry, _ball_angle_rad(case, defect))
            for index, defect in enumerate(case.defects)]


def _ball_angle_rad(case: Case, defect: DefectShape) -> float:
    """θ_j at t = 0 of the ball a ball defect sits on (0 for a race defect, unused there)."""
    if defect.part != "ball":
        return 0.0
    return case.simulation.first_ball_angle_rad + case.geometry.ball_spacing_rad * (defect.ball_index - 1)


def _part_mesh(case: Case, solids: BearingSolids, defect: DefectShape) -> trimesh.Trimesh:
    """The inner ring, or the defect's ball alone centred at the origin (with every defect of that ball)."""
    if defect.part == "inner":
        return solids.inner_ring
    own = [d for d in case.defects_on("ball") if d.ball_index == defect.ball_index]
    return build_ball(case.geometry, own, _ball_angle_rad(case, defect))


def _glb(solids: BearingSolids) -> bytes:
    scene = trimesh.Scene()
    for name, mesh in solids.parts().items():
        coloured = mesh.copy()
        coloured.visual.face_colors = [int(255 * c) for c in PART_COLOURS[name]] + [255]
        scene.add_geometry(coloured, geom_name=name, node_name=name)
    return scene.export(file_type="glb")


def _summary(case: Case, matched: list[MeasuredDefect | MeasuredSection]) -> str:
    rows = [
        {"defect": index, "spec": d.describe(), "measured": m.describe(d.along_key)}
        for index, (d, m) in enumerate(zip(case.defects, matched))
    ]
    note = ("measured from outer_ring before export: along the raceway in the section z = the defect's axial "
            "centre, across it in the meridian through its centre; STL in mm, GLB in m (glTF)")
    if any(d.part != "outer" for d in case.defects):
        note += ("; an inner-race or ball defect from its part, in one plane section through its centre "
                 "(meshes.measure.part_section_frame)")
    return json.dumps({"case": case.name, "note": note, "notches": rows}, indent=2) + "\n"


def export_bearing(case: Case, out_dir: Path) -> list[Path]:
    """Write the case's bearing to ``out_dir`` and return the paths written.

    Files: ``{outer_ring,inner_ring,balls,cage}.stl`` (millimetres, the CAD convention),
    ``bearing.glb`` (metres, as glTF requires), ``bearing.png``, ``{shape}_{k}.png`` for defect
    k = 1, 2, ... of the case (``notch_1.png``, ``pit_2.png``, ...; an inner-race or ball defect's from
    its part), and ``notches.json`` (specified vs measured defects, in the case file's keys and units).
    """
    out_dir = Path(out_dir)
    solids = build_bearing(case.geometry, case.defects, case.simulation.first_ball_angle_rad)
    profile = outer_raceway_profile(case.geometry, case.defects_on("outer"))
    matched = _measured(case, solids)
    reference = reference_angle_rad(case)
    payloads: dict[str, bytes] = {}
    for name, mesh in solids.parts().items():
        payloads[f"{name}.stl"] = mesh.copy().apply_scale(STL_SCALE_TO_MM).export(file_type="stl")
    payloads["bearing.glb"] = _glb(solids)
    on_outer = [m for d, m in zip(case.defects, matched) if d.part == "outer"]
    payloads["bearing.png"] = assembly_picture(solids.parts(), on_outer, f"{case.name}: assembled bearing")
    for number, (defect, measured) in enumerate(zip(case.defects, matched), start=1):
        if defect.part != "outer":
            title = f"{case.name}: defect {number}, {defect.label()}"
            mesh, ball_angle = _part_mesh(case, solids, defect), _ball_angle_rad(case, defect)
            payloads[f"{defect.shape_name}_{number}.png"] = part_defect_picture(
                mesh, part_defect_section(mesh, defect, case.geometry, ball_angle),
                part_section_frame(defect, case.geometry, ball_angle), measured, defect, title)
            continue
        title = f"{case.name}: defect {number}, {defect.label()}; measured at {measured.angle_deg:.3f} deg"
        loop = raceway_loop(solids.outer_ring, measured.centre_z_m)
        on_profile = profile.points_m if measured.centre_z_m == 0.0 else None
        payloads[f"{defect.shape_name}_{number}.png"] = defect_picture(
            solids.outer_ring, loop, on_profile, measured, defect, profile.radius_m, reference, title
        )
    payloads["notches.json"] = _summary(case, matched).encode("utf-8")
    return [write_bytes_atomic(out_dir / name, payload) for name, payload in payloads.items()]
