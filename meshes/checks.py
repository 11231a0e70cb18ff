"""Checks every solid passes before it is handed out."""

from __future__ import annotations

import trimesh


class MeshError(RuntimeError):
    """A built mesh is not a valid solid (a bug or an unsupported geometry, not bad input)."""


def checked_solid(mesh: trimesh.Trimesh, name: str) -> trimesh.Trimesh:
    """Return ``mesh`` if it is watertight, consistently wound, free of zero-area faces and of positive volume."""
    problems = []
    if not mesh.is_watertight:
        problems.append("not watertight")
    if not mesh.is_winding_consistent:
        problems.append("inconsistently wound")
    degenerate = int((mesh.area_faces <= 0.0).sum())
    if degenerate:
        problems.append(f"{degenerate} zero-area faces")
    if not problems and not mesh.volume > 0.0:
        problems.append(f"volume {mesh.volume:.6g} m^3 is not positive")
    if problems:
        raise MeshError(f"{name}: {', '.join(problems)} ({len(mesh.faces)} faces)")
    return mesh
