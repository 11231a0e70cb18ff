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
from meshes.measure import MeasuredDefect, measure_defect
from meshes.profile import outer_raceway_profile
from meshes.render import PART_COLOURS, assembly_picture, defect_picture
from meshes.sections import raceway_loop
from meshes.solids import BearingSolids, build_bearing

STL_SCALE_TO_MM = 1e3


def reference_angle_rad(case: Case) -> float:
    """A defect-free meridian: the middle of the widest gap between the case's defect angles."""
    angles = np.sort(np.remainder([d.angle_rad for d in case.defects], 2.0 * math.pi))
    if not angles.size:
        return 0.0
    gaps = np.diff(np.append(angles, angles[0] + 2.0 * math.pi))
    widest = int(np.argmax(gaps))
    return float(angles[widest] + 0.5 * gaps[widest])


def _measured(case: Case, ring: trimesh.Trimesh) -> list[MeasuredDefect]:
    """Each defect measured back from the ring, in the case's order (a missing one: MeshError)."""
    reference = reference_angle_rad(case)
    return [measure_defect(ring, defect, reference, index) for index, defect in enumerate(case.defects)]


def _glb(solids: BearingSolids) -> bytes:
    scene = trimesh.Scene()
    for name, mesh in solids.parts().items():
        coloured = mesh.copy()
        coloured.visual.face_colors = [int(255 * c) for c in PART_COLOURS[name]] + [255]
        scene.add_geometry(coloured, geom_name=name, node_name=name)
    return scene.export(file_type="glb")


def _summary(case: Case, matched: list[MeasuredDefect]) -> str:
    rows = [
        {"defect": index, "spec": d.describe(), "measured": m.describe(d.along_key)}
        for index, (d, m) in enumerate(zip(case.defects, matched))
    ]
    note = ("measured from outer_ring before export: along the raceway in the section z = the defect's axial "
            "centre, across it in the meridian through its centre; STL in mm, GLB in m (glTF)")
    return json.dumps({"case": case.name, "note": note, "notches": rows}, indent=2) + "\n"


def export_bearing(case: Case, out_dir: Path) -> list[Path]:
    """Write the case's bearing to ``out_dir`` and return the paths written.

    Files: ``{outer_ring,inner_ring,balls,cage}.stl`` (millimetres, the CAD convention),
    ``bearing.glb`` (metres, as glTF requires), ``bearing.png``, ``{shape}_{k}.png`` for defect
    k = 1, 2, ... of the case (``notch_1.png``, ``pit_2.png``, ...), and ``notches.json``
    (specified vs measured defects, in the case file's keys and units).
    """
    out_dir = Path(out_dir)
    solids = build_bearing(case.geometry, case.defects, case.simulation.first_ball_angle_rad)
    profile = outer_raceway_profile(case.geometry, case.defects)
    matched = _measured(case, solids.outer_ring)
    reference = reference_angle_rad(case)
    payloads: dict[str, bytes] = {}
    for name, mesh in solids.parts().items():
        payloads[f"{name}.stl"] = mesh.copy().apply_scale(STL_SCALE_TO_MM).export(file_type="stl")
    payloads["bearing.glb"] = _glb(solids)
    payloads["bearing.png"] = assembly_picture(solids.parts(), matched, f"{case.name}: assembled bearing")
    for number, (defect, measured) in enumerate(zip(case.defects, matched), start=1):
        title = f"{case.name}: defect {number}, {defect.label()}; measured at {measured.angle_deg:.3f} deg"
        loop = raceway_loop(solids.outer_ring, measured.centre_z_m)
        on_profile = profile.points_m if measured.centre_z_m == 0.0 else None
        payloads[f"{defect.shape_name}_{number}.png"] = defect_picture(
            solids.outer_ring, loop, on_profile, measured, defect, profile.radius_m, reference, title
        )
    payloads["notches.json"] = _summary(case, matched).encode("utf-8")
    return [write_bytes_atomic(out_dir / name, payload) for name, payload in payloads.items()]
