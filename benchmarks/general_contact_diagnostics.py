"""Diagnostics: the triangle band through Exudyn's GeneralContact, the route ``mesh3d`` does not take.

    .venv/bin/python benchmarks/general_contact_diagnostics.py [--smoke]

(``mesh3d`` reads the ring through a height field and a sliced Hertz-exact user contact instead,
see ``multibody.outer_contact``; this script keeps the measurements that ruled GeneralContact out.)

One ball (a mass point, its three coordinates prescribed) is pressed radially into the unnotched
triangle band of ``meshes.outer_raceway_band`` at the Hertz deflections (Q / K_o)^(2/3); the
contact force is the constraint force of a static solve. Only the triangles within
``window_rad`` of the ball are handed to GeneralContact (the others cannot touch it), one
AddTrianglesRigidBodyBased call per area bin with stiffness k_A x (mean area of the bin): a
linear penalty per unit area. ``shrink`` > 0 shrinks every triangle about its centroid by that
fraction (so no two share a point) to make GeneralContact count every penetrated triangle.

Measured with Exudyn 1.13.6 (6205, loads 4.9..61 N = 0.1..1.25 x the largest static ball load):

- The default band (0.505 mm, covering the contact ellipse, semi-major axis 0.40 mm at 49 N):
  F / (K_o δ^1.5) runs from 0.65 to 1.72, F ∝ δ^2.06: a linear area penalty is a Winkler
  foundation, F ∝ ∫ (δ - gap) dA ∝ δ^2, and the best single k_A is ±44 % off Hertz (0.16 mm band,
  truncating the contact: ±10 %).
- How GeneralContact sums (one sphere on one triangle): a face contact gives k (r - d); an edge
  or vertex contact gives k (r - d) / 2 unless ``excludeDuplicatedTrigSphereContactPoints`` is
  True (a point shared by two triangles then counts once on a mesh); ``excludeOverlapping...``
  changes nothing here. On a concave band most penetrated triangles are touched at an edge or a
  vertex, and GeneralContact reports ~23 (0.08 mm) to ~100 (0.505 mm) fewer active contacts than
  triangles penetrated; with separated triangles (``shrink``) and duplicated points kept, every
  penetrated triangle is active.
- Only a band much narrower than the contact (±0.08 mm, line-contact regime like the planar
  polyline) has an exponent near 1.5 (±2.6 % at three positions), but with 20 µm triangles the
  force depends on where the ball sits on the mesh by ±4-7.5 % (connected or separated
  triangles), so the 3 % press test fails at arbitrary positions. It is GeneralContact's rule, not
  the mesh: the exact sum k_A Σ area (r - distance to the triangle) over the same triangles
  (trimesh closest points) varies by only 0.2-1.7 % with the position, while GeneralContact with
  separated triangles and duplicated points kept still varies by 2-7 %; the exact sum itself is
  ±5 % over the load range on that strip (the 20 µm edge adds a term ∝ δ, as the segment does in
  the planar polyline); halving the edge quadruples the triangles, and the
  cost per Newton iteration grows with the band's triangle count (about 4 ms per iteration at
  1.5e5 triangles, about 110 s per 0.1 s simulated on one thread).

A prototype of the whole 3D model on GeneralContact (spatial bodies with z and tilts held,
GeneralContact band, shared solver); besides the press test, Newton fails where a ball enters a notch
(2-notch case: first entry at relative tolerance 1e-7, 4.7 ms at 1e-6,
32.6 ms at 1e-5). Frame of ``cases`` (ball at
``angle_rad`` from +x), SI units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh

from cases import BearingGeometry
from meshes import outer_raceway_band
from multibody.engine import exudyn as exu
from multibody.engine import items

AREA_BINS = 8
"""Triangle stiffness groups: one AddTrianglesRigidBodyBased call per bin of equal triangle count."""
SPHERE_STIFFNESS_N_M = 1e20
"""GeneralContact puts the sphere's and the triangle's stiffness in series: the sphere is rigid."""


@dataclass(frozen=True)
class BandPressTest:
    """Deflections (m), GeneralContact forces (N), Hertz K_o δ^1.5 (N), active contacts Exudyn
    reports and triangles geometrically penetrated at each deflection."""

    deflection_m: np.ndarray
    force_n: np.ndarray
    hertz_n: np.ndarray
    active_contacts: np.ndarray
    penetrated_triangles: np.ndarray
    triangle_count: int

    @property
    def relative_error(self) -> np.ndarray:
        return self.force_n / self.hertz_n - 1.0

    @property
    def log_slope(self) -> float:
        """Exponent of F(δ) fitted over the deflections (Hertz: 1.5)."""
        return float(np.polyfit(np.log(self.deflection_m), np.log(self.force_n), 1)[0])

    @property
    def best_single_constant_error(self) -> float:
        """Half-width of the error band left after rescaling k_A optimally (minimax)."""
        ratio = self.force_n / self.hertz_n
        return float((ratio.max() - ratio.min()) / (ratio.max() + ratio.min()))


def band_press_test(geometry: BearingGeometry, outer_constant_n_m15: float, loads_n: np.ndarray,
                    stiffness_n_m3: float, half_width_m: float | None = None, edge_m: float = 20e-6,
                    exclude_overlapping: bool = True, exclude_duplicated: bool = False,
                    window_rad: float = math.radians(1.0), angle_rad: float = 0.0,
                    cells: tuple[int, int, int] = (20, 20, 8), shrink: float = 0.0) -> BandPressTest:
    """Press one ball at ``angle_rad`` into the unnotched band, linear penalty ``stiffness_n_m3`` per unit area."""
    band = outer_raceway_band(geometry, (), edge_m=edge_m, half_width_m=half_width_m)
    vertices, faces = np.asarray(band.mesh.vertices), np.asarray(band.mesh.faces)
    centroid = vertices[faces].mean(axis=1)
    offset = np.angle(np.exp(1j * (np.arctan2(centroid[:, 1], centroid[:, 0]) - angle_rad)))
    near = faces[np.abs(offset) < window_rad]
    used = np.unique(near)
    index = np.full(len(vertices), -1)
    index[used] = np.arange(len(used))
    points, triangles = vertices[used], index[near]
    corners = points[triangles]
    if shrink > 0.0:
        centre = corners.mean(axis=1, keepdims=True)
        corners = centre + (1.0 - shrink) * (corners - centre)
        points, triangles = corners.reshape(-1, 3), np.arange(3 * len(corners)).reshape(-1, 3)
    area = 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)

    container = exu.SystemContainer()
    mbs = container.AddSystem()
    ground = mbs.AddObject(items.ObjectGround())
    ground_marker = mbs.AddMarker(items.MarkerBodyRigid(bodyNumber=ground, localPosition=[0.0, 0.0, 0.0]))
    direction = np.array([math.cos(angle_rad), math.sin(angle_rad), 0.0])
    start = (geometry.outer_raceway_radius_m - geometry.ball_radius_m) * direction  # just touching
    node = mbs.AddNode(items.NodePoint(referenceCoordinates=start.tolist()))
    body = mbs.AddObject(items.MassPoint(mass=geometry.ball_mass_kg, nodeNumber=node))
    marker = mbs.AddMarker(items.MarkerNodePosition(nodeNumber=node))
    contact = mbs.AddGeneralContact()
    contact.verboseMode = 0
    contact.excludeOverlappingTrigSphereContacts = exclude_overlapping
    contact.excludeDuplicatedTrigSphereContactPoints = exclude_duplicated
    contact.SetFrictionPairings(np.zeros((1, 1)))
    order = np.argsort(area)
    for group in np.array_split(order, AREA_BINS):
        if len(group):
            contact.AddTrianglesRigidBodyBased(
                rigidBodyMarkerIndex=ground_marker, contactStiffness=float(stiffness_n_m3 * area[group].mean()),
                contactDamping=0.0, frictionMaterialIndex=0, pointList=points.tolist(),
                triangleList=triangles[group].tolist(), staticTriangles=True)
    contact.AddSphereWithMarker(marker, radius=geometry.ball_radius_m, contactStiffness=SPHERE_STIFFNESS_N_M,
                                contactDamping=0.0, frictionMaterialIndex=0)
    contact.SetSearchTreeCellSize(numberOfCells=list(cells))
    contact.SetSearchTreeBox(pMin=(points.min(axis=0) - 1e-4).tolist(), pMax=(points.max(axis=0) + 1e-4).tolist())
    constraints = [mbs.CreateCoordinateConstraint(itemNumbers=[body, None], coordinates=[k, None], offset=0.0)
                   for k in range(3)]  # a position constraint holds q = -offset
    mbs.Assemble()
    simulation = exu.SimulationSettings()
    simulation.staticSolver.verboseMode = 0
    simulation.solution.file.write = False

    loads = np.asarray(loads_n, dtype=float)
    deflection = (loads / outer_constant_n_m15) ** (2.0 / 3.0)
    force, active, penetrated = (np.empty(len(loads)) for _ in range(3))
    for k, delta in enumerate(deflection):
        for axis in (0, 1):
            mbs.SetObjectParameter(constraints[axis], "offset", -delta * direction[axis])
        mbs.SolveStatic(simulation)
        force[k] = math.hypot(*(float(mbs.GetObjectOutput(c, exu.OutputVariableType.Force)) for c in constraints))
        active[k] = len(contact.GetActiveContacts(exu.ContactTypeIndex.IndexSpheresMarkerBased, 0))
        centre = start + delta * direction
        closest = trimesh.triangles.closest_point(corners, np.repeat(centre[None], len(corners), axis=0))
        penetrated[k] = np.count_nonzero(np.linalg.norm(closest - centre, axis=1) < geometry.ball_radius_m)
    return BandPressTest(deflection, force, outer_constant_n_m15 * deflection ** 1.5, active.astype(int),
                         penetrated.astype(int), len(triangles))



def main() -> None:
    """Print the press tests that rule GeneralContact out (default band, narrow band at three positions);
    ``--smoke``: two loads, one narrow position (the CI smoke test: the script runs to its end)."""
    import argparse

    from cases import builtin_case
    from cases.static import static_equilibrium

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    smoke = parser.parse_args().smoke
    case = builtin_case("healthy")
    peak = static_equilibrium(case).max_ball_load_n
    loads = np.geomspace(0.1 * peak, 1.25 * peak, 2 if smoke else 5)
    wide = band_press_test(case.geometry, case.outer_constant_n_m15, loads, 1e15, shrink=1e-4)
    print(f"default band (+-0.505 mm): exponent {wide.log_slope:.3f}, "
          f"best single k_A leaves +-{wide.best_single_constant_error:.1%} (Hertz press test: 1 %)")
    column = 20e-6 / case.geometry.outer_raceway_radius_m
    for fraction in (0.0,) if smoke else (0.0, 0.5, 1.0):
        narrow = band_press_test(case.geometry, case.outer_constant_n_m15, loads, 1e15, 0.08e-3,
                                 angle_rad=2.5 + fraction * column)
        ratio = narrow.force_n / narrow.hertz_n
        print(f"+-0.08 mm band, ball {fraction:.1f} column on: exponent {narrow.log_slope:.3f}, F / (K_o d^1.5) "
              f"{ratio.min():.3f}..{ratio.max():.3f}, active contacts {narrow.active_contacts.tolist()} of "
              f"{narrow.penetrated_triangles.tolist()} penetrated triangles")


if __name__ == "__main__":
    main()
