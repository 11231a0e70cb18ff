"""Files of one case: STL per part, a GLB of the assembly, pictures, the measured notches.

Everything is built and rendered in memory first and only then written, each file atomically
(``cases.atomic_io``): bad input or a failed build leaves nothing behind.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import trimesh

from cases import Case
from cases.atomic_io import write_bytes_atomic
from meshes.checks import MeshError
from meshes.measure import MeasuredNotch, measure_mesh_notches
from meshes.profile import outer_raceway_profile
from meshes.render import PART_COLOURS, assembly_picture, notch_picture
from meshes.sections import raceway_loop
from meshes.solids import BearingSolids, build_bearing

STL_SCALE_TO_MM = 1e3


def _match(case: Case, measured: list[MeasuredNotch]) -> list[MeasuredNotch]:
    """The measured notch nearest each defect, in the case's order; a missing one is a MeshError."""
    matched = []
    for index, defect in enumerate(case.defects):
        distance = [abs(math.remainder(m.angle_rad - defect.angle_rad, 2.0 * math.pi)) for m in measured]
        if not measured or min(distance) > defect.width_m / case.geometry.outer_raceway_radius_m:
            raise MeshError(f"defects[{index}]: no notch measured near {defect.angle_deg:g} deg")
        matched.append(measured[distance.index(min(distance))])
    return matched


def _glb(solids: BearingSolids) -> bytes:
    scene = trimesh.Scene()
    for name, mesh in solids.parts().items():
        coloured = mesh.copy()
        coloured.visual.face_colors = [int(255 * c) for c in PART_COLOURS[name]] + [255]
        scene.add_geometry(coloured, geom_name=name, node_name=name)
    return scene.export(file_type="glb")


def _summary(case: Case, matched: list[MeasuredNotch]) -> str:
    rows = [
        {
            "defect": index,
            "spec": {"angle_deg": d.angle_deg, "width_mm": d.width_m * 1e3, "depth_mm": d.depth_m * 1e3},
            "measured": {"angle_deg": m.angle_deg, "width_mm": m.width_m * 1e3, "depth_mm": m.depth_m * 1e3},
        }
        for index, (d, m) in enumerate(zip(case.defects, matched))
    ]
    note = "measured from the z = 0 section of outer_ring.stl; STL in mm, GLB in m (glTF)"
    return json.dumps({"case": case.name, "note": note, "notches": rows}, indent=2) + "\n"


def export_bearing(case: Case, out_dir: Path) -> list[Path]:
    """Write the case's bearing to ``out_dir`` and return the paths written.

    Files: ``{outer_ring,inner_ring,balls,cage}.stl`` (millimetres, the CAD convention),
    ``bearing.glb`` (metres, as glTF requires), ``bearing.png``, ``notch_{k}.png`` for defect
    k = 1, 2, ... of the case, and ``notches.json`` (specified vs measured notches).
    """
    out_dir = Path(out_dir)
    solids = build_bearing(case.geometry, case.defects, case.simulation.first_ball_angle_rad)
    profile = outer_raceway_profile(case.geometry, case.defects)
    loop = raceway_loop(solids.outer_ring)
    matched = _match(case, measure_mesh_notches(solids.outer_ring))
    payloads: dict[str, bytes] = {}
    for name, mesh in solids.parts().items():
        payloads[f"{name}.stl"] = mesh.copy().apply_scale(STL_SCALE_TO_MM).export(file_type="stl")
    payloads["bearing.glb"] = _glb(solids)
    payloads["bearing.png"] = assembly_picture(solids.parts(), matched, f"{case.name}: assembled bearing")
    for number, (defect, measured) in enumerate(zip(case.defects, matched), start=1):
        title = f"{case.name}: notch {number} at {measured.angle_deg:.3f} deg (spec {defect.angle_deg:.3f} deg)"
        payloads[f"notch_{number}.png"] = notch_picture(
            solids.outer_ring, loop, profile.points_m, measured, defect, profile.radius_m, title
        )
    payloads["notches.json"] = _summary(case, matched).encode("utf-8")
    return [write_bytes_atomic(out_dir / name, payload) for name, payload in payloads.items()]
